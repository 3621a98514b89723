// The tank scenes: still water (hydrostatic) and a collapsing column (dam
// break), both in an open-top tank with its bottom at z = 0 and side walls at
// x = 0 and x = width (and in 3D at y = 0 and y = tank.depth).
#include <cmath>
#include <fmt/format.h>

#include "cases/builders.hpp"

namespace emps {

namespace {
// The inner extents of the tank: width along x, and in 3D tank.depth along y
// (side walls at y = 0 and y = depth); a 2D case has no such key.
struct TankSize {
    double width = 0, across = 1;
};

TankSize addTank(const CaseReader& in, Scene& s) {
    TankSize size;
    size.width = in.positive("tank.width");
    if constexpr (kDim == 3)
        size.across = in.positive("tank.depth");
    else if (in.has("tank.depth"))
        in.fail("tank.depth", "is the tank's extent in y, which only a 3D case (dimension = 3) has");
    const double h = in.positive("tank.height");
    const double t = s.res.wallThickness, w = size.width, y = size.across;
    auto& g = s.geometry;
    g.wallThickness = t;
    g.solids.push_back({"tank.bottom", spanBox(-t, -t, w + t, 0.0, -t, y + t)});
    g.solids.push_back({"tank.left", spanBox(-t, 0.0, 0.0, h, -t, y + t)});
    g.solids.push_back({"tank.right", spanBox(w, 0.0, w + t, h, -t, y + t)});
    if constexpr (kDim == 3) {
        g.solids.push_back({"tank.front", spanBox(0.0, 0.0, w, h, -t, 0.0)});
        g.solids.push_back({"tank.back", spanBox(0.0, 0.0, w, h, y, y + t)});
    }
    g.open = spanBox(0.0, 0.0, w, h, 0.0, y);
    return size;
}
}  // namespace

void buildHydrostatic(const CaseReader& in, Scene& s) {
    StillTank tank;
    const TankSize size = addTank(in, s);
    tank.width = size.width;
    tank.depth = in.positive("water.depth");
    if (tank.depth > s.geometry.open.hi[kUp]) in.fail("water.depth", "must not exceed tank.height");
    s.geometry.water.push_back(spanBox(0.0, 0.0, tank.width, tank.depth, 0.0, size.across));
    s.velocityScale = std::sqrt(2.0 * std::abs(s.fluid.gravity[kUp]) * tank.depth);
    s.stillTank = tank;
}

void buildDamBreak(const CaseReader& in, Scene& s) {
    const TankSize size = addTank(in, s);
    const double tankWidth = size.width;
    Column column;
    column.width = in.positive("column.width");
    const double h = in.positive("column.height");
    if (column.width >= tankWidth) in.fail("column.width", "must be less than tank.width");
    if (h > s.geometry.open.hi[kUp]) in.fail("column.height", "must not exceed tank.height");
    s.geometry.water.push_back(spanBox(0.0, 0.0, column.width, h, 0.0, size.across));
    s.velocityScale = std::sqrt(2.0 * std::abs(s.fluid.gravity[kUp]) * h);
    // Optional obstacle on the bed in the surge's path (the violent-impact stress case).
    if (in.has("obstacle")) {
        const double x = in.positive("obstacle.x"), w = in.positive("obstacle.width"), oh = in.positive("obstacle.height");
        if (x < column.width) in.fail("obstacle.x", "must lie downstream of the column (>= column.width)");
        if (x + w > tankWidth) in.fail("obstacle.width", "the obstacle must end inside the tank");
        if (oh >= s.geometry.open.hi[kUp]) in.fail("obstacle.height", "must be lower than tank.height");
        if (w < 2 * s.fluid.spacing || oh < 2 * s.fluid.spacing)
            in.fail("obstacle.width", "width and height must hold at least two particle spacings");
        s.geometry.solids.push_back({"obstacle", spanBox(x, 0.0, x + w, oh, 0.0, size.across)});
    }
    s.column = column;
}

}  // namespace emps

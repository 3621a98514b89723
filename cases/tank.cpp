// The tank scenes: still water (hydrostatic) and a collapsing column (dam
// break), both in an open-top tank with its bottom at z = 0 and side walls at
// x = 0 and x = width.
#include <cmath>
#include <fmt/format.h>

#include "cases/builders.hpp"

namespace emps {

namespace {
void addTank(const CaseReader& in, Scene& s, double& width) {
    width = in.positive("tank.width");
    const double h = in.positive("tank.height");
    const double t = s.res.wallThickness;
    auto& g = s.geometry;
    g.wallThickness = t;
    g.solids.push_back({"tank.bottom", planeBox(-t, -t, width + t, 0.0)});
    g.solids.push_back({"tank.left", planeBox(-t, 0.0, 0.0, h)});
    g.solids.push_back({"tank.right", planeBox(width, 0.0, width + t, h)});
    g.open = planeBox(0.0, 0.0, width, h);
}
}  // namespace

void buildHydrostatic(const CaseReader& in, Scene& s) {
    StillTank tank;
    addTank(in, s, tank.width);
    tank.depth = in.positive("water.depth");
    if (tank.depth > s.geometry.open.hi[kUp]) in.fail("water.depth", "must not exceed tank.height");
    s.geometry.water.push_back(planeBox(0.0, 0.0, tank.width, tank.depth));
    s.velocityScale = std::sqrt(2.0 * std::abs(s.fluid.gravity[kUp]) * tank.depth);
    s.stillTank = tank;
}

void buildDamBreak(const CaseReader& in, Scene& s) {
    double tankWidth = 0;
    addTank(in, s, tankWidth);
    Column column;
    column.width = in.positive("column.width");
    const double h = in.positive("column.height");
    if (column.width >= tankWidth) in.fail("column.width", "must be less than tank.width");
    if (h > s.geometry.open.hi[kUp]) in.fail("column.height", "must not exceed tank.height");
    s.geometry.water.push_back(planeBox(0.0, 0.0, column.width, h));
    s.velocityScale = std::sqrt(2.0 * std::abs(s.fluid.gravity[kUp]) * h);
    // Optional obstacle on the bed in the surge's path (the violent-impact stress case).
    if (in.has("obstacle")) {
        const double x = in.positive("obstacle.x"), w = in.positive("obstacle.width"), oh = in.positive("obstacle.height");
        if (x < column.width) in.fail("obstacle.x", "must lie downstream of the column (>= column.width)");
        if (x + w > tankWidth) in.fail("obstacle.width", "the obstacle must end inside the tank");
        if (oh >= s.geometry.open.hi[kUp]) in.fail("obstacle.height", "must be lower than tank.height");
        if (w < 2 * s.fluid.spacing || oh < 2 * s.fluid.spacing)
            in.fail("obstacle.width", "width and height must hold at least two particle spacings");
        s.geometry.solids.push_back({"obstacle", planeBox(x, 0.0, x + w, oh)});
    }
    s.column = column;
}

}  // namespace emps

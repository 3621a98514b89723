#include "cases/builders.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "cases/random.hpp"

namespace emps {

namespace {
// Whether two blocks' footprints overlap along axis a.
bool overlapsAlong(const BlockSpec& a, const BlockSpec& b, int axis) {
    return std::abs(a.center[axis] - b.center[axis]) < 0.5 * (a.size[axis] + b.size[axis]) - 1e-9;
}

// The highest support under block b's footprint: the bed there (every solid
// spans a 3D channel's width), or a block already placed.
double supportUnder(const Scene& s, const std::vector<BlockSpec>& placed, const BlockSpec& b) {
    double top = bedUnder(s.geometry, b.center[0] - 0.5 * b.size[0], b.center[0] + 0.5 * b.size[0]);
    for (const auto& p : placed) {
        bool under = overlapsAlong(p, b, 0);
        for (int a = 1; a < kUp; ++a) under = under && overlapsAlong(p, b, a);
        if (under) top = std::max(top, p.center[kUp] + 0.5 * p.size[kUp]);
    }
    return top;
}

// In 3D, the lanes across the channel: the y of each lane's start, lanes
// `lane` wide and `gap` apart within [y0, y1]. In 2D, one lane.
std::vector<double> laneStarts(const CaseReader& in, const Scene& s, const std::string& key, double lane, double gap) {
    if constexpr (kDim == 2) {
        for (const char* k : {"y_start", "y_end"})
            if (in.has(key + k)) in.fail(key + k, "is the layer's extent across the channel, which only a 3D case has");
        return {0.0};
    } else {
        const double lo = s.geometry.open.lo[1], hi = s.geometry.open.hi[1];
        const double y0 = in.number(key + "y_start", lo + gap), y1 = in.number(key + "y_end", hi - gap);
        if (y0 < lo - 1e-9 || y1 > hi + 1e-9 || !(y1 > y0))
            in.fail(key + "y_end", fmt::format("the layer must lie across the open space, y in [{}, {}] m, with y_end > "
                                               "y_start (got [{}, {}])", lo, hi, y0, y1));
        std::vector<double> starts;
        for (double y = y0; y + lane <= y1 + 1e-9; y += lane + gap) starts.push_back(y);
        if (starts.empty())
            in.fail(key + "y_end", fmt::format("leaves no room across the channel for a lane of size_max ({} m)", lane));
        return starts;
    }
}
}  // namespace

// [[block_layers]]: a row (or rows stacked) of blocks from x_start to x_end,
// widths drawn uniformly in [size_min, size_max] and rounded to whole
// spacings (a block's particles stand on the lattice: a width between two
// lattice counts would give the fluid one size and Bullet another), heights
// height_ratio times the width (rounded likewise), gap between neighbours,
// each resting on whatever lies below it. In 3D a block is square in plan
// (its width both ways), and the rows run in lanes across the channel
// between y_start and y_end (default: gap from either side wall), each lane
// as wide as size_max and gap from the next, a block centred in its lane to
// the nearest spacing.
namespace {
constexpr double kMaxLayerBlocks = 2000;  // 60 times the shipped armour layer's
}  // namespace

std::vector<BlockSpec> readBlockLayers(const CaseReader& in, const Scene& s) {
    std::vector<BlockSpec> out;
    const double d = s.fluid.spacing;
    for (std::size_t k = 0; k < in.arrayLength("block_layers"); ++k) {
        const std::string key = fmt::format("block_layers.{}.", k);
        const double x0 = in.number(key + "x_start"), x1 = in.number(key + "x_end");
        if (!(x1 > x0)) in.fail(key + "x_end", "must be greater than x_start");
        const double lo = in.positive(key + "size_min"), hi = in.positive(key + "size_max");
        if (hi < lo) in.fail(key + "size_max", "must be at least size_min");
        if (lo < 2 * d) in.fail(key + "size_min", fmt::format("must hold at least two particle spacings ({} m)", 2 * d));
        const double ratio = in.positive(key + "height_ratio", 1.0), gap = in.nonNegative(key + "gap");
        const long rows = in.integer(key + "rows", 1);
        if (rows < 1 || rows > 2) in.fail(key + "rows", "must be 1 or 2");
        // Counted before any is placed (placing is quadratic in the blocks).
        const double most = static_cast<double>(rows) * (x1 - x0) / (std::max(lo, 2 * d) + gap);
        if (most > kMaxLayerBlocks)
            in.fail(key + "x_end", fmt::format("makes room for up to {:.3g} blocks; a layer may hold at most {} (each is a "
                                               "rigid body)", most, kMaxLayerBlocks));
        BlockSpec spec;
        spec.density = in.positive(key + "density");
        spec.friction = in.nonNegative(key + "friction");
        const long seed = in.integer(key + "seed", 0);
        if (seed < 0) in.fail(key + "seed", "must be >= 0");
        std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
        const std::size_t first = out.size();
        auto whole = [d](double v) { return std::max(2.0, std::round(v / d)) * d; };  // at least two spacings
        const double lane = whole(hi);  // the widest block a draw gives
        const std::vector<double> lanes = laneStarts(in, s, key, lane, gap);
        for (long row = 0; row < rows; ++row) {
            std::vector<BlockSpec> below(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
            for (const double y : lanes) {
                for (double x = x0;;) {
                    const double w = whole(lo + (hi - lo) * unitDraw(rng));
                    const double h = whole(ratio * w);
                    if (x + w > x1 + 1e-9) break;
                    spec.size = planar(w, h);
                    spec.center = planar(x + 0.5 * w, 0.0);
                    if constexpr (kDim == 3) {
                        spec.size[1] = w;
                        spec.center[1] = y + std::round(0.5 * (lane - w) / d) * d + 0.5 * w;
                    }
                    spec.center[kUp] = supportUnder(s, below, spec) + 0.5 * h;
                    out.push_back(spec);
                    x += w + gap;
                }
            }
        }
        if (out.size() == first) in.fail(key + "x_end", "leaves no room for a block of size_min");
    }
    return out;
}

}  // namespace emps

#include "cases/builders.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "cases/random.hpp"

namespace emps {

namespace {
// The highest support under x0..x1: the bed there, or a block already placed.
double supportUnder(const Scene& s, const std::vector<BlockSpec>& placed, double x0, double x1) {
    double top = bedUnder(s.geometry, x0, x1);
    for (const auto& b : placed)
        if (b.center[0] - 0.5 * b.size[0] < x1 && x0 < b.center[0] + 0.5 * b.size[0])
            top = std::max(top, b.center[kUp] + 0.5 * b.size[kUp]);
    return top;
}
}  // namespace

// [[block_layers]]: a row (or rows stacked) of blocks from x_start to x_end,
// widths drawn uniformly in [size_min, size_max] and rounded to whole
// spacings (a block's particles stand on the lattice: a width between two
// lattice counts would give the fluid one size and Bullet another), heights
// height_ratio times the width (rounded likewise), gap between neighbours,
// each resting on whatever lies below it.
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
        for (long row = 0; row < rows; ++row) {
            std::vector<BlockSpec> below(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
            for (double x = x0;;) {
                const double w = std::max(2.0, std::round((lo + (hi - lo) * unitDraw(rng)) / d)) * d;
                const double h = std::max(2.0, std::round(ratio * w / d)) * d;
                if (x + w > x1 + 1e-9) break;
                spec.size = planar(w, h);
                spec.center = planar(x + 0.5 * w, supportUnder(s, below, x, x + w) + 0.5 * h);
                out.push_back(spec);
                x += w + gap;
            }
        }
        if (out.size() == first) in.fail(key + "x_end", "leaves no room for a block of size_min");
    }
    return out;
}

}  // namespace emps

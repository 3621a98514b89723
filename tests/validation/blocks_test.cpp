// Rigid blocks in still water (issue 4): Archimedes for a floating block, at two densities.
#include <gtest/gtest.h>

#include "support.hpp"

using namespace emps;

namespace {
// Draft = water level - bottom of the block, both averaged over the last half.
double draft(const RunResult& r) {
    const auto& z = r.series.at("block0_z");
    double sum = 0;
    int n = 0;
    const double t1 = z.back()[0];
    for (const auto& [t, v] : z)
        if (t >= 0.5 * t1) sum += v, ++n;
    const double height = 0.05;
    return r.summary["water_level"].get<double>() - (sum / n - 0.5 * height);
}
}  // namespace

// Tolerance 5% of the expected draft (issue 4): 1.25 mm at rho = 500, a
// quarter of a particle; the level is taken at the tank's outer fifths,
// averaged, and the block's bob is averaged over 1.5 s (~8 periods).
TEST(FloatingBlock, DraftIsDensityRatioTimesHeight) {
    for (double rho : {500.0, 750.0}) {
        const RunResult r = cases_test::runCase("floating_block.toml", {"blocks.0.density=" + std::to_string(rho)});
        ASSERT_EQ(r.status, "ok");
        const double expected = rho / 1000.0 * 0.05;
        EXPECT_NEAR(draft(r), expected, 0.05 * expected) << "block density " << rho;
    }
}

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

namespace {
const RunResult& resting() {
    static const RunResult r = cases_test::runCase("resting_block.toml");
    return r;
}
}  // namespace

// A concrete block on the bed of a still tank stays put: displacement under
// 1% of its size (issue 4) over the 3 s run, while the tank's start-up waves
// (the column settles from an uncompressed lattice) wash over it.
TEST(RestingBlock, StaysPut) {
    const RunResult& r = resting();
    ASSERT_EQ(r.status, "ok");
    const auto& b = r.summary["blocks"][0];
    EXPECT_LT(b["max_displacement"].get<double>(), 0.01 * 0.04) << b.dump();
    EXPECT_LT(b["max_rotation"].get<double>(), 0.01);
}

namespace {
double meanVerticalForce(const RunResult& r) {
    const auto& fz = r.series.at("block0_fz");
    double sum = 0;
    int n = 0;
    for (const auto& [t, v] : fz)
        if (t >= 1.5) sum += v, ++n;
    return sum / n;
}
}  // namespace

// On the shipped case's permeable bed (rigid.uplift: pore pressure under the
// base from the water depth beside the block) the vertical fluid force is the
// buoyancy rho g V (issue 4), within 5%, averaged over 1.5-3 s.
// Known discrepancy: the result depends on round-off. The net is a small
// difference of large forces (31 of 157 N/m), so 5% of it is 1% of the
// uplift, and the uplift reads the fluid pressure in the lowest two particle
// layers beside the block, where the layered lattice oscillation settles
// into one of two states during the start-up. Which one, round-off decides:
// the same case with summation orders changed gives plateaus of 31.7-31.9 N/m
// (+0.9..+1.5%) or 27.0-27.3 N/m (-13..-14%) from 0.5 s on; resumed from one
// checkpoint, both codes agree to five digits (docs/validation.md).
TEST(RestingBlockKnownDiscrepancy, VerticalFluidForceIsBuoyancyOnAPermeableBed) {
    const double buoyancy = 1000 * 9.81 * 0.08 * 0.04;
    EXPECT_NEAR(meanVerticalForce(resting()), buoyancy, 0.05 * buoyancy);
}

// On an impermeable bed no water reaches the base: the fluid pushes the block
// down with the weight of the water above it, rho g (H - h) w (analytic;
// within 5%, measured +0.7%). Buoyancy does not apply there.
TEST(RestingBlock, VerticalFluidForceOnAnImpermeableBedIsTheWaterAbove) {
    const RunResult r = cases_test::runCase("resting_block.toml", {"rigid.uplift=false"});
    ASSERT_EQ(r.status, "ok");
    EXPECT_LT(r.summary["blocks"][0]["max_displacement"].get<double>(), 0.01 * 0.04);
    const double above = -1000 * 9.81 * (0.2 - 0.04) * 0.08;
    EXPECT_NEAR(meanVerticalForce(r), above, 0.05 * std::abs(above));
}

// Rigid blocks in still water (issues 4 and 16): Archimedes for floating and resting blocks.
#include <cstdio>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "support.hpp"

using namespace emps;

namespace {
// Draft = water level - bottom of the block, both averaged over the last
// half (the block's mean_position: [x, z], over the last half of the run).
double draft(const RunResult& r) {
    const double height = 0.05;
    return r.summary["water_level"].get<double>() - (r.summary["blocks"][0]["mean_position"][1].get<double>() - 0.5 * height);
}
}  // namespace

// Issue 16: within 3% of the expected draft at 300, 500 and 800 kg/m^3 (at
// 300, 0.45 mm, a tenth of a particle), the level taken at the tank's outer
// fifths, averaged, and the block's bob averaged over 1.5 s (~8 periods).
// The shipped case runs the load options with the smooth gradient weight;
// the paper's scheme gives -6.7%, -4.4% and 0.0% (docs/validation.md), the
// load options with the paper's weight -2.2%, -2.4%, -0.3%. Measured
// (session 18): +0.7%, -1.1%, +0.1%.
TEST(FloatingBlock, DraftIsDensityRatioTimesHeight) {
    for (double rho : {300.0, 500.0, 800.0}) {
        const RunResult r = cases_test::runCase("floating_block.toml", {"blocks.0.density=" + std::to_string(rho)});
        ASSERT_EQ(r.status, "ok");
        const double expected = rho / 1000.0 * 0.05;
        std::printf("block density %.0f: draft %.5f m, expected %.5f m\n", rho, draft(r), expected);
        EXPECT_NEAR(draft(r), expected, 0.03 * expected) << "block density " << rho;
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

namespace {
// The same case in four summation orders: the neighbour skin decides which
// pairs the list holds and in what order each particle's terms are summed.
std::vector<double> verticalForceInFourOrders() {
    std::vector<double> f;
    for (const char* skin : {"0.1", "0.2", "0.25", "0.3"}) {
        const RunResult r = skin == std::string("0.2") ? resting()
                                                       : cases_test::runCase("resting_block.toml",
                                                                             {std::string("numerics.neighbour_skin=") + skin});
        EXPECT_EQ(r.status, "ok");
        f.push_back(meanVerticalForce(r));
    }
    return f;
}
const std::vector<double>& fourOrders() {
    static const std::vector<double> f = verticalForceInFourOrders();
    return f;
}
const double kBuoyancy = 1000 * 9.81 * 0.08 * 0.04;
}  // namespace

// On the shipped case's permeable bed (rigid.uplift: pore pressure under the
// base from the water depth beside the block) the vertical fluid force is the
// buoyancy rho g V (issue 4), within 5%, averaged over 1.5-3 s, in each of
// four summation orders. The net is a small difference of large forces
// (31 of 157 N/m on the base), so 5% of it is 1% of the uplift. With the
// paper's scheme the result depended on the order (+1.5% or -14%: the
// layered lattice next to the bed settled into one of two states); with the
// load options +2.3..+2.7%, and with the smooth gradient weight the shipped
// case now adds, +1.7..+2.2% (docs/validation.md).
TEST(RestingBlock, VerticalFluidForceIsBuoyancyOnAPermeableBedInEveryOrder) {
    for (double f : fourOrders()) EXPECT_NEAR(f, kBuoyancy, 0.05 * kBuoyancy);
}

// Issue 16's criterion, 2% in each order: not met (+2.2% at skin 0.2, the
// other three orders within 2%; +2.3..+2.7% with the paper's weight).
TEST(RestingBlockKnownDiscrepancy, VerticalFluidForceWithinTwoPercentOfBuoyancyInEveryOrder) {
    for (double f : fourOrders()) EXPECT_NEAR(f, kBuoyancy, 0.02 * kBuoyancy);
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

namespace {
// The towed block's mean drag (N/m, against the tow) over 1-3 s, from its load cell.
double towedDrag(const std::vector<std::string>& overrides) {
    const RunResult r = cases_test::runCase("towed_block.toml", overrides);
    EXPECT_EQ(r.status, "ok");
    double sum = 0;
    int n = 0;
    for (const auto& s : cases_test::probeSeries(r, "load"))
        if (s[0].get<double>() >= 1.0) sum -= s[1][0].get<double>(), ++n;
    EXPECT_GT(n, 0);
    return sum / n;
}
}  // namespace

// A body towed at constant speed far from the surface and the bed feels a
// drag that does not depend on the water's depth above it (the pressure
// level does not enter an incompressible flow): the same square at 15 and
// 40 cm below the surface of the 0.5 m tank, within 20%. And its drag
// coefficient lies between 1.8 and 3.2: 2.1 for a square cylinder at
// Re = 1e4 (Okajima 1982; Lyn et al. 1995), raised by the block's 8% of the
// depth and the 2D wake, by at most half. Measured (session 13, the paper's
// gradient weight): 16.5 and 40.2 N/m, C_D 8.1: the drag follows the
// pressure level, not the flow (docs/validation.md, "A towed block"). With
// the smooth weight the case now runs (session 18): 4.76 and 7.25 N/m,
// C_D 2.32; the ratio 1.52 still fails ("A smooth gradient weight").
TEST(TowedBlockKnownDiscrepancy, DragIsASquareCylindersAndDoesNotDependOnDepth) {
    const double shallow = towedDrag({}), deep = towedDrag({"blocks.0.center=[0.25, 0.10]"});
    const double cd = shallow / (0.5 * 1000 * 0.32 * 0.32 * 0.04);
    std::printf("towed block drag: %.2f N/m at 15 cm, %.2f N/m at 40 cm below the surface; C_D %.2f\n", shallow, deep, cd);
    EXPECT_NEAR(deep / shallow, 1.0, 0.2);
    EXPECT_GT(cd, 1.8);
    EXPECT_LT(cd, 3.2);
}

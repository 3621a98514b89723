// Still tank against the analytic hydrostatic pressure rho g H.
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

#include "support.hpp"

using namespace emps;

namespace {
const RunResult& tank() {
    static const RunResult r = cases_test::runCase("hydrostatic.toml");
    return r;
}
}  // namespace

TEST(Hydrostatic, BottomPressureMatchesRhoGH) {
    const RunResult& r = tank();
    ASSERT_EQ(r.status, "ok");  // also: no particle left the tank (a fault stops the run)
    const double p = r.summary["bottom_pressure"], expected = r.summary["bottom_pressure_expected"];
    // Tolerance 1% (issue 2). bottom_pressure is the bed load per unit width,
    // time-averaged over the last half of the run (1.5 s, ~19 acoustic periods
    // 4H/c of the column), so the residual sloshing of the weakly compressible
    // column averages out; what remains is the share of the weight that the
    // discrete side walls carry. The case runs at d = 5 mm because at 1 cm
    // that share depends on which lattice state the start-up settles into,
    // which round-off decides: -0.5% or -1.05% of the weight over the same
    // case with summation orders changed (bed load +0.28..+1.07%), against
    // +0.11..+0.27% at 5 mm (bed load -0.11..-0.26%, docs/validation.md).
    EXPECT_NEAR(p / expected, 1.0, 0.01) << "bed load " << p << " Pa, rho g H " << expected << " Pa";
    // The local wall-particle probe reads higher: the first wall row carries
    // the layered pressure oscillation of the lattice next to it. Reported, and
    // checked here only against gross errors (a wrong EOS or n0 is > 20% off).
    // Measured at d = 5 mm: +8.3..+9.5% over the same four realisations.
    const double probe = r.summary["bottom_pressure_probe"];
    EXPECT_NEAR(probe / expected, 1.0, 0.10) << "probe " << probe << " Pa";
    // The end walls' horizontal load against rho g H^2 / 2, here also only
    // against gross errors (a load summed over the wrong particles or
    // samples is tens of percent off); the 1% criterion is a known
    // discrepancy (below). Measured: -2.7%.
    const double wall = r.summary["end_wall_load"], wallExpected = r.summary["end_wall_load_expected"];
    EXPECT_NEAR(wall / wallExpected, 1.0, 0.10) << "end wall load " << wall << " N/m";
}

TEST(Hydrostatic, StaysStillAndInside) {
    const RunResult& r = tank();
    ASSERT_EQ(r.status, "ok");
    // Kinetic energy of the settled tank against the potential energy scale
    // M g H / 2 of the column: a still tank keeps it tiny; a growing
    // instability would not. Bound: 1e-3 of the potential energy.
    const auto& ke = r.series.at("kinetic_energy");
    const double rho = 1000, g = 9.81, H = r.summary["water_depth"], W = 0.4;
    const double potential = 0.5 * rho * W * H * g * H;
    double late = 0;
    for (const auto& [t, e] : ke)
        if (t > 1.5) late = std::max(late, e);
    EXPECT_LT(late, 1e-3 * potential);
}

namespace {
struct ProfileErrors {
    double rms, worstJump;  // of rho g H
};
// The time-averaged profile against rho g (level - z) over 2d < z < H - 2d.
ProfileErrors profileErrors(const RunResult& r, double level) {
    const double rhoG = r.summary["bottom_pressure_expected"].get<double>() / r.summary["water_depth"].get<double>();
    const double H = r.summary["water_depth"], d = 0.005, scale = rhoG * H;
    double sum2 = 0, worstJump = 0, lastErr = 0;
    int n = 0;
    for (const auto& row : r.summary["pressure_profile"]) {
        const double z = row[0], err = row[1].get<double>() - rhoG * (level - z);
        if (z <= 2 * d || z >= H - 2 * d) continue;
        if (n > 0) worstJump = std::max(worstJump, std::abs(err - lastErr));
        sum2 += err * err, lastErr = err, ++n;
    }
    EXPECT_GT(n, 40);
    return {std::sqrt(sum2 / std::max(n, 1)) / scale, worstJump / scale};
}

// Mean of the bed probe over the last half, in rho g H.
double bedProbe(const RunResult& r) {
    const auto& bed = r.summary["probes"].at(0);
    EXPECT_EQ(bed["name"], "bed");
    double sum = 0;
    int samples = 0;
    for (const auto& s : bed["series"])
        if (s[0].get<double>() >= 1.5) sum += s[1].get<double>(), ++samples;
    return sum / std::max(samples, 1) / r.summary["bottom_pressure_expected"].get<double>();
}
}  // namespace

namespace {
const std::vector<std::string> kLoadOptions = {"numerics.density=\"continuity\"", "numerics.wall_pressure=\"extrapolated\"",
                                               "numerics.gradient=\"renormalized\""};
const RunResult& tankWithLoadOptions() {
    static const RunResult r = cases_test::runCase("hydrostatic.toml", kLoadOptions);
    return r;
}
}  // namespace

// The still tank with the load options (issue 16; docs/validation.md): the
// profile within 1% of rho g (L - z) in RMS, L the water level the run
// settles at (3.5 mm below the 0.3 m it starts from: 2.0 mm is the
// compression rho g H^2 / (2 rho c^2) of a column at c = 15 m/s, the rest the
// surface layer's arrangement), and no layer-to-layer jump above 1% of
// rho g H. Measured in six summation orders (one skin of 0.1, 0.2 or 0.3
// for all, or three settings of per-particle skins): RMS 0.25-0.35% (1.2%
// against the starting depth, a uniform offset), jump 0.45-0.86%.
// The bed probe depends on the order: 0.984-0.992 rho g H over the same six
// (the first layer's pressure, which the probe reads, settles into one of
// its states), so the 1% lies inside that spread and is a known
// discrepancy (below); here it is checked against the spread, within 2%.
TEST(HydrostaticLoads, PressureProfileWithinOnePercentAndBedProbeWithinItsSpread) {
    const RunResult& r = tankWithLoadOptions();
    ASSERT_EQ(r.status, "ok");
    const double level = r.summary["water_level"];
    EXPECT_NEAR(level, 0.3, 0.005);  // settled, not drained
    const ProfileErrors e = profileErrors(r, level), fromStart = profileErrors(r, r.summary["water_depth"]);
    const double probe = bedProbe(r);
    std::printf("level %.5f m; profile RMS %.4f (%.4f against the starting depth), largest jump %.4f, bed probe %.4f\n",
                level, e.rms, fromStart.rms, e.worstJump, probe);
    EXPECT_LT(e.rms, 0.01);
    EXPECT_LT(e.worstJump, 0.01);
    EXPECT_NEAR(probe, 1.0, 0.02);
}

// Issue 16's bed probe within 1% of rho g H with the load options, in each
// of three summation orders: not met (0.992 at the shipped skin 0.2, 0.984
// at 0.1 and 0.3).
TEST(HydrostaticLoadsKnownDiscrepancy, BedProbeWithinOnePercentInEveryOrder) {
    for (const char* skins : {"", "0.1", "0.3"}) {
        std::vector<std::string> o = kLoadOptions;
        if (*skins) o.insert(o.end(), {std::string("numerics.neighbour_skin=") + skins, std::string("numerics.neighbour_min_skin=") + skins});
        const RunResult r = *skins ? cases_test::runCase("hydrostatic.toml", o) : tankWithLoadOptions();
        ASSERT_EQ(r.status, "ok");
        EXPECT_NEAR(bedProbe(r), 1.0, 0.01) << "skins " << (*skins ? skins : "default");
    }
}

// The same criteria for the shipped case, the paper's scheme, which does not
// meet them (docs/validation.md, "Pressure on walls"). Measured: RMS 1.7%
// from the run's level (3.1% from the starting depth), layer jumps 10%, bed
// probe 0.81 rho g H.
TEST(HydrostaticKnownDiscrepancy, PressureProfileAndBedProbeWithinOnePercent) {
    const RunResult& r = tank();
    ASSERT_EQ(r.status, "ok");
    const ProfileErrors e = profileErrors(r, r.summary["water_level"]);
    const double probe = bedProbe(r);
    std::printf("profile RMS %.4f, largest layer-to-layer jump %.4f (of rho g H), bed probe %.4f rho g H\n", e.rms,
                e.worstJump, probe);
    EXPECT_LT(e.rms, 0.01);
    EXPECT_LT(e.worstJump, 0.01);
    EXPECT_NEAR(probe, 1.0, 0.01);
}

// The end walls' horizontal load within 1% of rho g H^2 / 2, as the bed's
// load is within 1% of rho g H: neither the paper's scheme (-2.7%) nor the
// load options (-1.3%) meet it (docs/validation.md, "The step face's load").
TEST(HydrostaticKnownDiscrepancy, EndWallLoadWithinOnePercent) {
    for (const RunResult* r : {&tank(), &tankWithLoadOptions()}) {
        ASSERT_EQ(r->status, "ok");
        const double wall = r->summary["end_wall_load"], expected = r->summary["end_wall_load_expected"];
        std::printf("end wall load %.2f N/m, rho g H^2 / 2 %.2f N/m (%+.2f%%)\n", wall, expected, 100 * (wall / expected - 1));
        EXPECT_NEAR(wall / expected, 1.0, 0.01);
    }
}

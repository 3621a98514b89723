// Still tank against the analytic hydrostatic pressure rho g H.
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

// The still tank in 3D (cases/3d/hydrostatic.toml, run as 3d:...) against the
// analytic hydrostatic pressure rho g H, as the 2D tank is.
#include <algorithm>
#include <gtest/gtest.h>

#include "support.hpp"

using namespace emps;

// Issue 21's criteria in one run (each test of a binary is a process of its
// own, and the run takes half a minute): bed load within 1% of rho g H,
// kinetic energy decaying, no particle leaving.
TEST(Hydrostatic3D, BedLoadMatchesRhoGHAndTheTankSettles) {
    const RunResult r = cases_test::runCase("3d/hydrostatic.toml");
    ASSERT_EQ(r.status, "ok");  // also: no particle left the tank (a fault stops the run)
    // bottom_pressure is the fluid's load on the floor per unit area,
    // averaged over the last half (0.4 s, 20 acoustic periods 4H/c); the four
    // side walls carry the rest of the weight through the discrete pair
    // forces, as the two walls of the 2D tank do (-0.2% there). Measured over
    // four summation orders (skins 0.1, 0.2, 0.25, 0.3): -0.42 to -0.72%
    // (docs/validation.md), inside the 1% with room for that spread.
    const double p = r.summary["bottom_pressure"], expected = r.summary["bottom_pressure_expected"];
    EXPECT_NEAR(p / expected, 1.0, 0.01) << "bed load " << p << " Pa, rho g H " << expected << " Pa";
    // The start-up's sloshing dies away: by the end the kinetic energy is
    // below half its peak (measured: 0.24 of it), and over the last half
    // every sample is below the one 0.1 s before it (it falls by 5-10% per
    // 0.1 s there; a growing instability would not).
    const auto& ke = r.series.at("kinetic_energy");
    ASSERT_GT(ke.size(), 10u);
    double peak = 0;
    for (const auto& [t, e] : ke) peak = std::max(peak, e);
    EXPECT_LT(ke.back()[1], 0.5 * peak) << "peak " << peak << " J, end " << ke.back()[1];
    const std::size_t lag = 2;  // samples 0.05 s apart
    for (std::size_t k = lag; k < ke.size(); ++k) {
        if (ke[k][0] < 0.4) continue;
        EXPECT_LT(ke[k][1], ke[k - lag][1]) << "kinetic energy rose to t = " << ke[k][0] << " s";
    }
}

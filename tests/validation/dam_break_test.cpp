// Dam break (n^2 = 2) against Martin & Moyce (1952) and against itself at two resolutions.
#include <cmath>
#include <gtest/gtest.h>

#include "support.hpp"

using namespace emps;

namespace {
// The front Z = x/a at dimensionless time T = t sqrt(2 g / a).
double frontAt(const RunResult& r, double T) {
    const double a = r.summary["column_width"];
    return cases_test::interpolate(r.series.at("front"), T / std::sqrt(2 * 9.81 / a)) / a;
}

const RunResult& fine() {
    static const RunResult r = cases_test::runCase("dam_break.toml", {}, 0.22);  // T = 3.1
    return r;
}
}  // namespace

TEST(DamBreak, RunsInsideTheTank) { EXPECT_EQ(fine().status, "ok"); }

// Verification: halving d (a/20 -> a/40) moves the front by less than 5% of
// its travel for T <= 3. 5% is the scatter of the a/20 front (one particle is
// 5% of a there); a resolution-dependent error beyond that would mean the
// a/40 result is not converged enough to compare with the experiment.
TEST(DamBreak, FrontConvergesWithResolution) {
    const RunResult coarse = cases_test::runCase("dam_break.toml", {"particles.spacing=0.005", "time.dt=1e-4"}, 0.22);
    ASSERT_EQ(coarse.status, "ok");
    for (double T = 0.5; T <= 3.0; T += 0.25)
        EXPECT_NEAR(frontAt(coarse, T), frontAt(fine(), T), 0.05 * frontAt(fine(), T)) << "T = " << T;
}

// Validation against Martin & Moyce (1952), with the 10% tolerance for
// T <= 3. The converged E-MPS front runs 15-20% ahead of the data for
// 0.8 < T < 2 (docs/validation.md: the same at a/20, a/40 and a/80, and with
// the Koshizuka-Oka P_min gradient), so this test fails today and carries the
// label known_discrepancy, outside the default run. It is kept to show the
// gap, and to catch the day a change (e.g. a wall friction model) closes it.
TEST(DamBreakKnownDiscrepancy, FrontWithinTenPercentOfMartinMoyce) {
    for (const auto& [T, Z] : cases_test::referenceData("martin_moyce_1952_n2.csv")) {
        if (T > 3.0) continue;
        EXPECT_NEAR(frontAt(fine(), T), Z, 0.10 * Z) << "T = " << T;
    }
}

// The dam-break impact benchmark (Buchner 2002, set up as Marrone et al.
// 2011): the pressure probe P1 on the downstream wall against the measured
// series. Criteria of issue 16: mean absolute error within 0.06 rho g H over
// t sqrt(g/H) = 2.4-5.2 (delta-SPH reaches about 0.04 at H/d = 80) and the
// impact peak within 10% of the measured 0.69. The paper's scheme misses
// both by far (docs/validation.md): its wall pressure is a noise of spikes.
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

#include "support.hpp"

using namespace emps;

TEST(DamBreakImpactKnownDiscrepancy, ProbeP1FollowsBuchner) {
    const RunResult r = cases_test::runCase("dam_break_impact.toml");
    ASSERT_EQ(r.status, "ok");
    const double H = 0.6, g = 9.81, rho = 1000;
    Series p1;
    for (const auto& s : cases_test::probeSeries(r, "P1"))
        p1.push_back({s[0].get<double>() * std::sqrt(g / H), s[1].get<double>() / (rho * g * H)});
    ASSERT_FALSE(p1.empty());
    double err = 0, peak = 0;
    int n = 0;
    for (const auto& [t, p] : cases_test::referenceData("buchner2002_P1.csv"))  // t sqrt(g/H), p / (rho g H)
        if (t >= 2.4 && t <= 5.2) err += std::abs(cases_test::interpolate(p1, t) - p), ++n;
    for (const auto& [t, p] : p1)
        if (t >= 2.4 && t <= 3.2) peak = std::max(peak, p);
    ASSERT_GE(n, 30);  // the digitised series has 32 points in the window
    std::printf("P1: mean absolute error %.3f rho g H over %d measured points, impact peak %.3f (measured 0.69)\n",
                err / n, n, peak);
    EXPECT_LT(err / n, 0.06);
    EXPECT_NEAR(peak, 0.69, 0.069);
}

#pragma once
// The paper's findings on the drop jet that hold at any tailwater (issue 3),
// shared by the paper's case (default suite, and in 3D long) and the level outlet (long).
#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

#include "support.hpp"

namespace emps::cases_test {
// Distance of a named eddy's centre (the |Gamma1|-weighted centroid of its
// region) from a point; infinite when the run found no such eddy.
inline double distance(const RunResult& r, const std::string& eddy, double x, double z) {
    const auto& s = r.summary;
    if (!s.at(eddy + "_x").is_number()) return INFINITY;
    return std::hypot(s[eddy + "_x"].get<double>() - x, s[eddy + "_z"].get<double>() - z);
}
// The circulation of the Gamma1 peak (any sense) nearest to a point: the
// named eddies are chosen by their sense, so their sense is checked here,
// on the unfiltered peaks. NaN (which fails every comparison) without any.
inline double senseNear(const RunResult& r, double x, double z) {
    double best = INFINITY, gamma = NAN;
    for (const auto& e : r.summary.at("vortices")) {
        const double dist = std::hypot(e["x"].get<double>() - x, e["z"].get<double>() - z);
        if (dist < best) best = dist, gamma = e["circulation"].get<double>();
    }
    return gamma;
}

inline void expectPaperFlow(const RunResult& r) {
    ASSERT_EQ(r.status, "ok");
    std::cout << r.summary.dump(1).substr(0, 4000) << "\n";  // the figures, for the record
    const double q = r.summary["discharge_in_target"], qIn = r.summary["discharge_in"], qOut = r.summary["discharge_out"];
    EXPECT_NEAR(qIn / q, 1.0, 0.02);     // q_in within 2%
    EXPECT_NEAR(qOut / qIn, 1.0, 0.03);  // mass conservation within 3% once steady
    // A relatively flat surface downstream: within 1.5 cm over x = 0.3-0.7 m.
    double lo = 1e9, hi = -1e9;
    for (const auto& p : r.summary["surface_profile"])
        if (p[0] > 0.3 && p[0] < 0.7) lo = std::min(lo, p[1].get<double>()), hi = std::max(hi, p[1].get<double>());
    EXPECT_LE(hi - lo, 0.015);
    // The bottom jet (forward along the bed: more than a quarter of v_in) and
    // the reverse-flowing surface roller.
    EXPECT_GT(r.summary["bottom_jet_velocity"].get<double>(), 0.2);
    EXPECT_LT(r.summary["surface_roller_velocity"].get<double>(), 0.0);
}

// The paper's own case (its tailwater and its eddies, issue 3), whatever the
// dimension: the tailwater and the corner eddy near the paper's, and the
// sense of both eddies.
inline void expectPaperTailwaterAndEddies(const RunResult& r) {
    EXPECT_NEAR(r.summary["tailwater_depth"].get<double>(), 0.1127, 0.01);  // within 1 cm of the paper's 11.27 cm
    // The corner eddy near the paper's (5, 5) cm: within half the step
    // height, 5 cm (the paper draws circles a few cm wide by hand, so a closer
    // bound would test the drawing). Over four round-off members: 3.35-3.72 cm.
    EXPECT_LT(distance(r, "corner_eddy", 0.05, 0.05), 0.05);
    // The sense of rotation: clockwise next to the corner's mark,
    // counter-clockwise next to the roller's (25, 10) cm.
    EXPECT_LT(senseNear(r, 0.05, 0.05), 0.0);
    EXPECT_GT(senseNear(r, 0.25, 0.10), 0.0);
}

}  // namespace emps::cases_test

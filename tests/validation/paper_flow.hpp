#pragma once
// The paper's findings on the drop jet that hold at any tailwater (issue 3),
// shared by the paper's case (default suite) and the level outlet (long).
#include <gtest/gtest.h>
#include <iostream>

#include "support.hpp"

namespace emps::cases_test {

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

}  // namespace emps::cases_test

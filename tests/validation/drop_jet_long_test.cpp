// The paper's validation case at full resolution (d = 5 mm, 30 s): label
// `long`, about 10 minutes per case on 2 cores. ./emps test -L long
#include <cmath>
#include <gtest/gtest.h>

#include "support.hpp"

using namespace emps;

namespace {
// Distance from (x, z) to the nearest eddy centre found in the mean flow.
double nearestEddy(const RunResult& r, double x, double z) {
    double best = 1e9;
    for (const auto& e : r.summary["vortices"]) best = std::min(best, std::hypot(e["x"].get<double>() - x, e["z"].get<double>() - z));
    return best;
}

// The paper's findings; its eddy positions only for the paper's own tailwater.
void expectPaperFlow(const RunResult& r, bool paperTailwater) {
    ASSERT_EQ(r.status, "ok");
    std::cout << r.summary.dump(1).substr(0, 4000) << "\n";  // the figures, for the record
    const double q = r.summary["discharge_in_target"], qIn = r.summary["discharge_in"], qOut = r.summary["discharge_out"];
    EXPECT_NEAR(qIn / q, 1.0, 0.02);       // q_in within 2% (issue 3)
    EXPECT_NEAR(qOut / qIn, 1.0, 0.03);    // mass conservation within 3% once steady (issue 3)
    // A relatively flat surface downstream: within 1.5 cm over x = 0.3-0.7 m (issue 3).
    double lo = 1e9, hi = -1e9;
    for (const auto& p : r.summary["surface_profile"])
        if (p[0] > 0.3 && p[0] < 0.7) lo = std::min(lo, p[1].get<double>()), hi = std::max(hi, p[1].get<double>());
    EXPECT_LE(hi - lo, 0.015);
    // The bottom jet (forward along the bed) and the reverse-flowing surface roller.
    EXPECT_GT(r.summary["bottom_jet_velocity"].get<double>(), 0.2);
    EXPECT_LT(r.summary["surface_roller_velocity"].get<double>(), 0.0);
    // Eddy centres near the paper's (25, 10) cm and (5, 5) cm: within half
    // the step height, 5 cm. The paper marks them by hand with circles a few
    // cm wide on its Fig. 2, so a closer bound would test the drawing. They
    // were seen at the paper's tailwater of 11.27 cm; at another tailwater the
    // eddies move, and the paper says nothing of where.
    std::cout << "vortices: " << r.summary["vortices"].dump() << "\n";  // past the dump's cut above
    std::cout << "roller: " << nearestEddy(r, 0.25, 0.10) << " m, corner: " << nearestEddy(r, 0.05, 0.05) << " m\n";
    if (!paperTailwater) return;
    EXPECT_LT(nearestEddy(r, 0.25, 0.10), 0.05);
    EXPECT_LT(nearestEddy(r, 0.05, 0.05), 0.05);
}
}  // namespace

TEST(DropJetLong, PaperCaseWithSill) {
    const RunResult r = cases_test::runCase("drop_jet.toml");
    expectPaperFlow(r, true);
    EXPECT_NEAR(r.summary["tailwater_depth"].get<double>(), 0.1127, 0.01);  // within 1 cm (issue 3)
}

TEST(DropJetLong, TailwaterLevelOutletHoldsTarget) {
    // The flume experiment's 10.92 cm, not the paper's run: eddy positions not compared.
    const RunResult r = cases_test::runCase("drop_jet_level.toml", {"diagnostics.stop_when_steady=true"});
    expectPaperFlow(r, false);
    EXPECT_NEAR(r.summary["tailwater_depth"].get<double>(), 0.1092, 0.003);  // within 3 mm (issue 3)
}

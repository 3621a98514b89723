// The paper's case as shipped (d = 5 mm, 30 s; about 3 minutes on 2 cores) in
// the default suite, with the paper's findings as criteria (issue 17).
// docs/validation.md gives each result's spread over an ensemble of runs that
// differ only by round-off.
#include <cmath>

#include "paper_flow.hpp"

using namespace emps;

namespace {
// Distance of a named eddy's centre (the |Gamma1|-weighted centroid of its
// region) from a point; infinite when the run found no such eddy.
double distance(const RunResult& r, const std::string& eddy, double x, double z) {
    const auto& s = r.summary;
    if (!s.at(eddy + "_x").is_number()) return INFINITY;
    return std::hypot(s[eddy + "_x"].get<double>() - x, s[eddy + "_z"].get<double>() - z);
}
// The circulation of the Gamma1 peak (any sense) nearest to a point: the
// named eddies are chosen by their sense, so their sense is checked here,
// on the unfiltered peaks. NaN (which fails every comparison) without any.
double senseNear(const RunResult& r, double x, double z) {
    double best = INFINITY, gamma = NAN;
    for (const auto& e : r.summary.at("vortices")) {
        const double dist = std::hypot(e["x"].get<double>() - x, e["z"].get<double>() - z);
        if (dist < best) best = dist, gamma = e["circulation"].get<double>();
    }
    return gamma;
}
}  // namespace

// The paper marks its eddies on the velocity vectors at t = 25 s (its
// Fig. 2); these are the eddies of the 20 s mean flow (docs/validation.md).
TEST(DropJetPaper, ShippedCaseReproducesThePaper) {
    const RunResult r = cases_test::runCase("drop_jet.toml");
    cases_test::expectPaperFlow(r);
    EXPECT_NEAR(r.summary["tailwater_depth"].get<double>(), 0.1127, 0.01);  // within 1 cm of the paper's 11.27 cm
    // The corner eddy near the paper's (5, 5) cm: within half the step
    // height, 5 cm (the paper draws circles a few cm wide by hand, so a closer
    // bound would test the drawing). Over four round-off members: 3.35-3.72 cm.
    EXPECT_LT(distance(r, "corner_eddy", 0.05, 0.05), 0.05);
    // The sense of rotation: clockwise next to the corner's mark,
    // counter-clockwise next to the roller's (25, 10) cm.
    EXPECT_LT(senseNear(r, 0.05, 0.05), 0.0);
    EXPECT_GT(senseNear(r, 0.25, 0.10), 0.0);
    // The roller's distance is a known discrepancy (below); printed here.
    std::cout << "roller centre " << distance(r, "roller", 0.25, 0.10) << " m from (25, 10) cm, corner eddy "
              << distance(r, "corner_eddy", 0.05, 0.05) << " m from (5, 5) cm\n";
}

// The counter-clockwise roller within 5 cm of the paper's (25, 10) cm. Over
// four round-off members with the 20 s window its centroid lies 5.53-5.79 cm
// away, every one outside (with the paper's 25-30 s window 4.79-6.09 cm: a
// coin toss); its Gamma1 peaks span x = 18.5-29.5 cm at z = 6.5-7.5 cm, 3 cm
// lower than the paper's mark. ./emps test -L known_discrepancy
TEST(DropJetPaperKnownDiscrepancy, RollerWithinFiveCmOfPaperMark) {
    const RunResult r = cases_test::runCase("drop_jet.toml");
    ASSERT_EQ(r.status, "ok");
    EXPECT_LT(distance(r, "roller", 0.25, 0.10), 0.05);
}

// The paper's case as shipped (d = 5 mm, 30 s; about 3 minutes on 2 cores) in
// the default suite, with the paper's findings as criteria (issue 17).
// docs/validation.md gives each result's spread over an ensemble of runs that
// differ only by round-off.
#include "paper_flow.hpp"

using namespace emps;

using cases_test::distance;

// The paper marks its eddies on the velocity vectors at t = 25 s (its
// Fig. 2); these are the eddies of the 20 s mean flow (docs/validation.md).
TEST(DropJetPaper, ShippedCaseReproducesThePaper) {
    const RunResult r = cases_test::runCase("drop_jet.toml");
    cases_test::expectPaperFlow(r);
    cases_test::expectPaperTailwaterAndEddies(r);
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

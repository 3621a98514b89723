// The level outlet at full resolution (d = 5 mm, early stop): label `long`,
// about 5 minutes on 2 cores. ./emps test -L long
#include "paper_flow.hpp"

using namespace emps;

TEST(DropJetLong, TailwaterLevelOutletHoldsTarget) {
    // The flume experiment's 10.92 cm, not the paper's run: eddy positions are
    // not compared (the paper gives them for its own tailwater only).
    const RunResult r = cases_test::runCase("drop_jet_level.toml", {"diagnostics.stop_when_steady=true"});
    cases_test::expectPaperFlow(r);
    EXPECT_NEAR(r.summary["tailwater_depth"].get<double>(), 0.1092, 0.003);  // within 3 mm (issue 3)
}

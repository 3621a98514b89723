// The paper's case in 3D (cases/3d/drop_jet.toml: the channel 10 cm wide
// between side walls, d = 1 cm, 30 s; about 35 minutes on 2 cores, label
// long, run as 3d:...). Issue 21 asks for the paper's findings of the 2D
// case: the same criteria as DropJetPaper.ShippedCaseReproducesThePaper,
// on the quantities per metre of width and the mean flow averaged across it.
#include "paper_flow.hpp"

using namespace emps;

TEST(DropJet3D, ChannelReproducesThePaper) {
    const RunResult r = cases_test::runCase("3d/drop_jet.toml");
    cases_test::expectPaperFlow(r);
    cases_test::expectPaperTailwaterAndEddies(r);
    std::cout << "roller centre " << cases_test::distance(r, "roller", 0.25, 0.10) << " m from (25, 10) cm\n";
}

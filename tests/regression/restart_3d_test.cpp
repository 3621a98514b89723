// Checkpoint and restart in 3D (issue 21; run as 3d:...): the 3D channel
// (open channel across the width, side walls, the collision model) stopped
// and resumed equals the run that went through, bit for bit; a 3D block's
// quaternion state comes back within the tolerance Bullet's lost contact
// cache allows (restart_test.cpp says why).
#include "restart_support.hpp"

using namespace emps;
using namespace emps::restart_test;

// 0.1 s of the 3D channel (63,000 particles at d = 1 cm), stopped at 0.05 s:
// the inflow has entered 4 columns across the width by then.
TEST(Restart3D, StoppedAndResumedChannelEqualsUninterrupted) {
    const std::vector<std::string> jet = {"time.output_interval=0.025", "time.checkpoint_interval=0.05",
                                          "diagnostics.average_window=0.025"};
    expectResumedEqualsWhole("jet3", "3d/drop_jet.toml", jet, 0.05, 0.1);
}

// The floating block (6 x 6 x 3 cm, 500 kg/m^3) released from rest at d = 1 cm,
// stopped at 0.1 s and resumed to 0.25 s: its centre within 1e-6 of its
// height and its orientation within 1e-6 of the uninterrupted run's.
TEST(Restart3D, ResumedBlockStaysWithinToleranceOfUninterrupted) {
    const std::vector<std::string> small = {"particles.spacing=0.01", "time.dt=2e-4", "time.checkpoint_interval=0.05"};
    const std::string a = tempDir("blk3_a"), b = tempDir("blk3_b");
    const RunResult whole = runInto(a, "3d/floating_block.toml", small, 0.25);
    ASSERT_EQ(runInto(b, "3d/floating_block.toml", small, 0.1).status, "ok");
    const RunResult resumed = runInto(b, "3d/floating_block.toml", small, 0.25, true);
    ASSERT_EQ(resumed.status, "ok");
    const auto& wb = whole.summary["blocks"][0];
    const auto& rb = resumed.summary["blocks"][0];
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(rb["final"][k].get<double>(), wb["final"][k].get<double>(), 1e-6 * 0.03);
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(rb["final_orientation"][k].get<double>(), wb["final_orientation"][k].get<double>(), 1e-6);
    std::filesystem::remove_all(a);
    std::filesystem::remove_all(b);
}

// Checkpoint and restart (issue 6): a run stopped and resumed from its
// checkpoint equals the run that went through, bit for bit for the fluid
// (at any thread count); with blocks within the tolerance Bullet allows.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <iterator>
#include <thread>

#include "app/checkpoint.hpp"
#include "restart_support.hpp"

using namespace emps;
using namespace emps::restart_test;

namespace {
// The drop jet holds the most state: inflow buffer, outflow counts, averaging
// sums, steadiness blocks. Window 0.3 s: it opens after the stop at 0.5 s.
const std::vector<std::string> kJet = {"particles.spacing=0.01", "time.dt=2e-4", "time.output_interval=0.1",
                                       "time.checkpoint_interval=0.2", "diagnostics.average_window=0.3"};
}  // namespace

TEST(Restart, StoppedAndResumedDropJetEqualsUninterrupted) { expectResumedEqualsWhole("jet", "drop_jet.toml", kJet, 0.5, 1.0); }

// With per-particle skins the checkpoint also carries each particle's
// allowance and the last step's largest speed, which the next search reads.
TEST(Restart, StoppedAndResumedWithPerParticleSkinsEqualsUninterrupted) {
    std::vector<std::string> o = kJet;
    o.insert(o.end(), {"numerics.neighbour_skin=0.25", "numerics.neighbour_min_skin=0.05"});
    expectResumedEqualsWhole("jet_skins", "drop_jet.toml", o, 0.5, 1.0);
}

// Frames and checkpoints written by the writer thread (the default) are the
// ones the stepping thread writes: the same frames, index and checkpoint.
TEST(Output, BackgroundWriterWritesWhatTheSteppingThreadWrites) {
    const std::string a = tempDir("io_bg"), b = tempDir("io_fg");
    const RunResult bg = runInto(a, "drop_jet.toml", kJet, 0.5, false, true);
    const RunResult fg = runInto(b, "drop_jet.toml", kJet, 0.5, false, false);
    ASSERT_EQ(bg.status, "ok");
    EXPECT_EQ(physics(bg.summary), physics(fg.summary));
    const auto framesA = framePositions(a), framesB = framePositions(b);
    EXPECT_EQ(framesA.size(), 6u);  // t = 0, 0.1, ..., 0.5
    EXPECT_TRUE(framesA == framesB);
    EXPECT_EQ(fileText(a + "/run.xmf"), fileText(b + "/run.xmf"));
    expectSameParticles(readCheckpoint(a).sim.particles, readCheckpoint(b).sim.particles);
    EXPECT_EQ(readCheckpoint(a).run, readCheckpoint(b).run);
    std::filesystem::remove_all(a);
    std::filesystem::remove_all(b);
}

// SIGINT writes a checkpoint; resuming it reaches the same end state as a run
// that was never stopped, whatever step the signal hit. The averaging window
// (0.1...1 s) is open when the signal comes: its sums carry over.
TEST(Restart, SigintThenResumeEqualsUninterrupted) {
    const std::string a = tempDir("int_a"), b = tempDir("int_b");
    auto small = kJet;
    small.back() = "diagnostics.average_window=0.9";
    const RunResult whole = runInto(a, "drop_jet.toml", small, 1.0);
    ASSERT_EQ(whole.status, "ok");
    // The signal follows the first checkpoint (t = 0.2 s), not a wall-clock
    // delay, whose simulated time depends on the machine's load (the test
    // failed under ctest -j2 with a 300 ms delay).
    std::thread killer = cases_test::sigintAfterFirstCheckpoint(b);
    const RunResult stopped = runInto(b, "drop_jet.toml", small, 1.0);
    killer.join();
    ASSERT_EQ(stopped.status.rfind("interrupted by signal", 0), 0u) << stopped.status;
    EXPECT_TRUE(std::filesystem::exists(checkpointPath(b)));
    EXPECT_EQ(readCheckpoint(b).sim.steps, stopped.summary["steps"].get<long>());
    EXPECT_GT(stopped.summary["simulated_time"].get<double>(), 0.1);  // inside the window
    const RunResult resumed = runInto(b, "drop_jet.toml", small, 1.0, true);
    ASSERT_EQ(resumed.status, "ok");
    EXPECT_EQ(physics(resumed.summary), physics(whole.summary));
    expectSameParticles(readCheckpoint(b).sim.particles, readCheckpoint(a).sim.particles);
    EXPECT_EQ(frameCount(b), frameCount(a));  // the frame written on the signal is dropped
    std::filesystem::remove_all(a);
    std::filesystem::remove_all(b);
}

TEST(Restart, RefusesWithoutCheckpointOrWithAnotherCase) {
    const std::string dir = tempDir("refuse");
    const std::vector<std::string> small = {"particles.spacing=0.02", "time.dt=4e-4"};
    EXPECT_THROW(runInto(dir, "hydrostatic.toml", small, 0.1, true), CaseError);
    ASSERT_EQ(runInto(dir, "hydrostatic.toml", small, 0.1).status, "ok");
    auto other = small;
    other.push_back("fluid.sound_speed=12");
    EXPECT_THROW(runInto(dir, "hydrostatic.toml", other, 0.2, true), CaseError);
    // A later end whose averaging half starts after the checkpoint is fine; one
    // that would average over samples already mixed into the old sums is refused.
    EXPECT_EQ(runInto(dir, "hydrostatic.toml", small, 0.3, true).status, "ok");
    EXPECT_THROW(runInto(dir, "hydrostatic.toml", small, 0.4, true), CaseError);
    std::filesystem::remove_all(dir);
}

// With blocks the checkpoint holds each body's pose and velocity, but not
// Bullet's contact cache (warm-start impulses) nor its quaternion to the last
// bit (the pose is stored as an angle). A resumed run is therefore close to,
// not identical with, the uninterrupted one. Bound: 1e-6 of the block's size
// on its path after 0.25 s more; a lost pose or velocity moves it by orders of
// magnitude more (the floating block sinks ~1 mm in that time).
TEST(Restart, ResumedBlocksStayWithinToleranceOfUninterrupted) {
    for (const char* name : {"floating_block.toml", "resting_block.toml"}) {
        const std::string a = tempDir("blk_a"), b = tempDir("blk_b");
        const std::vector<std::string> small = {"particles.spacing=0.01", "time.dt=2e-4", "time.checkpoint_interval=0.1"};
        const RunResult whole = runInto(a, name, small, 0.4);
        ASSERT_EQ(runInto(b, name, small, 0.15).status, "ok");
        const RunResult resumed = runInto(b, name, small, 0.4, true);
        ASSERT_EQ(resumed.status, "ok");
        const auto& wb = whole.summary["blocks"][0];
        const auto& rb = resumed.summary["blocks"][0];
        const double size = 0.05, tol = 1e-6 * size;
        for (int k = 0; k < 2; ++k) EXPECT_NEAR(rb["final"][k].get<double>(), wb["final"][k].get<double>(), tol) << name;
        EXPECT_NEAR(rb["final"][2].get<double>(), wb["final"][2].get<double>(), 1e-6) << name;
        std::printf("%s: resumed - uninterrupted final x, z: %.3g, %.3g m\n", name,
                    rb["final"][0].get<double>() - wb["final"][0].get<double>(),
                    rb["final"][1].get<double>() - wb["final"][1].get<double>());
        std::filesystem::remove_all(a);
        std::filesystem::remove_all(b);
    }
}

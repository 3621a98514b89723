// SIGINT during a run: the run stops at the next step with a status that says
// so, writes a last frame and its summary, and leaves run.h5 readable.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <thread>

#include "support.hpp"

using namespace emps;

TEST(Interrupt, SigintLeavesReadableOutput) {
    const std::string dir = (std::filesystem::temp_directory_path() / "emps_interrupt_test").string();
    std::filesystem::remove_all(dir);
    // The shipped dam break (to t = 0.3 s); the signal follows its first
    // checkpoint (t = 0.05 s), not a wall-clock delay: a fast enough machine
    // would finish the run before any fixed delay.
    Scene scene = buildScene(loadCaseTable(cases_test::casePath("dam_break.toml"), {"time.checkpoint_interval=0.05"}));
    RunOptions opt;
    opt.outDir = dir;
    opt.progress = false;
    std::thread killer = cases_test::sigintAfterFirstCheckpoint(dir);
    const RunResult r = runScene(scene, opt);
    killer.join();
    EXPECT_EQ(r.status.rfind("interrupted by signal", 0), 0u) << r.status;
    EXPECT_LT(r.summary["simulated_time"].get<double>(), 0.3);
    // summary.json on disk says why, and run.h5 opens with its frames.
    std::ifstream in(dir + "/summary.json");
    ASSERT_TRUE(in);
    EXPECT_EQ(nlohmann::json::parse(in)["status"], r.status);
    const hid_t f = H5Fopen((dir + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    H5G_info_t info;
    ASSERT_GE(H5Gget_info_by_name(f, "frames", &info, H5P_DEFAULT), 0);
    EXPECT_GE(info.nlinks, 2u);  // the initial frame and the one written on the signal
    H5Fclose(f);
    std::filesystem::remove_all(dir);
}

#pragma once
// What the restart tests of both dimensions share: a run into a directory
// (stopped or resumed) and the comparison of two particle sets to the last bit.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <iterator>
#include <string>
#include <vector>

#include "app/checkpoint.hpp"
#include "support.hpp"

namespace emps::restart_test {

inline std::string tempDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("emps_restart_" + name);
    std::filesystem::remove_all(dir);
    return dir.string();
}

inline RunResult runInto(const std::string& dir, const std::string& caseName, const std::vector<std::string>& overrides,
                  double endTime, bool resume = false, bool backgroundOutput = true) {
    Scene scene = buildScene(loadCaseTable(cases_test::casePath(caseName), overrides));
    RunOptions opt;
    opt.outDir = dir;
    opt.progress = false;
    opt.endTime = endTime;
    opt.resume = resume;
    opt.backgroundOutput = backgroundOutput;
    return runScene(scene, opt);
}

using cases_test::physics;

// Every frame's positions, in the order of the frames.
inline std::vector<std::vector<double>> framePositions(const std::string& dir) {
    std::vector<std::vector<double>> frames;
    const hid_t f = H5Fopen((dir + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return frames;
    for (int k = 0;; ++k) {
        char name[64];
        std::snprintf(name, sizeof name, "frames/%06d/position", k);
        if (H5Lexists(f, "frames", H5P_DEFAULT) <= 0 || H5Oexists_by_name(f, name, H5P_DEFAULT) <= 0) break;
        const hid_t set = H5Dopen2(f, name, H5P_DEFAULT);
        const hid_t space = H5Dget_space(set);
        std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
        H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        H5Sclose(space);
        H5Dclose(set);
        frames.push_back(std::move(v));
    }
    H5Fclose(f);
    return frames;
}

inline std::string fileText(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline int frameCount(const std::string& dir) {
    const hid_t f = H5Fopen((dir + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return -1;
    H5G_info_t info;
    H5Gget_info_by_name(f, "frames", &info, H5P_DEFAULT);
    H5Fclose(f);
    return static_cast<int>(info.nlinks);
}

inline void expectSameParticles(const Particles& a, const Particles& b) {
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.id, b.id);
    EXPECT_TRUE(a.pos == b.pos) << "positions differ";
    EXPECT_TRUE(a.vel == b.vel) << "velocities differ";
    EXPECT_EQ(a.pressure, b.pressure);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.nextId, b.nextId);
}

// A run of the case stopped at `stop` and resumed to `end` against one that
// went through: the same summary but for the wall clock, the same particles
// to the last bit at the end, and as many frames.
inline void expectResumedEqualsWhole(const std::string& name, const std::string& caseName,
                                     const std::vector<std::string>& overrides, double stop, double end) {
    const std::string a = tempDir(name + "_a"), b = tempDir(name + "_b");
    const RunResult whole = runInto(a, caseName, overrides, end);
    ASSERT_EQ(whole.status, "ok");
    ASSERT_EQ(runInto(b, caseName, overrides, stop).status, "ok");
    const RunResult resumed = runInto(b, caseName, overrides, end, true);
    ASSERT_EQ(resumed.status, "ok");
    EXPECT_EQ(physics(resumed.summary), physics(whole.summary));
    expectSameParticles(readCheckpoint(b).sim.particles, readCheckpoint(a).sim.particles);
    EXPECT_EQ(frameCount(b), frameCount(a));
    std::filesystem::remove_all(a);
    std::filesystem::remove_all(b);
}

}  // namespace emps::restart_test

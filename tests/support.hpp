#pragma once
// Helpers shared by the validation and regression tests: run a shipped case
// through the library (no command line), with overrides.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "app/checkpoint.hpp"
#include "app/run.hpp"
#include "cases/case_file.hpp"
#include "coupling/blocks.hpp"
#include "fluid/solver.hpp"

namespace emps::cases_test {

inline std::string casePath(const std::string& name) { return std::string(EMPS_SOURCE_DIR) + "/cases/" + name; }

inline RunResult runCase(const std::string& name, const std::vector<std::string>& overrides = {},
                         std::optional<double> endTime = std::nullopt) {
    Scene scene = buildScene(loadCaseTable(casePath(name), overrides));
    RunOptions opt;
    opt.progress = false;
    opt.frames = false;
    opt.endTime = endTime;
    return runScene(scene, opt);
}

// A scene's fluid and blocks coupled by hand, step by step, for tests that
// read each step's boundary forces (the momentum tests): the blocks see the
// scene's solids as fixed boxes, and the solver starts with the blocks'
// particles beside the scene's.
struct CoupledBlocks {
    BlockCoupling blocks;
    Solver solver;
    explicit CoupledBlocks(const Scene& s)
        : blocks(s.rigid->blocks, solidBoxes(s), s.res.spacing, s.fluid.gravity, s.rigid->substeps, s.rigid->margin),
          solver(s.fluid, withBlocks(s.particles, blocks), s.domain) {}
    // One coupled step in the simulation's order: the fluid step with the
    // boundary forces summed, then the blocks moved under them. Returns the
    // solver's fault, if any.
    std::optional<Fault> step() {
        solver.setBoundaryForces(true);
        solver.step();
        if (auto fault = solver.check()) return fault;
        blocks.afterStep(solver.editParticles(), solver.boundaryForce(), solver.params().dt);
        return std::nullopt;
    }

private:
    static std::vector<Box> solidBoxes(const Scene& s) {
        std::vector<Box> fixed;
        for (const auto& sh : s.geometry.solids) fixed.push_back(sh.box);
        return fixed;
    }
    static Particles withBlocks(Particles p, BlockCoupling& b) {
        b.addParticles(p);
        return p;
    }
};

// The summary without what depends on the wall clock.
inline nlohmann::json physics(nlohmann::json j) {
    for (const char* k : {"wall_seconds", "particle_steps_per_second", "step_seconds", "output_seconds",
                          "checkpoint_seconds", "start_time"})
        j.erase(k);
    return j;
}

// The series [[t, value], ...] of the probe called name in a run's summary.
// A run without it throws: a comparison over no samples would pass.
inline const nlohmann::json& probeSeries(const RunResult& r, const std::string& name) {
    if (const auto probes = r.summary.find("probes"); probes != r.summary.end())
        for (const auto& probe : *probes)
            if (probe.at("name") == name) return probe.at("series");
    throw std::runtime_error("the run has no probe named " + name);
}

// A thread that raises SIGINT once a run has written its first checkpoint in
// dir (or after two minutes): a signal after a wall-clock delay would come at a
// simulated time that depends on the machine's speed and load.
inline std::thread sigintAfterFirstCheckpoint(const std::string& dir) {
    return std::thread([dir] {
        const auto giveUp = std::chrono::steady_clock::now() + std::chrono::minutes(2);
        while (!std::filesystem::exists(checkpointPath(dir)) && std::chrono::steady_clock::now() < giveUp)
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        std::raise(SIGINT);
    });
}

// The rows of a two-column CSV in tests/data (comment lines start with '#',
// the header with a letter). A missing file throws: a comparison over no
// data would pass.
inline Series referenceData(const std::string& name) {
    const std::string path = std::string(EMPS_SOURCE_DIR) + "/tests/data/" + name;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("no reference data at " + path);
    Series rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || std::isalpha(static_cast<unsigned char>(line[0]))) continue;
        std::stringstream ss(line);
        double a, b;
        char comma = 0;
        // A row that is not two numbers is an error, not a silent zero.
        if (!(ss >> a >> comma >> b) || comma != ',') throw std::runtime_error("not a row of two numbers in " + path + ": " + line);
        rows.push_back({a, b});
    }
    return rows;
}

// Linear interpolation of a [t, value] series at time t.
inline double interpolate(const Series& s, double t) {
    for (std::size_t k = 1; k < s.size(); ++k)
        if (s[k][0] >= t) {
            const double f = (t - s[k - 1][0]) / (s[k][0] - s[k - 1][0]);
            return s[k - 1][1] + f * (s[k][1] - s[k - 1][1]);
        }
    return s.back()[1];
}

}  // namespace emps::cases_test

#pragma once
// Runs a scene: the simulation (sim/) in a loop of output, checkpoints,
// signals, progress and the summary.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "diagnostics/metrics.hpp"
#include "cases/scene.hpp"

namespace emps {

struct RunOptions {
    std::string outDir;               // empty: write no files (tests)
    std::optional<double> endTime;    // overrides time.end
    bool progress = true;             // progress line with ETA on the terminal
    bool frames = true;               // particle frames in run.h5 / run.xmf
    bool resume = false;              // continue from outDir/checkpoint.h5
    // Frames and checkpoints written by a thread of their own while the steps
    // go on (false: by the stepping thread, as a measure of what that costs).
    bool backgroundOutput = true;
};

struct RunResult {
    std::string status = "ok";        // "ok" or why the run stopped
    nlohmann::json summary;           // what summary.json holds
    std::map<std::string, Series> series;
};

// Releases the scene's particles once the simulation holds its own: a copy
// of the initial state for the whole run would be a sixth of a 3D run's memory.
RunResult runScene(Scene& scene, const RunOptions& options);

}  // namespace emps

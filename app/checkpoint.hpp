#pragma once
// Checkpoints: a simulation's state (sim/state.hpp) and the run's own
// bookkeeping (the case it was written with, the thread count, the frames
// written), in one HDF5 file.
#include <nlohmann/json.hpp>
#include <string>

#include "sim/state.hpp"

namespace emps {

struct Checkpoint {
    SimState sim;
    nlohmann::json run;  // the run's keys: "case", "threads", "frame_times", "frame_counts"
};

// dir/checkpoint.h5, written to a temporary and renamed over the old one: an
// interrupted write leaves the previous checkpoint whole.
void writeCheckpoint(const std::string& dir, const Checkpoint& c);
// Throws CaseError when dir holds no checkpoint.
Checkpoint readCheckpoint(const std::string& dir);
std::string checkpointPath(const std::string& dir);

}  // namespace emps

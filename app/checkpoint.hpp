#pragma once
// Checkpoints: everything a run needs to continue bit for bit (particles,
// clocks, inflow/outflow, blocks and Bullet bodies, metrics' running sums,
// the frames written). The scheme uses no random numbers, so there are no
// seeds to keep.
#include <nlohmann/json.hpp>
#include <string>

#include "coupling/blocks.hpp"
#include "fluid/particles.hpp"

namespace emps {

struct Checkpoint {
    Particles particles;
    double time = 0;
    long steps = 0;
    nlohmann::json state;  // everything else, by owner ("solver", "channel", "blocks", ...)
    std::vector<Vec> searchPositions;  // the solver's last pair search (Solver::resumePairs)
    std::vector<std::uint8_t> searchNeeds;
};

// dir/checkpoint.h5, written to a temporary and renamed over the old one: an
// interrupted write leaves the previous checkpoint whole.
void writeCheckpoint(const std::string& dir, const Checkpoint& c);
// Throws CaseError when dir holds no checkpoint.
Checkpoint readCheckpoint(const std::string& dir);
std::string checkpointPath(const std::string& dir);
// The blocks' part of a checkpoint (poses, velocities, loads, histories).
nlohmann::json blocksToJson(const BlockCoupling::State& s);
BlockCoupling::State blocksFromJson(const nlohmann::json& j);

}  // namespace emps

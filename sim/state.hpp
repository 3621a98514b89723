#pragma once
// Everything a simulation needs to continue bit for bit, as one plain
// struct. The scheme uses no random numbers, so there are no seeds to keep.
#include <nlohmann/json.hpp>
#include <optional>

#include "coupling/blocks.hpp"
#include "fluid/open_channel.hpp"
#include "fluid/solver.hpp"

namespace emps {

struct SimState {
    Particles particles;
    double time = 0;
    long steps = 0;
    long rebuilds = 0, compactions = 0;           // the solver's counters
    Solver::SearchState search;                   // the pairs' last search (Solver::resumePairs)
    std::optional<OpenChannel::State> channel;    // inflow and outflow
    std::optional<BlockCoupling::State> blocks;   // Bullet bodies, loads and histories
    nlohmann::json metrics;                       // the diagnostics' running sums
    nlohmann::json probes;                        // the probes' series (null without probes)
};

// All but the particles, the search and the clock, which a checkpoint
// stores as datasets and attributes of their own.
nlohmann::json stateToJson(const SimState& s);
void stateFromJson(const nlohmann::json& j, SimState& s);

}  // namespace emps

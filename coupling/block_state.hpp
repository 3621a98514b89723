#pragma once
// The blocks' part of a checkpoint (poses, velocities, loads, histories) as
// JSON: the checkpoint file needs no rigid-body types.
#include <nlohmann/json.hpp>

#include "coupling/blocks.hpp"

namespace emps {

nlohmann::json blocksToJson(const BlockCoupling::State& s);
BlockCoupling::State blocksFromJson(const nlohmann::json& j);

}  // namespace emps

#pragma once
// The blocks' part of a checkpoint (poses, velocities, loads, histories) as
// JSON: the checkpoint file needs no rigid-body types.
#include <cmath>
#include <nlohmann/json.hpp>

#include "coupling/blocks.hpp"

namespace emps {

nlohmann::json blocksToJson(const BlockCoupling::State& s);
BlockCoupling::State blocksFromJson(const nlohmann::json& j);
// A number, or null where it is not finite (no water, no sample): a NaN in a
// json value would also make two equal documents unequal.
inline nlohmann::json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace emps

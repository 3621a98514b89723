#pragma once
// The blocks' part of a checkpoint (poses, velocities, loads, histories) as
// JSON: the checkpoint file needs no rigid-body types.
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "coupling/blocks.hpp"

namespace emps {

nlohmann::json blocksToJson(const BlockCoupling::State& s);
BlockCoupling::State blocksFromJson(const nlohmann::json& j);
// A block's quantities as flat numbers (checkpoint rows, run.h5 series): a
// vector's kDim components, an orientation (2D: the angle; 3D: the
// quaternion w, x, y, z), a spin (2D: one number; 3D: three).
std::vector<double> components(const Vec& v);
std::vector<double> components(const Orientation& o);
std::vector<double> spinComponents(const Spin& w);
// A number, or null where it is not finite (no water, no sample): a NaN in a
// json value would also make two equal documents unequal.
inline nlohmann::json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace emps

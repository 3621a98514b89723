#pragma once
// The blocks' part of summary.json and run.h5: per block where it started
// and ended, how far it went, when it first moved, whether it was dislodged,
// and the hydraulic indicators of the flow it stood in (README, "Output").
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cases/scene.hpp"
#include "diagnostics/metrics.hpp"

namespace emps {

// The columns of /blocks/N/series in run.h5, one row per output time (their
// names are the dataset's `columns` attribute): 2D t, x, z, angle, u, w,
// angular velocity, fx, fz, torque, contact, approach and top velocity; 3D
// the vectors with three components and the orientation as a quaternion.
inline constexpr std::size_t kBlockSeriesColumns = kDim == 3 ? 23 : 13;

// windowStart: a block that never moves has its indicators averaged from
// then on (and after the release); one that moves, from its release up to
// its first motion.
nlohmann::json blockSummary(const Scene& scene, const BlockCoupling& blocks, double windowStart,
                            std::vector<NamedArray>& arrays);
// Series blockN_x, blockN_z, blockN_angle (3D: the turn from upright), blockN_fz at output times.
void addBlockSeries(const BlockCoupling& blocks, std::map<std::string, Series>& series);

}  // namespace emps

#include "diagnostics/blocks.hpp"

#include <cmath>
#include <fmt/format.h>

namespace emps {

nlohmann::json blockSummary(const Rigid& rigid, const BlockCoupling& bc, std::vector<NamedArray>& arrays) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t b = 0; b < bc.count(); ++b) {
        const auto& h = bc.history()[b];
        const auto& spec = bc.specs()[b];
        double maxDisp = 0, maxRot = 0;
        nlohmann::json firstMotion = nullptr;
        std::vector<double> rows;
        for (const auto& s : h) {
            const double disp = (s.center - spec.center).norm(), rot = std::abs(s.angle - spec.angle);
            maxDisp = std::max(maxDisp, disp);
            maxRot = std::max(maxRot, rot);
            if (firstMotion.is_null() && disp > rigid.motionThreshold) firstMotion = s.t;
            rows.insert(rows.end(), {s.t, s.center[0], s.center[kUp], s.angle, s.velocity[0], s.velocity[kUp],
                                     s.angularVelocity, s.force[0], s.force[kUp], s.torque, s.contact ? 1.0 : 0.0});
        }
        const auto& last = h.back();
        const double size = spec.size.minCoeff();
        list.push_back({{"id", b},
                        {"initial", {spec.center[0], spec.center[kUp], spec.angle}},
                        {"final", {last.center[0], last.center[kUp], last.angle}},
                        {"max_displacement", maxDisp},
                        {"max_rotation", maxRot},
                        {"first_motion_time", firstMotion},
                        {"dislodged", maxDisp > rigid.dislodgedFraction * size || maxRot > rigid.dislodgedAngle},
                        {"size", {spec.size[0], spec.size[kUp]}},
                        {"density", spec.density},
                        {"mass", spec.density * spec.size.prod()},
                        {"final_fluid_force", {last.force[0], last.force[kUp]}}});
        arrays.push_back({fmt::format("blocks/{}/series", b), std::move(rows), h.size(), kBlockSeriesColumns});
    }
    return list;
}

void addBlockSeries(const BlockCoupling& blocks, std::map<std::string, Series>& series) {
    for (std::size_t b = 0; b < blocks.count(); ++b)
        for (const auto& h : blocks.history()[b]) {
            series[fmt::format("block{}_x", b)].push_back({h.t, h.center[0]});
            series[fmt::format("block{}_z", b)].push_back({h.t, h.center[kUp]});
            series[fmt::format("block{}_angle", b)].push_back({h.t, h.angle});
            series[fmt::format("block{}_fz", b)].push_back({h.t, h.force[kUp]});
        }
}

}  // namespace emps

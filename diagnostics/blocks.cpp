#include "diagnostics/blocks.hpp"

#include <cmath>
#include <fmt/format.h>

#include "coupling/block_state.hpp"

namespace emps {

namespace {
// Mean and peak of the samples in the window; NaN samples (no water) left out.
struct Stat {
    double sum = 0, peak = -INFINITY;
    long n = 0;
    void add(double v) {
        if (std::isnan(v)) return;
        sum += v, peak = std::max(peak, v), ++n;
    }
    double mean() const { return n ? sum / n : NAN; }
};

// The engineer's numbers for one block, over its samples from t0 to t1:
// velocities, Isbash's coefficient, a mobility number, drag and lift (the
// vertical fluid force beyond Archimedes' rho g V) and their coefficients
// on the approach velocity.
void addIndicators(nlohmann::json& j, const BlockSpec& spec, const std::vector<BlockSample>& h, double t0, double t1,
                   double rho, double g) {
    Stat approach, top, drag, lift;
    const double buoyancy = rho * g * spec.size.prod();
    // The areas the coefficients divide by: per metre of width in 2D.
    double frontal = spec.size[kUp], plan = spec.size[0];
    if (kDim == 3) frontal *= spec.size[1], plan *= spec.size[1];
    for (const auto& s : h)
        if (s.t >= t0 - 1e-9 && s.t <= t1 + 1e-9) {
            approach.add(s.approach), top.add(s.top), drag.add(s.force[0]), lift.add(s.force[kUp] - buoyancy);
        }
    const double delta = spec.density / rho - 1.0, D = spec.size.minCoeff(), U = approach.mean();
    const double q = 0.5 * rho * U * U;
    // A block released after the run's end has no window.
    j["indicator_window"] = t0 <= t1 ? nlohmann::json{t0, t1} : nlohmann::json(nullptr);
    j["relative_density"] = delta;
    j["approach_velocity"] = numberOrNull(U);
    j["top_velocity"] = numberOrNull(top.mean());
    j["isbash_c"] = numberOrNull(delta > 0 ? U / std::sqrt(2 * g * delta * D) : NAN);
    j["mobility"] = numberOrNull(delta > 0 ? top.mean() * top.mean() / (g * delta * D) : NAN);
    j["mean_drag"] = numberOrNull(drag.mean());
    j["peak_drag"] = numberOrNull(drag.n ? drag.peak : NAN);
    j["mean_lift"] = numberOrNull(lift.mean());
    j["peak_lift"] = numberOrNull(lift.n ? lift.peak : NAN);
    j["drag_coefficient"] = numberOrNull(q > 0 ? drag.mean() / (q * frontal) : NAN);
    j["lift_coefficient"] = numberOrNull(q > 0 ? lift.mean() / (q * plan) : NAN);
}

#if EMPS_DIM == 3
// The turn from the initial orientation, rad: the angle of the rotation
// between them, about whatever axis.
double turnFrom(const Orientation& initial, const Orientation& now) {
    return Eigen::AngleAxisd(initial.conjugate() * now).angle();
}
#else
double turnFrom(const Orientation& initial, const Orientation& now) { return now - initial; }
#endif

// A series row's numbers (kBlockSeriesColumns): t, the centre, the
// orientation, the velocity, the angular velocity, the force, the torque,
// contact, approach and top velocity.
void appendRow(std::vector<double>& rows, const BlockSample& s) {
    rows.push_back(s.t);
    for (const auto& part : {components(s.center), components(s.angle), components(s.velocity),
                             spinComponents(s.angularVelocity), components(s.force), spinComponents(s.torque)})
        rows.insert(rows.end(), part.begin(), part.end());
    rows.insert(rows.end(), {s.contact ? 1.0 : 0.0, s.approach, s.top});
}
constexpr const char* kSeriesColumns =
    kDim == 3 ? "t,x,y,z,qw,qx,qy,qz,u,v,w,angular_velocity_x,angular_velocity_y,angular_velocity_z,fx,fy,fz,"
                "torque_x,torque_y,torque_z,contact,approach_velocity,top_velocity"
              : "t,x,z,angle,u,w,angular_velocity,fx,fz,torque,contact,approach_velocity,top_velocity";
constexpr const char* kSeriesUnits = kDim == 3 ? "s,m,m,m,1,1,1,1,m/s,m/s,m/s,rad/s,rad/s,rad/s,N,N,N,N m,N m,N m,1,m/s,m/s"
                                               : "s,m,m,rad,m/s,m/s,rad/s,N/m,N/m,N m/m,1,m/s,m/s";
}  // namespace

nlohmann::json blockSummary(const Scene& scene, const BlockCoupling& bc, double windowStart, std::vector<NamedArray>& arrays) {
    const Rigid& rigid = *scene.rigid;
    const double rho = scene.fluid.density, g = scene.fluid.gravity.norm();
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t b = 0; b < bc.count(); ++b) {
        const auto& h = bc.history()[b];
        const auto& spec = bc.specs()[b];
        double maxDisp = 0, maxRot = 0, turned = 0;
        Orientation previous = spec.angle;
        nlohmann::json firstMotion = nullptr;
        std::vector<double> rows;
        // The mean position over the last half of the run (a floating block's bob averaged out).
        const double half = 0.5 * h.back().t;
        Vec meanSum = Vec::Zero();
        long meanCount = 0;
        for (const auto& s : h) {
            if (s.t >= half) meanSum += s.center, ++meanCount;
            // Bullet's angle wraps at +-pi; the rotation of a tumbling block goes on (samples less than
            // half a turn apart). In 3D: the turn from the initial orientation (at most pi).
            if (kDim == 3) {
                turned = turnFrom(spec.angle, s.angle);
            } else {
                turned += std::remainder(turnFrom(previous, s.angle), 2 * M_PI);
                previous = s.angle;
            }
            const double disp = (s.center - spec.center).norm(), rot = std::abs(turned);
            maxDisp = std::max(maxDisp, disp);
            maxRot = std::max(maxRot, rot);
            if (firstMotion.is_null() && disp > rigid.motionThreshold) firstMotion = s.t;
            appendRow(rows, s);
        }
        const auto& last = h.back();
        const Vec mean = meanSum / static_cast<double>(meanCount);
        const double size = spec.size.minCoeff();
        // 2D: [x, z, angle]; 3D: [x, y, z], the orientation beside it.
        std::vector<double> initial = components(spec.center), final = components(last.center);
        if (kDim == 2) initial.push_back(components(spec.angle)[0]), final.push_back(components(last.angle)[0]);
        list.push_back({{"id", b},
                        {"initial", initial},
                        {"final", final},
                        {"mean_position", components(mean)},
                        {"max_displacement", maxDisp},
                        {"max_rotation", maxRot},
                        {"first_motion_time", firstMotion},
                        {"dislodged", maxDisp > rigid.dislodgedFraction * size || maxRot > rigid.dislodgedAngle},
                        {"size", components(spec.size)},
                        {"density", spec.density},
                        {"mass", spec.density * spec.size.prod()},
                        {"friction", spec.friction},
                        {"final_fluid_force", components(last.force)}});
        if (kDim == 3) {
            list.back()["initial_orientation"] = components(spec.angle);
            list.back()["final_orientation"] = components(last.angle);
        }
        // A block that stays: the averaging window. One that moves: from its
        // release up to its first motion, the flow that moved it.
        if (firstMotion.is_null()) addIndicators(list.back(), spec, h, std::max(windowStart, rigid.releaseTime), last.t, rho, g);
        else addIndicators(list.back(), spec, h, rigid.releaseTime, firstMotion.get<double>(), rho, g);
        arrays.push_back({fmt::format("blocks/{}/series", b), std::move(rows), h.size(), kBlockSeriesColumns,
                          kSeriesColumns, kSeriesUnits});
    }
    return list;
}

void addBlockSeries(const BlockCoupling& blocks, std::map<std::string, Series>& series) {
    for (std::size_t b = 0; b < blocks.count(); ++b)
        for (const auto& h : blocks.history()[b]) {
            series[fmt::format("block{}_x", b)].push_back({h.t, h.center[0]});
            series[fmt::format("block{}_z", b)].push_back({h.t, h.center[kUp]});
            series[fmt::format("block{}_angle", b)].push_back({h.t, turnFrom(upright(), h.angle)});
            series[fmt::format("block{}_fz", b)].push_back({h.t, h.force[kUp]});
        }
}

}  // namespace emps

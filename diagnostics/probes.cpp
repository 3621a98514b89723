#include "diagnostics/probes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "coupling/block_state.hpp"
#include "fluid/open_channel.hpp"

namespace emps {

namespace {
// Wendland's C2 kernel of support r_e (unnormalised: only ratios are used).
// Smooth and finite at r = 0, unlike the scheme's weights, so a particle
// passing through the probe point does not take the whole mean.
double sampleWeight(double r, double re) {
    if (r >= re) return 0.0;
    const double q = r / re, a = 1.0 - q;
    return a * a * a * a * (1.0 + 4.0 * q);
}

template <class F>
void forFluidNear(const Particles& p, const Vec& x, double re, F&& f) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!isWater(p.kind[i])) continue;
        const double r = (p.pos[i] - x).norm();
        if (r < re) f(i, sampleWeight(r, re));
    }
}
}  // namespace

double probePressure(const Particles& p, const Vec& x, double re, double rho0, const Vec& gravity) {
    double sum = 0, wsum = 0;
    forFluidNear(p, x, re, [&](std::size_t i, double w) {
        sum += w * (p.pressure[i] - rho0 * gravity.dot(p.pos[i] - x));
        wsum += w;
    });
    return wsum > 0 ? sum / wsum : 0.0;
}

Vec probeVelocity(const Particles& p, const Vec& x, double re) {
    Vec sum = Vec::Zero();
    double wsum = 0;
    forFluidNear(p, x, re, [&](std::size_t i, double w) {
        sum += w * p.vel[i];
        wsum += w;
    });
    return wsum > 0 ? Vec(sum / wsum) : Vec(Vec::Zero());
}

double probeLevel(const Particles& p, double x, double d, double across) {
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i)
        if (inWaterColumn(p.kind[i]) && std::abs(p.pos[i][0] - x) < 1.5 * d) lowest = std::min(lowest, p.pos[i][kUp]);
    // The column's volume over its width is the open channel's depth at x (same window; a
    // submerged block counts as part of the column, as depthAt counts it).
    return std::isfinite(lowest) ? lowest - 0.5 * d + depthAt(p, x, d, across) : std::numeric_limits<double>::quiet_NaN();
}

Probes::Probes(const std::vector<ProbeSpec>& specs, const Resolution& res, const FluidParams& fluid, double across)
    : specs_(specs), res_(res), across_(across), density_(fluid.density), gravity_(fluid.gravity), series_(specs.size()) {
    for (const auto& s : specs_) every_.push_back(stepsPer(s.interval, fluid.dt));
}

namespace {
void push(ProbeSeries& out, const Vec& x) {
    out.value.push_back(x[0]);
    out.w.push_back(x[kUp]);
    if constexpr (kDim == 3) out.v.push_back(x[1]);
}

// A vector sample as summary.json gives it: [x, z] in 2D, [x, y, z] in 3D.
nlohmann::json vectorAt(const ProbeSeries& s, std::size_t i) {
    if constexpr (kDim == 3)
        return {s.value[i], s.v[i], s.w[i]};
    else
        return {s.value[i], s.w[i]};
}
}  // namespace

void Probes::sample(const Particles& p, const std::vector<Vec>& blockForce, double t, long step) {
    for (std::size_t k = 0; k < specs_.size(); ++k) {
        if (step % every_[k] != 0) continue;
        const ProbeSpec& s = specs_[k];
        auto& out = series_[k];
        out.t.push_back(t);
        switch (s.quantity) {
            case ProbeSpec::Pressure: out.value.push_back(probePressure(p, s.position, res_.re, density_, gravity_)); break;
            case ProbeSpec::Level: out.value.push_back(probeLevel(p, s.position[0], res_.spacing, across_)); break;
            case ProbeSpec::Velocity: push(out, probeVelocity(p, s.position, res_.re)); break;
            case ProbeSpec::BlockForce: push(out, blockForce.at(s.block)); break;
        }
    }
}

nlohmann::json Probes::summary() const {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t k = 0; k < specs_.size(); ++k) {
        const auto& s = specs_[k];
        const auto& v = series_[k];
        nlohmann::json rows = nlohmann::json::array();
        for (std::size_t i = 0; i < v.t.size(); ++i)
            if (s.quantity == ProbeSpec::Velocity || s.quantity == ProbeSpec::BlockForce)
                rows.push_back({v.t[i], vectorAt(v, i)});
            else
                rows.push_back({v.t[i], v.value[i]});
        list.push_back({{"name", s.name}, {"quantity", probeQuantityName(s.quantity)},
                        {"position", components(s.position)}, {"series", rows}});
        if (s.quantity == ProbeSpec::BlockForce) list.back()["block"] = s.block;
    }
    return list;
}

nlohmann::json Probes::state() const {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& s : series_) {
        j.push_back({{"t", s.t}, {"value", s.value}, {"w", s.w}});
        if constexpr (kDim == 3) j.back()["v"] = s.v;
    }
    return j;
}

void Probes::restore(const nlohmann::json& j) {
    if (j.size() != series_.size()) throw std::invalid_argument("the saved state has another number of probes");
    for (std::size_t k = 0; k < series_.size(); ++k) {
        j[k].at("t").get_to(series_[k].t);
        j[k].at("value").get_to(series_[k].value);
        j[k].at("w").get_to(series_[k].w);
        if constexpr (kDim == 3) {
            if (!j[k].contains("v"))
                throw std::invalid_argument("the saved probes have no component across (v): the checkpoint is of a build "
                                            "before 3D probes kept it; run again without --resume");
            j[k].at("v").get_to(series_[k].v);
        }
    }
}

}  // namespace emps

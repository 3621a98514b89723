#include "diagnostics/metrics.hpp"

#include <cmath>
#include <fmt/format.h>

#include "diagnostics/drop_jet.hpp"
#include "cases/case_file.hpp"

namespace emps {

double kineticEnergy(const Particles& p, double particleMass) {
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == Kind::Fluid) e += 0.5 * particleMass * p.vel[i].squaredNorm();
    return e;
}

Metrics::Metrics(const Scene& scene, double endTime) : scene_(scene), endTime_(endTime) {
    if (scene.channel && scene.jetDiagnostics) jet_ = std::make_unique<DropJetDiagnostics>(scene, endTime);
}

Metrics::~Metrics() = default;

bool Metrics::samples(long step) const {
    if (jet_) return jet_->samples(step);
    return scene_.stillTank && step % kSampleEvery == 0;
}

bool Metrics::done() const { return jet_ && jet_->done(); }

// Inside the middle half of the tank's bed: along x, and in 3D along y too.
bool Metrics::overMiddleHalf(const Vec& x) const {
    const double w = scene_.stillTank->width, across = acrossWidth(scene_);
    bool inside = x[0] > 0.25 * w && x[0] < 0.75 * w;
    if constexpr (kDim == 3) inside = inside && x[1] > 0.25 * across && x[1] < 0.75 * across;
    return inside;
}

// Bottom pressure of the still tank: the mean pressure of the wall particles
// of the first layer (centres at z = -d/2) over the middle half of the tank.
// Averaging over many particles and the whole last half of the run removes the
// acoustic sloshing of the weakly compressible column.
double Metrics::bottomProbe(const Solver& s) const {
    const auto& p = s.particles();
    const double d = scene_.res.spacing;
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::Wall) continue;
        const Vec& x = p.pos[i];
        if (std::abs(x[kUp] + 0.5 * d) < 0.25 * d && overMiddleHalf(x)) {
            sum += p.pressure[i];
            ++n;
        }
    }
    return n ? sum / n : 0.0;
}

// Bed load per unit bed area (Pa): the vertical force that the fluid's pair
// terms exert on the particles of the tank bottom (z < 0), divided by the
// tank's width (in 3D, by its width times its extent in y). It is the pressure a load cell under the bed would read, and it
// is immune to the layer-by-layer pressure oscillation of particles in the
// first wall row.
double Metrics::bedLoad(const Solver& s) const {
    const auto& p = s.particles();
    const auto& f = s.boundaryForce();
    if (f.size() != p.size()) return 0.0;
    double fz = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] != Kind::Fluid && p.pos[i][kUp] < 0.0) fz += f[i][kUp];
    return -fz / (scene_.stillTank->width * acrossWidth(scene_));
}

// The horizontal load on the tank's end walls per unit width across (N/m),
// the mean of the two: the streamwise pair forces of the fluid on the wall
// particles above the bed (x < 0 and x > tank width). Still water gives
// rho g H^2 / 2.
double Metrics::endWallLoad(const Solver& s) const {
    const auto& p = s.particles();
    const auto& f = s.boundaryForce();
    if (f.size() != p.size()) return 0.0;
    const double w = scene_.stillTank->width;
    double out = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] == Kind::Fluid || p.pos[i][kUp] <= 0.0) continue;
        if (p.pos[i][0] < 0.0) out -= f[i][0];
        if (p.pos[i][0] > w) out += f[i][0];
    }
    return 0.5 * out / acrossWidth(scene_);
}

namespace {
// Free-surface level of the tank (m): the mean top edge of the fluid columns
// (width d) in the outer fifths of the tank, away from anything floating in the middle.
double waterLevel(const Solver& s, double width, double d) {
    const auto& p = s.particles();
    const int n = static_cast<int>(std::lround(width / d));
    std::vector<double> top(static_cast<std::size_t>(n), -1e30);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::Fluid) continue;
        const int c = static_cast<int>(std::floor(p.pos[i][0] / d));
        if (c >= 0 && c < n) top[static_cast<std::size_t>(c)] = std::max(top[static_cast<std::size_t>(c)], p.pos[i][kUp]);
    }
    double sum = 0;
    int m = 0;
    for (int c = 0; c < n; ++c)
        if ((c < n / 5 || c >= n - n / 5) && top[static_cast<std::size_t>(c)] > -1e29) sum += top[static_cast<std::size_t>(c)] + 0.5 * d, ++m;
    return m ? sum / m : 0.0;
}
}  // namespace

// Surge front: the outer edge (centre + d/2) of the fluid particle farthest
// from the wall behind the column (x = 0).
double Metrics::front(const Solver& s) const {
    const auto& p = s.particles();
    double xmax = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == Kind::Fluid) xmax = std::max(xmax, p.pos[i][0]);
    return xmax + 0.5 * scene_.res.spacing;
}

// The still tank's pressure profile: the fluid pressure binned by height in
// layers one spacing thick (centres at (k + 1/2) d, where the lattice puts
// the particles) over the middle half of the tank.
void Metrics::addProfile(const Solver& s) {
    const auto& p = s.particles();
    const double d = scene_.res.spacing;
    const auto layers = static_cast<std::size_t>(std::ceil(scene_.geometry.open.hi[kUp] / d));
    profileSum_.resize(layers, 0.0);
    profileCount_.resize(layers, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec& x = p.pos[i];
        if (p.kind[i] != Kind::Fluid || !overMiddleHalf(x) || x[kUp] < 0) continue;
        const auto k = static_cast<std::size_t>(x[kUp] / d);
        if (k < layers) profileSum_[k] += p.pressure[i], profileCount_[k] += 1;
    }
}

void Metrics::afterFluidStep(const Solver& s) {
    if (jet_ && samples(s.steps())) jet_->readLoads(s);
}

void Metrics::afterStep(const Solver& s, const OpenChannel* oc) {
    time_ = s.time();
    if (!samples(s.steps())) return;
    if (jet_ && oc) jet_->sample(s, *oc);
    if (scene_.stillTank) {
        lastLoad_ = bedLoad(s);
        if (s.time() >= 0.5 * endTime_) {
            probeSum_ += bottomProbe(s);
            loadSum_ += lastLoad_;
            endWallSum_ += endWallLoad(s);
            levelSum_ += waterLevel(s, scene_.stillTank->width, scene_.res.spacing);
            addProfile(s);
            ++samples_;
        }
    }
}

void Metrics::atOutput(const Solver& s) {
    const double t = s.time();
    const double mass = scene_.fluid.density * scene_.res.volume;
    series_["kinetic_energy"].push_back({t, kineticEnergy(s.particles(), mass)});
    if (scene_.stillTank) {
        series_["bottom_pressure"].push_back({t, lastLoad_});  // the latest sample
        series_["bottom_pressure_probe"].push_back({t, bottomProbe(s)});
    }
    if (scene_.column) series_["front"].push_back({t, front(s)});
    if (jet_) jet_->atOutput(t, series_);
}

nlohmann::json Metrics::state() const {
    nlohmann::json j = {{"series", series_},        {"probe_sum", probeSum_},       {"load_sum", loadSum_},
                        {"last_load", lastLoad_},    {"level_sum", levelSum_},       {"end_wall_sum", endWallSum_},
                        {"samples", samples_},       {"end_time", endTime_},         {"time", time_}};
    if (jet_) j["drop_jet"] = jet_->state();
    if (!profileSum_.empty()) j["profile"] = {{"sum", profileSum_}, {"count", profileCount_}};
    return j;
}

void Metrics::restore(const nlohmann::json& j) {
    j.at("series").get_to(series_);
    j.at("probe_sum").get_to(probeSum_);
    j.at("load_sum").get_to(loadSum_);
    j.at("last_load").get_to(lastLoad_);
    j.at("level_sum").get_to(levelSum_);
    j.at("end_wall_sum").get_to(endWallSum_);
    j.at("samples").get_to(samples_);
    j.at("time").get_to(time_);
    if (jet_) jet_->restore(j.at("drop_jet"));
    if (j.contains("profile")) {
        j.at("profile").at("sum").get_to(profileSum_);
        j.at("profile").at("count").get_to(profileCount_);
    }
    // The still tank averages over the last half of the run: a later end moves that window.
    if (scene_.stillTank && j.at("end_time").get<double>() != endTime_) {
        if (time_ >= 0.5 * endTime_)
            throw CaseError(fmt::format("--resume: with this end time the bottom pressure is averaged from {:.6g} s, "
                                        "before the checkpoint at {:.6g} s; choose an end later than {:.6g} s",
                                        0.5 * endTime_, time_, 2 * time_));
        probeSum_ = loadSum_ = levelSum_ = endWallSum_ = 0;
        samples_ = 0;
        profileSum_.clear();
        profileCount_.clear();
    }
}

void Metrics::finish(nlohmann::json& summary, std::vector<NamedArray>& arrays) const {
    if (jet_) jet_->finish(summary, arrays);
    if (scene_.stillTank) {
        const double rho = scene_.fluid.density, g = std::abs(scene_.fluid.gravity[kUp]);
        summary["bottom_pressure"] = samples_ ? loadSum_ / samples_ : 0.0;
        summary["bottom_pressure_probe"] = samples_ ? probeSum_ / samples_ : 0.0;
        summary["bottom_pressure_expected"] = rho * g * scene_.stillTank->depth;
        summary["water_depth"] = scene_.stillTank->depth;
        summary["end_wall_load"] = samples_ ? endWallSum_ / samples_ : 0.0;
        summary["end_wall_load_expected"] = 0.5 * rho * g * scene_.stillTank->depth * scene_.stillTank->depth;
        nlohmann::json profile = nlohmann::json::array();
        for (std::size_t k = 0; k < profileSum_.size(); ++k)
            if (profileCount_[k] > 0) profile.push_back({(k + 0.5) * scene_.res.spacing, profileSum_[k] / profileCount_[k]});
        summary["pressure_profile"] = profile;
        summary["water_level"] = samples_ ? levelSum_ / samples_ : 0.0;
    }
    if (scene_.column) {
        summary["column_width"] = scene_.column->width;
        summary["front"] = series_.count("front") ? series_.at("front") : Series{};
    }
}

}  // namespace emps

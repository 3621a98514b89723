#include "diagnostics/drop_jet.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "cases/case_file.hpp"
#include "diagnostics/eddies.hpp"

namespace emps {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Gamma-1 is the mean over the cells within this many cells of the centre.
constexpr int kEddyRadius = 2;
// The inflow discharge is read this many spacings past the buffer: farther
// than r_e, so the section sees the free flow, not the imposed velocity.
constexpr int kDischargeSectionGap = 6;
// Consecutive steady block changes that make the flow steady.
constexpr int kSteadyBlocks = 3;
}  // namespace

DropJetDiagnostics::DropJetDiagnostics(const Scene& scene, double endTime)
    : scene_(scene), ch_(*scene.channel), spec_(*scene.jetDiagnostics), d_(scene.res.spacing),
      width_(acrossWidth(scene)), volume_(scene.res.volume / width_),
      window_(spec_.averageWindow), binDx_(spec_.profileBin) {
    earlyStop_ = spec_.stopWhenSteady;
    steadyTol_ = spec_.steadyTolerance;
    windowStart_ = earlyStop_ ? std::numeric_limits<double>::infinity() : std::max(0.0, endTime - window_);
    sampleEvery_ = stepsPer(spec_.sampleInterval, scene.fluid.dt);
    binX0_ = -ch_.upstreamLength;
    nBins_ = static_cast<int>(std::ceil((ch_.downstreamLength + ch_.upstreamLength) / binDx_));
    binBed_.resize(static_cast<std::size_t>(nBins_));
    for (int b = 0; b < nBins_; ++b) {
        const double x = binX0_ + (b + 0.5) * binDx_;
        binBed_[static_cast<std::size_t>(b)] = bedUnder(scene.geometry, x, x);
    }
    depthSum_.assign(static_cast<std::size_t>(nBins_), 0.0);
    blockSum_.assign(static_cast<std::size_t>(nBins_), 0.0);
    grid_.cell = spec_.gridCell;
    grid_.x0 = -ch_.upstreamLength;
    grid_.z0 = -ch_.bedDrop;
    grid_.nx = static_cast<int>(std::ceil((ch_.downstreamLength + ch_.upstreamLength) / grid_.cell));
    grid_.nz = static_cast<int>(std::ceil((ch_.wallHeight + ch_.bedDrop) / grid_.cell));
    faceBins_ = std::max(1, static_cast<int>(std::lround(ch_.stepHeight / d_)));
    faceSums_.assign(static_cast<std::size_t>(faceBins_), 0.0);
    faceBin_.assign(static_cast<std::size_t>(faceBins_), 0.0);
    const std::size_t cells = static_cast<std::size_t>(grid_.nx * grid_.nz);
    gu_.assign(cells, 0.0);
    gw_.assign(cells, 0.0);
    gn_.assign(cells, 0.0);
}

// The loads on solids from the forces of the step just taken, read before
// the open channel adds or removes particles: after that the force list no
// longer matches the particles (index by index, or even in length). The
// step face's, and the streamwise load on every other solid between the
// momentum balance's sections (bed, side walls, blocks).
void DropJetDiagnostics::readLoads(const Solver& s) {
    const auto& p = s.particles();
    const auto& f = s.boundaryForce();
    if (f.size() != p.size()) throw std::logic_error("drop-jet diagnostics: the boundary forces were not summed on a sampling step");
    face_ = others_ = 0;
    std::fill(faceBin_.begin(), faceBin_.end(), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec& x = p.pos[i];
        if (isWater(p.kind[i])) continue;
        const bool face = x[0] < 0 && x[0] > -scene_.geometry.wallThickness && x[kUp] > 0 && x[kUp] < ch_.stepHeight &&
                          (kDim == 2 || (x[1] > 0 && x[1] < width_));  // 3D: the face between the side walls
        if (face) {
            face_ -= f[i][0];  // the pool pushes the step face upstream (-x): reported as a positive load
            const int b = std::min(faceBins_ - 1, static_cast<int>(x[kUp] / ch_.stepHeight * faceBins_));
            faceBin_[static_cast<std::size_t>(b)] -= f[i][0];
        } else if (x[0] > spec_.momentumX0 && x[0] < spec_.momentumX1) {
            others_ += f[i][0];
        }
    }
}

// The streamwise momentum flux through the section at xs, per width (N/m):
// the integrals of p and of rho u^2 over the flow's depth, from the water
// particles within d/2 of the section, each standing for its volume over a
// slab d thick.
std::array<double, 2> DropJetDiagnostics::momentumFlux(const Particles& p, double xs) const {
    const double rho = scene_.fluid.density;
    double pressure = 0, momentum = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (isWater(p.kind[i]) && std::abs(p.pos[i][0] - xs) < 0.5 * d_)
            pressure += p.pressure[i], momentum += rho * p.vel[i][0] * p.vel[i][0];
    return {pressure * volume_ / d_, momentum * volume_ / d_};
}

void DropJetDiagnostics::sample(const Solver& s, const OpenChannel& oc) {
    const auto& p = s.particles();
    const double t = s.time();
    lastTime_ = t;
    const bool inWindow = t >= windowStart_;
    if (inWindow && removedAtStart_ < 0) removedAtStart_ = oc.removed();
    removedLast_ = oc.removed();
    std::vector<double> depth(static_cast<std::size_t>(nBins_), 0.0);
    // Discharge just downstream of the inflow buffer; depth at the station.
    const double q = dischargeAt(p, oc.spec().inletX + (ch_.bufferLayers + kDischargeSectionGap) * d_, d_, width_);
    const double tail = depthAt(p, ch_.tailwaterStation, d_, width_);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec& x = p.pos[i];
        // The surface over the fixed bed: water and the (submerged) blocks in it (depthAt says why).
        if (inWaterColumn(p.kind[i])) {
            const int b = static_cast<int>(std::floor((x[0] - binX0_) / binDx_));
            if (b >= 0 && b < nBins_) depth[static_cast<std::size_t>(b)] += volume_ / binDx_;
        }
        if (isWater(p.kind[i])) {
            if (inWindow) {
                const int gi = static_cast<int>(std::floor((x[0] - grid_.x0) / grid_.cell));
                const int gk = static_cast<int>(std::floor((x[kUp] - grid_.z0) / grid_.cell));
                if (gi >= 0 && gk >= 0 && gi < grid_.nx && gk < grid_.nz) {
                    const std::size_t c = static_cast<std::size_t>(gk * grid_.nx + gi);
                    gu_[c] += p.vel[i][0];
                    gw_[c] += p.vel[i][kUp];
                    gn_[c] += 1;
                }
            }
        }
    }
    qInOut_ += q;
    tailOut_ += tail;
    ++outSamples_;
    if (inWindow) {
        for (int b = 0; b < nBins_; ++b) depthSum_[static_cast<std::size_t>(b)] += depth[static_cast<std::size_t>(b)];
        qInSum_ += q;
        tailSum_ += tail;
        faceSum_ += face_;
        othersSum_ += others_;
        const auto up = momentumFlux(p, spec_.momentumX0), down = momentumFlux(p, spec_.momentumX1);
        for (int k = 0; k < 2; ++k) fluxUpSum_[k] += up[k], fluxDownSum_[k] += down[k];
        for (int b = 0; b < faceBins_; ++b) faceSums_[static_cast<std::size_t>(b)] += faceBin_[static_cast<std::size_t>(b)];
        ++windowSamples_;
    }
    for (int b = 0; b < nBins_; ++b) blockSum_[static_cast<std::size_t>(b)] += depth[static_cast<std::size_t>(b)];
    ++blockSamples_;
    checkSteady(t);
}

// Steady: the mean surface of consecutive blocks (steady_block long)
// differs, on average over the judged region, by less than the tolerance,
// for three block changes in a row. The mean, not the largest, change: in
// the plunging zone the block means still move by ~1 cm with the roller's
// turbulence long after the flow as a whole has settled (docs/validation.md).
void DropJetDiagnostics::checkSteady(double t) {
    const double kBlock = spec_.steadyBlock;
    if (t - blockStart_ < kBlock - 1e-9) return;
    for (auto& v : blockSum_) v /= static_cast<double>(blockSamples_);
    if (!lastBlock_.empty()) {
        double change = 0;
        int bins = 0;
        for (int b = 0; b < nBins_; ++b) {
            const double xc = binX0_ + (b + 0.5) * binDx_;
            if (xc > spec_.regionX0 && xc < spec_.regionX1) {
                change += std::abs(blockSum_[static_cast<std::size_t>(b)] - lastBlock_[static_cast<std::size_t>(b)]);
                ++bins;
            }
        }
        change /= std::max(1, bins);
        steadyBlocks_ = change < steadyTol_ ? steadyBlocks_ + 1 : 0;
        if (steadyBlocks_ >= kSteadyBlocks && steadySince_ < 0) {
            steadySince_ = blockStart_ - kSteadyBlocks * kBlock;  // start of the first of the matching blocks
            if (earlyStop_) {
                windowStart_ = t;
                removedAtStart_ = -1;
            }
        }
        if (steadyBlocks_ == 0 && !earlyStop_) steadySince_ = -1;  // unsteady again: forget
    }
    lastBlock_ = blockSum_;
    std::fill(blockSum_.begin(), blockSum_.end(), 0.0);
    blockSamples_ = 0;
    blockStart_ = t;
}

template <class Self, class F>
void DropJetDiagnostics::fields(Self& s, F&& f) {
    f("window_start", s.windowStart_), f("last_time", s.lastTime_), f("depth_sum", s.depthSum_);
    f("window_samples", s.windowSamples_), f("block_sum", s.blockSum_), f("last_block", s.lastBlock_);
    f("block_samples", s.blockSamples_), f("block_start", s.blockStart_), f("steady_blocks", s.steadyBlocks_);
    f("steady_since", s.steadySince_), f("gu", s.gu_), f("gw", s.gw_), f("gn", s.gn_), f("q_in_sum", s.qInSum_);
    f("tail_sum", s.tailSum_), f("face_sum", s.faceSum_), f("face_sums", s.faceSums_), f("removed_at_start", s.removedAtStart_);
    f("others_sum", s.othersSum_), f("flux_up_sum", s.fluxUpSum_), f("flux_down_sum", s.fluxDownSum_);
    f("removed_last", s.removedLast_), f("q_in_out", s.qInOut_), f("tail_out", s.tailOut_);
    f("out_samples", s.outSamples_), f("removed_at_output", s.removedAtOutput_), f("last_output_time", s.lastOutputTime_);
}

nlohmann::json DropJetDiagnostics::state() const {
    nlohmann::json j;
    fields(*this, [&](const char* k, const auto& v) { j[k] = v; });
    return j;
}

void DropJetDiagnostics::restore(const nlohmann::json& j) {
    const double fresh = windowStart_;  // from this run's end time
    fields(*this, [&](const char* k, auto& v) { j.at(k).get_to(v); });
    if (earlyStop_ || fresh == windowStart_) return;
    // A resumed run with a later end: its averaging window starts later. The
    // sums so far belong to the old window; they go, unless the new window
    // has already begun, whose samples cannot be told apart from the old ones.
    if (lastTime_ >= fresh)
        throw CaseError(fmt::format("--resume: with this end time the averaging window starts at {:.6g} s, before the "
                                    "checkpoint at {:.6g} s; choose an end later than {:.6g} s",
                                    fresh, lastTime_, lastTime_ + window_));
    windowStart_ = fresh;
    std::fill(depthSum_.begin(), depthSum_.end(), 0.0);
    std::fill(gu_.begin(), gu_.end(), 0.0);
    std::fill(gw_.begin(), gw_.end(), 0.0);
    std::fill(gn_.begin(), gn_.end(), 0.0);
    std::fill(faceSums_.begin(), faceSums_.end(), 0.0);
    qInSum_ = tailSum_ = faceSum_ = othersSum_ = 0;
    fluxUpSum_ = fluxDownSum_ = {0, 0};
    windowSamples_ = 0;
    removedAtStart_ = -1;
}

void DropJetDiagnostics::atOutput(double t, std::map<std::string, Series>& series) {
    if (outSamples_ > 0) {
        series["discharge_in"].push_back({t, qInOut_ / outSamples_});
        series["tailwater_depth"].push_back({t, tailOut_ / outSamples_});
    }
    if (t > lastOutputTime_)
        series["discharge_out"].push_back({t, (removedLast_ - removedAtOutput_) * d_ * d_ / (t - lastOutputTime_)});
    removedAtOutput_ = removedLast_;
    lastOutputTime_ = t;
    qInOut_ = tailOut_ = 0;
    outSamples_ = 0;
}

void DropJetDiagnostics::finish(nlohmann::json& j, std::vector<NamedArray>& arrays) const {
    const double n = std::max<long>(1, windowSamples_);
    nlohmann::json profile = nlohmann::json::array();
    for (int b = 0; b < nBins_; ++b) {
        const double depth = depthSum_[static_cast<std::size_t>(b)] / n;
        if (depth > 0) profile.push_back({binX0_ + (b + 0.5) * binDx_, binBed_[static_cast<std::size_t>(b)] + depth});
    }
    j["surface_profile"] = profile;
    j["averaging_window"] = {std::isfinite(windowStart_) ? windowStart_ : lastTime_, lastTime_};
    j["discharge_in"] = qInSum_ / n;
    j["discharge_in_target"] = ch_.inflowDepth * ch_.inflowVelocity;
    const double span = lastTime_ - (std::isfinite(windowStart_) ? windowStart_ : lastTime_);
    const double removed = static_cast<double>(removedLast_ - removedAtStart_);
    const double volumeOut = kDim == 3 ? removed * d_ * d_ * d_ / width_ : removed * d_ * d_;  // per unit width
    j["discharge_out"] = span > 0 && removedAtStart_ >= 0 ? volumeOut / span : 0.0;
    j["tailwater_station"] = ch_.tailwaterStation;
    j["tailwater_depth"] = tailSum_ / n;
    j["step_face_force"] = faceSum_ / n / width_;  // per unit width
    // For comparison: still water of the tailwater depth on the whole face.
    const double ht = tailSum_ / n, hs = ch_.stepHeight;
    j["step_face_force_hydrostatic"] = scene_.fluid.density * std::abs(scene_.fluid.gravity[kUp]) * (ht * hs - 0.5 * hs * hs);
    // The same load as a pressure profile: the face's wall particles binned
    // by height (one spacing), their mean load over the bin's height.
    nlohmann::json faceProfile = nlohmann::json::array();
    for (int b = 0; b < faceBins_; ++b)
        faceProfile.push_back({(b + 0.5) * hs / faceBins_, faceSums_[static_cast<std::size_t>(b)] / n / width_ / (hs / faceBins_)});
    j["step_face_pressure"] = faceProfile;
    // The run's own momentum balance of the water between the two sections:
    // the step face pushes it downstream with the face's load, the other
    // solids hold it back with the load it puts on them, and the difference
    // is what leaves through the downstream section beyond what enters.
    const double up = (fluxUpSum_[0] + fluxUpSum_[1]) / n, down = (fluxDownSum_[0] + fluxDownSum_[1]) / n;
    const double others = othersSum_ / n / width_;
    j["momentum_balance"] = {{"sections", {spec_.momentumX0, spec_.momentumX1}},
                             {"flux_up", up},
                             {"flux_down", down},
                             {"pressure_up", fluxUpSum_[0] / n},
                             {"pressure_down", fluxDownSum_[0] / n},
                             {"other_solids_streamwise_load", others},
                             {"step_face_force", down - up + others}};
    j["steady"] = steadySince_ >= 0;
    j["steady_since"] = steadySince_ >= 0 ? nlohmann::json(steadySince_) : nlohmann::json(nullptr);
    j["outlet"] = ch_.outlet;
    if (ch_.outlet == "level") j["target_depth"] = ch_.targetDepth;
    // Mean velocity field of the window on the grid; eddies found in it.
    MeanGrid g = grid_;
    g.u.assign(gu_.size(), kNaN);
    g.w.assign(gw_.size(), kNaN);
    // A cell is water when it held a particle in at least half the samples
    // (3D: a cell of the x-z grid spans the width, and its particles across it).
    const double minCount = 0.5 * n * std::pow(grid_.cell / d_, 2) * (kDim == 3 ? width_ / d_ : 1.0);
    for (std::size_t c = 0; c < gu_.size(); ++c)
        if (gn_[c] > 0 && gn_[c] >= minCount) {
            g.u[c] = gu_[c] / gn_[c];
            g.w[c] = gw_[c] / gn_[c];
        }
    // The paper's bottom jet and surface roller in numbers: the mean streamwise
    // velocity of the lowest water cells (bottom_jet_height) over bottom_jet_x,
    // and of the topmost water cell of each column over surface_roller_x.
    double bed = 0, top = 0;
    int nb = 0, nt = 0;
    for (int i = 0; i < g.nx; ++i) {
        const double xc = g.x0 + (i + 0.5) * g.cell;
        if (xc > spec_.jetX0 && xc < spec_.jetX1)
            for (int k = 0; k < g.nz && g.z0 + k * g.cell < spec_.jetHeight; ++k)
                if (!std::isnan(g.u[static_cast<std::size_t>(k * g.nx + i)])) bed += g.u[static_cast<std::size_t>(k * g.nx + i)], ++nb;
        if (xc > spec_.rollerX0 && xc < spec_.rollerX1)
            for (int k = g.nz - 1; k >= 0; --k)
                if (!std::isnan(g.u[static_cast<std::size_t>(k * g.nx + i)])) {
                    top += g.u[static_cast<std::size_t>(k * g.nx + i)], ++nt;
                    break;
                }
    }
    j["bottom_jet_velocity"] = nb ? bed / nb : 0.0;
    j["surface_roller_velocity"] = nt ? top / nt : 0.0;
    nlohmann::json eddies = nlohmann::json::array();
    for (const auto& e : findEddies(g, kEddyRadius, spec_.eddyThreshold))
        if (e.x > spec_.regionX0 && e.x < spec_.regionX1) eddies.push_back({{"x", e.x}, {"z", e.z}, {"circulation", e.circulation}});
    j["vortices"] = eddies;
    // The paper's two eddies by name, from the region centroids (eddies.hpp):
    // the counter-clockwise roller downstream of the drop with the largest
    // circulation, and the clockwise eddy in the corner below the step (within
    // one step height of the drop and of the bed). null where there is none.
    const std::vector<Eddy> regions = eddyRegions(g, kEddyRadius, spec_.eddyThreshold);
    auto named = [&](const std::string& key, auto&& wanted) {
        const auto e = std::find_if(regions.begin(), regions.end(), wanted);
        const bool found = e != regions.end();
        j[key + "_x"] = found ? nlohmann::json(e->x) : nlohmann::json(nullptr);
        j[key + "_z"] = found ? nlohmann::json(e->z) : nlohmann::json(nullptr);
        j[key + "_circulation"] = found ? nlohmann::json(e->circulation) : nlohmann::json(nullptr);
    };
    named("roller", [&](const Eddy& e) { return e.circulation > 0 && e.x > 0 && e.x < spec_.regionX1; });
    named("corner_eddy", [&](const Eddy& e) { return e.circulation < 0 && e.x > 0 && e.x < hs && e.z < hs; });
    const auto nz = static_cast<std::size_t>(g.nz), nx = static_cast<std::size_t>(g.nx);
    arrays.push_back({"mean_flow/u", g.u, nz, nx, "", "m/s"});
    arrays.push_back({"mean_flow/w", g.w, nz, nx, "", "m/s"});
    arrays.push_back({"mean_flow/origin_cell", {g.x0, g.z0, g.cell}, 3, 1, "x0,z0,cell", "m,m,m"});
}

}  // namespace emps

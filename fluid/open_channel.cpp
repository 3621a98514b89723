#include "fluid/open_channel.hpp"

#include <algorithm>
#include <cmath>

namespace emps {

OpenChannel::OpenChannel(const OpenChannelSpec& spec, double spacing)
    : spec_(spec), d_(spacing), layers_(static_cast<int>(std::lround(spec.depth / spacing))) {
    crest_ = spec_.stationBed + spec_.targetDepth;
    stationDepth_ = spec_.targetDepth;
    followed_ = spec_.depth;
    velocity_ = spec_.velocity;
}

void OpenChannel::restore(const State& s) {
    shift_ = s.shift, crest_ = s.crest, stationDepth_ = s.stationDepth, added_ = s.added, removed_ = s.removed;
    if (s.followedDepth > 0) followed_ = s.followedDepth;  // checkpoints before the subcritical mode have none
    if (spec_.followDepth) setFollowedDepth(followed_);
}

// A whole number of layers for the followed depth, and the velocity that
// carries the imposed discharge through them exactly.
void OpenChannel::setFollowedDepth(double depth) {
    followed_ = depth;
    layers_ = std::max(2, static_cast<int>(std::lround(followed_ / d_)));
    velocity_ = spec_.depth * spec_.velocity / (layers_ * d_);
}

// The followed depth's bounds, in stated depths: against a disturbance at
// the reading section.
constexpr double kFollowedMin = 0.5, kFollowedMax = 2.0;

// Subcritical inflow: the depth of the water followDistance past the
// buffer's end, relaxed. Read right at the buffer's end, the depth would be
// that of the columns the buffer has just released: the buffer would follow
// itself, and any bias of the reading (the water's compression, water piled
// against the columns) would carry its depth away (docs/validation.md).
void OpenChannel::follow(const Particles& p, double dt) {
    const double bufferEnd = spec_.inletX + spec_.bufferLayers * d_;
    const double h = depthAt(p, bufferEnd + std::max(spec_.followDistance, 1.5 * d_), d_, spec_.width);
    setFollowedDepth(std::clamp(followed_ + std::min(1.0, dt / spec_.followTime) * (h - followed_),
                                kFollowedMin * spec_.depth, kFollowedMax * spec_.depth));
}

bool OpenChannel::followedAtBound() const {
    return spec_.followDepth && (followed_ <= kFollowedMin * spec_.depth || followed_ >= kFollowedMax * spec_.depth);
}

// A column of layers_ particles at x (3D: one across every lattice point of
// the width); returns how many it added.
long OpenChannel::spawnColumn(Particles& p, double x) const {
    Vec v = Vec::Zero();
    v[0] = velocity_;
    const int across = kDim == 3 ? static_cast<int>(std::lround(spec_.width / d_)) : 1;
    for (int j = 0; j < across; ++j)
        for (int k = 0; k < layers_; ++k) {
            Vec pos = Vec::Zero();
            pos[0] = x;
            if (kDim == 3) pos[1] = (j + 0.5) * d_;
            pos[kUp] = spec_.inletBed + (k + 0.5) * d_;
            p.add(pos, v, Kind::Inflow);
        }
    return static_cast<long>(across) * layers_;
}

void OpenChannel::initialise(Particles& p) const {
    const double bufferEnd = spec_.inletX + spec_.bufferLayers * d_;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::Fluid || p.pos[i][kUp] < spec_.inletBed) continue;
        // Water on the raised upstream bed starts at the inflow velocity.
        if (p.pos[i][0] < 0.0) p.vel[i][0] = spec_.velocity;
        if (p.pos[i][0] < bufferEnd) p.kind[i] = Kind::Inflow;
    }
    // Room for the domain to fill up well beyond its initial water: no
    // reallocation in the time loop.
    p.reserve(p.size() * 3 + 1024);
}

namespace {
// A sum over the particles of the 3 d wide window at a section, each standing
// for its volume, as an integral over the depth per unit width.
double perWidthOfWindow(double sum, double d, double width) {
    if (kDim == 3) return sum * d * d * d / (3 * d * width);
    return sum * d * d / (3 * d);
}
}  // namespace

// The open channel's passes run every step, so they are parallel (a serial
// pass holds the other threads idle); their results are counts and flags,
// the same at any thread count.
double depthAt(const Particles& p, double x, double d, double width) {
    long n = 0;
    const std::size_t size = p.size();
#pragma omp parallel for schedule(static) reduction(+ : n)
    for (std::size_t i = 0; i < size; ++i)
        if (inWaterColumn(p.kind[i]) && std::abs(p.pos[i][0] - x) < 1.5 * d) ++n;
    return perWidthOfWindow(static_cast<double>(n), d, width);
}

double dischargeAt(const Particles& p, double x, double d, double width) {
    double q = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (isWater(p.kind[i]) && std::abs(p.pos[i][0] - x) < 1.5 * d) q += p.vel[i][0];
    return perWidthOfWindow(q, d, width);
}

void OpenChannel::afterStep(Particles& p, double dt) {
    const double bufferEnd = spec_.inletX + spec_.bufferLayers * d_;
    const std::size_t before = p.size();
    if (spec_.followDepth) follow(p, dt);
    // A new column enters each time the last one has moved one spacing.
    shift_ += velocity_ * dt;
    while (shift_ >= d_) {
        shift_ -= d_;
        added_ += spawnColumn(p, spec_.inletX + 0.5 * d_ + shift_);
    }
    // Outflow, and the level outlet's sink.
    const bool level = spec_.targetDepth > 0;
    if (level) {
        stationDepth_ = depthAt(p, spec_.stationX, d_, spec_.width);
        // Integral control of the crest: too deep -> lower the crest.
        crest_ += dt / spec_.controlTime * (spec_.stationBed + spec_.targetDepth - (spec_.stationBed + stationDepth_));
        crest_ = std::max(crest_, spec_.stationBed);
    }
    // The particles that have crossed the end of the buffer are released,
    // in the pass that flags the outflow (a pass of its own would cost a fork
    // and a join per step). The new columns are inflow: neither released nor
    // flagged, and the station's depth counts inflow and fluid alike.
    // A subcritical buffer also takes in the water that flows back into it
    // (it would pile up over the buffer) and moves all of it at its velocity.
    const std::size_t n = p.size();
    const bool follows = spec_.followDepth;
    flag_.resize(n);
    bool any = false;
#pragma omp parallel for schedule(static) reduction(|| : any)
    for (std::size_t i = 0; i < n; ++i) {
        const Vec& x = p.pos[i];
        if (i < before && p.kind[i] == Kind::Inflow && x[0] >= bufferEnd) p.kind[i] = Kind::Fluid;
        if (follows && x[0] < bufferEnd && isWater(p.kind[i])) {
            p.kind[i] = Kind::Inflow;
            p.vel[i] = Vec::Zero();
            p.vel[i][0] = velocity_;
        }
        const bool out = p.kind[i] == Kind::Fluid &&
                         (x[0] > spec_.outletX || (level && x[0] > spec_.sinkX0 && x[0] < spec_.sinkX1 && x[kUp] > crest_));
        flag_[i] = out ? 1 : 0;
        any = any || out;
    }
    if (any) removed_ += static_cast<long>(p.removeFlagged(flag_));
}

}  // namespace emps

#include "fluid/open_channel.hpp"

#include <algorithm>
#include <cmath>

namespace emps {

OpenChannel::OpenChannel(const OpenChannelSpec& spec, double spacing)
    : spec_(spec), d_(spacing), layers_(static_cast<int>(std::lround(spec.depth / spacing))) {
    crest_ = spec_.stationBed + spec_.targetDepth;
    stationDepth_ = spec_.targetDepth;
}

void OpenChannel::spawnColumn(Particles& p, double x) const {
    Vec v = Vec::Zero();
    v[0] = spec_.velocity;
    for (int k = 0; k < layers_; ++k) {
        Vec pos = Vec::Zero();
        pos[0] = x;
        pos[kUp] = spec_.inletBed + (k + 0.5) * d_;
        p.add(pos, v, Kind::Inflow);
    }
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

double OpenChannel::measureStation(const Particles& p) const {
    // Depth from the water volume in a window one particle wide each side of
    // the station: N d^2 / width. Robust to spray, unlike the highest particle.
    const double half = 1.5 * d_;
    long n = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == Kind::Fluid && std::abs(p.pos[i][0] - spec_.stationX) < half) ++n;
    return n * d_ * d_ / (2 * half);
}

void OpenChannel::afterStep(Particles& p, double dt) {
    const double bufferEnd = spec_.inletX + spec_.bufferLayers * d_;
    // Release the particles that have crossed the end of the buffer.
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == Kind::Inflow && p.pos[i][0] >= bufferEnd) p.kind[i] = Kind::Fluid;
    // A new column enters each time the last one has moved one spacing.
    shift_ += spec_.velocity * dt;
    while (shift_ >= d_) {
        shift_ -= d_;
        spawnColumn(p, spec_.inletX + 0.5 * d_ + shift_);
        added_ += layers_;
    }
    // Outflow, and the level outlet's sink.
    const bool level = spec_.targetDepth > 0;
    if (level) {
        stationDepth_ = measureStation(p);
        // Integral control of the crest: too deep -> lower the crest.
        crest_ += dt / spec_.controlTime * (spec_.stationBed + spec_.targetDepth - (spec_.stationBed + stationDepth_));
        crest_ = std::max(crest_, spec_.stationBed);
    }
    flag_.assign(p.size(), 0);
    bool any = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::Fluid) continue;
        const Vec& x = p.pos[i];
        const bool out = x[0] > spec_.outletX ||
                         (level && x[0] > spec_.sinkX0 && x[0] < spec_.sinkX1 && x[kUp] > crest_);
        if (out) flag_[i] = 1, any = true;
    }
    if (any) removed_ += static_cast<long>(p.removeFlagged(flag_));
}

}  // namespace emps

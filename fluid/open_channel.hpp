#pragma once
// Open-channel boundaries: an inflow buffer that feeds particles at a given
// depth and velocity, removal of particles leaving over the downstream end,
// and optionally a tailwater-level outlet that removes particles so as to
// hold a target depth at a station.
#include <cstdint>
#include <vector>

#include "fluid/particles.hpp"

namespace emps {

struct OpenChannelSpec {
    double inletX = 0;        // upstream end (face of the inlet wall), m
    double inletBed = 0;      // bed elevation at the inlet, m
    double depth = 0;         // h_in, m
    double velocity = 0;      // v_in, m/s
    int bufferLayers = 4;     // columns of imposed velocity
    // Subcritical inflow: the discharge depth * velocity is imposed, the
    // buffer's depth follows the water followDistance downstream of it
    // (relaxed over followTime) and its velocity is the discharge over that
    // depth. Off: depth and velocity both imposed (the paper's supercritical
    // inflow).
    bool followDepth = false;
    double followTime = 0.5;      // s
    double followDistance = 0.0;  // m past the buffer's end
    double width = 1;         // the channel's extent in y, m (3D: columns enter across it; 2D: per metre)
    double outletX = 0;       // particles past it are removed, m
    // Tailwater-level outlet (off when targetDepth == 0): fluid in the sink
    // zone [sinkX0, sinkX1] above the crest is removed; an integral controller
    // moves the crest until the depth at stationX equals targetDepth.
    double targetDepth = 0;
    double sinkX0 = 0, sinkX1 = 0;
    double stationX = 0, stationBed = 0;
    double controlTime = 2.0;  // s, integral time of the crest controller
};

// Water depth at section x from the water's volume in a window 3 d wide,
// N d^2 / (3 d) (3D: N d^3 / (3 d width), width the channel's extent in y):
// robust to spray, unlike the highest particle. Block particles count as
// water: a submerged block raises the surface over the fixed bed by its own
// volume, and a depth of water alone would dip there.
double depthAt(const Particles& p, double x, double spacing, double width = 1.0);
// What the volume of a water column counts: the water and the blocks in it.
constexpr bool inWaterColumn(Kind k) { return isWater(k) || k == Kind::Block; }
// Unit discharge through section x over the same window: sum u d^2 / (3 d)
// (3D: sum u d^3 / (3 d width)), m^2/s.
double dischargeAt(const Particles& p, double x, double spacing, double width = 1.0);

class OpenChannel {
public:
    OpenChannel(const OpenChannelSpec& spec, double spacing);
    // Turns the water inside the buffer into Inflow particles, gives the
    // upstream water the inflow velocity, and reserves room for growth.
    void initialise(Particles& p) const;
    // After every fluid step: advance the inflow, join new columns, release
    // particles that left the buffer, remove outflow and run the level outlet.
    void afterStep(Particles& p, double dt);

    long added() const { return added_; }
    long removed() const { return removed_; }
    double crest() const { return crest_; }
    double stationDepth() const { return stationDepth_; }
    // The buffer's depth and velocity now (the spec's, unless it follows the water).
    double inflowDepth() const { return layers_ * d_; }
    double inflowVelocity() const { return velocity_; }
    // A subcritical buffer whose depth is held at half or twice the stated one.
    bool followedAtBound() const;
    const OpenChannelSpec& spec() const { return spec_; }

    // What a checkpoint holds beyond the particles.
    struct State {
        double shift, crest, stationDepth;
        long added, removed;
        double followedDepth;  // the subcritical buffer's relaxed depth (m; the spec's depth otherwise)
    };
    State state() const { return {shift_, crest_, stationDepth_, added_, removed_, followed_}; }
    void restore(const State& s);

private:
    long spawnColumn(Particles& p, double x) const;
    void follow(const Particles& p, double dt);
    void setFollowedDepth(double depth);

    OpenChannelSpec spec_;
    double d_;
    int layers_;
    double shift_ = 0;  // distance the newest column has moved into the buffer
    long added_ = 0, removed_ = 0;
    double crest_ = 0, stationDepth_ = 0;
    double followed_ = 0;   // relaxed depth just past the buffer's end (subcritical), m
    double velocity_ = 0;   // the buffer's velocity, m/s
    std::vector<std::uint8_t> flag_;
};

}  // namespace emps

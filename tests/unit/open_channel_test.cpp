// The open channel's inflow buffer: the paper's (supercritical) buffer keeps
// its depth and velocity; the subcritical one follows the water downstream
// of it and carries the imposed discharge exactly.
#include <cmath>
#include <gtest/gtest.h>

#include "fluid/open_channel.hpp"

namespace emps {
namespace {

constexpr double d = 0.005;
// In 3D the channel is one spacing wide: one particle across, so that its
// depths and discharges per unit width are the 2D ones.
constexpr double kWidth = kDim == 3 ? d : 1.0;

// Water of depth h on a flat bed from x0 to x1 (a particle per d^2, at rest).
void addWater(Particles& p, double x0, double x1, double h) {
    for (double x = x0 + 0.5 * d; x < x1; x += d)
        for (double z = 0.5 * d; z < h; z += d) {
            Vec pos = Vec::Constant(0.5 * d);  // 3D: the middle of the width
            pos[0] = x;
            pos[kUp] = z;
            p.add(pos, Vec::Zero(), Kind::Fluid);
        }
}

OpenChannelSpec spec(bool follow) {
    OpenChannelSpec s;
    s.inletX = 0.0;
    s.depth = 0.05;
    s.velocity = 0.4;  // q = 0.02 m^2/s
    s.bufferLayers = 4;
    s.outletX = 1.0;
    s.width = kWidth;
    s.followDepth = follow;
    s.followTime = 0.01;
    s.followDistance = 0.1;
    return s;
}

// Steps with the water held still (the solver is not run): what the buffer
// makes of water 8 cm deep downstream of it.
OpenChannel afterSteps(bool follow, Particles& p, int steps) {
    addWater(p, 0.0, 0.3, 0.08);
    OpenChannel oc(spec(follow), d);
    oc.initialise(p);
    for (int k = 0; k < steps; ++k) oc.afterStep(p, 1e-4);
    return oc;
}

TEST(OpenChannel, SupercriticalBufferKeepsItsDepthAndVelocity) {
    Particles p;
    const OpenChannel oc = afterSteps(false, p, 1000);
    EXPECT_DOUBLE_EQ(oc.inflowDepth(), 0.05);
    EXPECT_DOUBLE_EQ(oc.inflowVelocity(), 0.4);
}

TEST(OpenChannel, SubcriticalBufferFollowsTheWaterAndCarriesTheDischarge) {
    Particles p;
    const OpenChannel oc = afterSteps(true, p, 1000);  // 0.1 s, ten relaxation times
    EXPECT_NEAR(oc.inflowDepth(), 0.08, 0.5 * d);
    EXPECT_NEAR(oc.inflowDepth() * oc.inflowVelocity(), 0.02, 1e-12);
    // All water in the buffer moves at its velocity, the water that was
    // there (above the 5 cm the spec names) as well.
    const double bufferEnd = 4 * d;
    int inBuffer = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.pos[i][0] < bufferEnd) {
            ++inBuffer;
            EXPECT_EQ(p.kind[i], Kind::Inflow);
            EXPECT_DOUBLE_EQ(p.vel[i][0], oc.inflowVelocity());
        }
    EXPECT_GE(inBuffer, 4 * 16);
}

// Columns just released from a buffer deeper than the water downstream
// stand taller than it until they collapse: the buffer follows the water
// where it reads it, not the columns it has just released.
TEST(OpenChannel, SubcriticalBufferFollowsTheWaterNotItsOwnColumns) {
    auto followed = [](double followDistance) {
        Particles p;
        addWater(p, 4 * d, 10 * d, 0.095);  // released columns, 9.5 cm tall
        addWater(p, 10 * d, 0.3, 0.07);     // the water downstream, 7 cm deep
        OpenChannelSpec s = spec(true);
        s.followDistance = followDistance;
        OpenChannel oc(s, d);
        oc.initialise(p);
        for (int k = 0; k < 1000; ++k) oc.afterStep(p, 1e-4);
        EXPECT_FALSE(oc.followedAtBound());
        return oc.inflowDepth();
    };
    EXPECT_NEAR(followed(0.1), 0.07, 0.5 * d);
    // Read at the buffer's end (the reading before session 21), it follows the columns.
    EXPECT_NEAR(followed(0.0), 0.095, 0.5 * d);
}

TEST(OpenChannel, SubcriticalDepthSurvivesACheckpoint) {
    Particles p;
    const OpenChannel oc = afterSteps(true, p, 1000);
    OpenChannel resumed(spec(true), d);
    resumed.restore(oc.state());
    EXPECT_DOUBLE_EQ(resumed.inflowDepth(), oc.inflowDepth());
    EXPECT_DOUBLE_EQ(resumed.inflowVelocity(), oc.inflowVelocity());
}


// A new column enters across the whole width: in 3D one particle at each
// lattice point (j + 1/2) d across it, each with the column's layers.
TEST(OpenChannel, ColumnsEnterAcrossTheWidth) {
    OpenChannelSpec s = spec(false);
    const int across = kDim == 3 ? 4 : 1;
    s.width = kDim == 3 ? across * d : 1.0;
    OpenChannel oc(s, d);
    Particles p;
    oc.initialise(p);
    const int steps = static_cast<int>(std::ceil(d / (s.velocity * 1e-4))) + 1;  // one spacing's advance
    for (int k = 0; k < steps; ++k) oc.afterStep(p, 1e-4);
    const int layers = static_cast<int>(std::lround(s.depth / d));
    ASSERT_EQ(p.size(), static_cast<std::size_t>(layers * across));
    EXPECT_EQ(oc.added(), layers * across);
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_EQ(p.kind[i], Kind::Inflow);
        if (kDim == 3) {
            EXPECT_NEAR(std::fmod(p.pos[i][1], d), 0.5 * d, 1e-12);
            EXPECT_GT(p.pos[i][1], 0.0);
            EXPECT_LT(p.pos[i][1], s.width);
        }
    }
}
}  // namespace
}  // namespace emps

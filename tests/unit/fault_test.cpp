// Blow-up detection: the solver names the particle and the cause. And the
// solver's check that its pairs still hold.
#include <cmath>
#include <gtest/gtest.h>
#include <limits>

#include "fluid/solver.hpp"

using namespace emps;

namespace {
Solver twoParticles(const Vec& second, const Vec& velocity) {
    FluidParams f;
    f.spacing = 0.01;
    f.dt = 1e-4;
    f.soundSpeed = 10;
    Particles p;
    p.add(Vec::Constant(0.5), Vec::Zero(), Kind::Fluid);
    p.add(second, velocity, Kind::Fluid);
    return Solver(f, p, Box{Vec::Zero(), Vec::Ones()});
}
}  // namespace

TEST(Faults, HealthyStateHasNone) { EXPECT_FALSE(twoParticles(Vec::Constant(0.3), Vec::Zero()).check()); }

TEST(Faults, ParticleOutsideTheDomainIsNamed) {
    const auto f = twoParticles(Vec::Constant(1.5), Vec::Zero()).check();
    ASSERT_TRUE(f);
    EXPECT_NE(f->cause.find("particle 1 left the domain"), std::string::npos) << f->cause;
}

TEST(Faults, NonFiniteVelocityIsNamed) {
    const auto f = twoParticles(Vec::Constant(0.3), Vec::Constant(std::numeric_limits<double>::quiet_NaN())).check();
    ASSERT_TRUE(f);
    EXPECT_NE(f->cause.find("non-finite"), std::string::npos) << f->cause;
}

TEST(Faults, VelocityCflIsCaught) {
    Solver s = twoParticles(Vec::Constant(0.3), Vec::Constant(60.0));  // 60 m/s * 1e-4 s = 0.85 d per step
    s.step();
    const auto f = s.check();
    ASSERT_TRUE(f);
    EXPECT_NE(f->cause.find("velocity CFL"), std::string::npos) << f->cause;
}

// A fluid particle among the dummies behind a wall has gone through it.
TEST(Faults, WallPenetrationIsNamed) {
    FluidParams f;
    f.spacing = 0.01;
    f.dt = 1e-4;
    f.soundSpeed = 10;
    Particles p;
    for (int k = 0; k < 10; ++k) p.add(planar(0.5 + 0.01 * k, 0.2), Vec::Zero(), Kind::Dummy);
    p.add(planar(0.5, 0.5), Vec::Zero(), Kind::Fluid);
    p.add(planar(0.555, 0.2051), Vec::Zero(), Kind::Fluid);  // 0.5 d above a dummy
    Solver s(f, p, Box{Vec::Zero(), Vec::Ones()});
    for (int k = 0; k < 10; ++k) s.step();  // the check runs every 10 steps
    const auto fault = s.check();
    ASSERT_TRUE(fault);
    EXPECT_NE(fault->cause.find("particle 11 went through a wall"), std::string::npos) << fault->cause;
}

// The pairs are checked in full after the particles were handed out for
// changes, and not otherwise (the correction measured the displacements).
TEST(Solver, ParticlesMovedBetweenStepsAreSearchedAgain) {
    Solver s = twoParticles(Vec::Constant(0.6), Vec::Zero());
    s.step();
    s.step();
    EXPECT_EQ(s.neighbourRebuilds(), 1);  // at rest: the first search holds
    const double d = s.params().spacing;
    s.editParticles().pos[1][0] += 0.3 * d;  // past half the skin (0.21 d)
    s.step();
    EXPECT_EQ(s.neighbourRebuilds(), 2);
    s.editParticles().pos[1][0] += 0.1 * d;  // within it
    s.step();
    s.step();
    EXPECT_EQ(s.neighbourRebuilds(), 2);
}

// With per-particle skins (0.25 for the fastest, 0.05 for the still) a
// particle's allowance follows its speed: one moving at 0.01 d a step gets
// the largest skin at the first search that knows its speed, and then
// searches every 26 steps; with the still particles' skin for all, every 5
// to 6.
TEST(Solver, FastParticlesGetTheLargestSkin) {
    auto rebuilds = [](double skin, double minSkin) {
        Solver s = twoParticles(Vec::Constant(0.3), Vec(Vec::Unit(0)));  // 1 m/s, far from the other
        FluidParams f = s.params();
        f.skin = skin;
        f.minSkin = minSkin;
        Solver t(f, s.particles(), Box{Vec::Zero(), Vec::Ones()});
        for (int k = 0; k < 40; ++k) t.step();
        return t.neighbourRebuilds();
    };
    EXPECT_EQ(rebuilds(0.25, 0.05), 3);  // at the start, after 6 steps, after 27 more
    EXPECT_GE(rebuilds(0.05, 0.05), 6);
}

// Blow-up detection: the solver names the particle and the cause.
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

// The coupling layer in 3D (run as 3d:...): a block's particles fill its
// box, the fluid's forces on them become a force and a torque vector about
// its centre, Bullet moves it with six degrees of freedom, and still water's
// surface load is the buoyancy at any orientation.
#include <cmath>
#include <gtest/gtest.h>

#include "coupling/blocks.hpp"

using namespace emps;

namespace {
Vec v3(double x, double y, double z) { return Vec(x, y, z); }
}  // namespace

TEST(Coupling3D, KnownLoadGivesForceTorqueAndRigidMotion) {
    const double d = 0.01;
    BlockSpec spec{v3(0.3, 0.2, 0.5), v3(0.06, 0.04, 0.02), upright(), 2000.0, 0.5};
    BlockCoupling bc({spec}, {}, d, Vec::Zero(), 1, 1e-3);
    Particles p;
    bc.addParticles(p);
    ASSERT_EQ(p.size(), 6u * 4u * 2u);
    // A uniform push plus a vertical shear c (x - xc): net force 48 f0; the
    // shear's torque about y is -c sum (x - xc)^2 (r x f, with f_z = c dx).
    const Vec f0 = v3(0.2, 0.1, -0.1);
    const double c = 30.0;
    std::vector<Vec> f(p.size());
    double sumX2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double dx = p.pos[i][0] - spec.center[0];
        f[i] = f0 + v3(0, 0, c * dx);
        sumX2 += dx * dx;
    }
    const double dt = 1e-4;
    bc.afterStep(p, f, dt);
    EXPECT_NEAR((bc.lastForce()[0] - 48.0 * f0).norm(), 0.0, 1e-10);
    bc.record(dt, p);
    const auto& s = bc.history()[0].back();
    EXPECT_NEAR((s.torque - v3(0, -c * sumX2, 0)).norm(), 0.0, 1e-12);
    const double m = 2000 * 0.06 * 0.04 * 0.02, iy = m * (0.06 * 0.06 + 0.02 * 0.02) / 12;
    EXPECT_NEAR((s.velocity - 48.0 * f0 / m * dt).norm(), 0.0, 1e-12);
    EXPECT_NEAR((s.angularVelocity - v3(0, -c * sumX2 / iy * dt, 0)).norm(), 0.0, 1e-9 * c * sumX2 / iy * dt);
    for (std::size_t i = 0; i < p.size(); ++i)  // every particle moves with v + omega x r
        EXPECT_NEAR((p.vel[i] - (s.velocity + s.angularVelocity.cross(p.pos[i] - s.center))).norm(), 0.0, 1e-12);
}

TEST(Coupling3D, InsideTestFollowsTheTurnedBlock) {
    // A 10 x 2 x 2 cm bar turned a quarter about y: it then stands along z.
    const Orientation q(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
    BlockSpec spec{v3(0, 0, 0), v3(0.1, 0.02, 0.02), q, 2000.0, 0.5};
    BlockCoupling bc({spec}, {}, 0.01, v3(0, 0, -9.81), 1, 1e-3);
    EXPECT_TRUE(bc.inside(v3(0.0, 0.0, 0.04)));
    EXPECT_FALSE(bc.inside(v3(0.04, 0.0, 0.0)));
    EXPECT_FALSE(bc.inside(v3(0.0, 0.015, 0.0)));
}

// Still water H deep, each block particle holding the hydrostatic pressure
// at its centre: the faces' load is the buoyancy rho g V, upright or turned
// about a skew axis, without torque; resting on an impermeable bed, the
// water above, -rho g (H - h) w l.
TEST(Coupling3D, SurfaceLoadOfStillWaterIsTheBuoyancy) {
    const double d = 0.01, w = 0.06, l = 0.04, h = 0.04, rho = 1000, g = 9.81, H = 0.3;
    const Orientation skew(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
    struct Setup {
        Orientation q;
        double lift;
    };
    for (const Setup& c : {Setup{upright(), 0.02}, Setup{skew, 0.06}, Setup{upright(), 0.0}}) {
        BlockSpec spec{v3(0.5, 0.5, 0.5 * h + c.lift), v3(w, l, h), c.q, 2000.0, 0.5};
        const Box bed{v3(0.0, 0.0, -0.1), v3(1.0, 1.0, 0.0)};
        BlockCoupling bc({spec}, {bed}, d, v3(0, 0, -g), 1, 1e-3);
        bc.setUplift(false, rho, 2.1 * d);
        bc.setSurfaceLoad(true);
        Particles p;
        bc.addParticles(p);
        for (std::size_t i = 0; i < p.size(); ++i) p.pressure[i] = rho * g * (H - p.pos[i][kUp]);
        bc.afterStep(p, std::vector<Vec>(p.size(), v3(5.0, 5.0, 5.0)), 1e-6);  // pair forces: ignored
        bc.record(0, p);
        const Vec F = bc.lastForce()[0];
        const bool resting = c.lift == 0.0;
        const double expected = resting ? -rho * g * (H - h) * w * l : rho * g * w * l * h;
        EXPECT_NEAR(F[0], 0.0, 1e-9);
        EXPECT_NEAR(F[1], 0.0, 1e-9);
        EXPECT_NEAR(F[kUp], expected, 1e-9 * std::abs(expected) + 1e-9);
        if (!resting) {
            EXPECT_NEAR(bc.history()[0].back().torque.norm(), 0.0, 1e-9);
        }
    }
}

// The coupling layer: fluid forces on block particles become a load about
// the block's centre of mass, and Bullet's motion moves the particles rigidly.
#include <cmath>
#include <gtest/gtest.h>

#include "coupling/blocks.hpp"

using namespace emps;

TEST(Coupling, KnownLoadGivesForceTorqueAndRigidMotion) {
    const double d = 0.01;
    BlockSpec spec{planar(0.3, 0.5), planar(0.06, 0.04), 0.0, 2000.0, 0.5};
    BlockCoupling bc({spec}, {}, d, planar(0, 0), 1, 1e-3);
    Particles p;
    bc.addParticles(p);
    ASSERT_EQ(p.size(), 6u * 4u);
    // A known load per particle: uniform push (fx0, fz0) plus a vertical
    // shear c (x - xc), whose net force is zero and torque c sum (x - xc)^2.
    const double fx0 = 0.2, fz0 = -0.1, c = 30.0;
    std::vector<Vec> f(p.size());
    double sumX2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double dx = p.pos[i][0] - spec.center[0];
        f[i] = planar(fx0, fz0 + c * dx);
        sumX2 += dx * dx;
    }
    const double dt = 1e-4;
    bc.afterStep(p, f, dt);
    const Vec F = bc.lastForce()[0];
    EXPECT_NEAR(F[0], 24 * fx0, 1e-12);
    EXPECT_NEAR(F[kUp], 24 * fz0, 1e-10);
    bc.record(dt, p);
    const auto& s = bc.history()[0].back();
    EXPECT_NEAR(s.torque, c * sumX2, 1e-12);
    // Newton for the rigid body (mass and inertia per metre of width).
    const double m = 2000 * 0.06 * 0.04, inertia = m * (0.06 * 0.06 + 0.04 * 0.04) / 12;
    EXPECT_NEAR(s.velocity[0], F[0] / m * dt, 1e-12);
    EXPECT_NEAR(s.angularVelocity, c * sumX2 / inertia * dt, 1e-9);
    // Every particle moves with the rigid velocity v + omega x r.
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec r = p.pos[i] - s.center;
        EXPECT_NEAR(p.vel[i][0], s.velocity[0] - s.angularVelocity * r[kUp], 1e-12);
        EXPECT_NEAR(p.vel[i][kUp], s.velocity[kUp] + s.angularVelocity * r[0], 1e-12);
    }
}

// A towed block, while held, moves at its tow velocity whatever the load,
// and its particles carry that velocity.
TEST(Coupling, TowedBlockMovesAtItsVelocityWhileHeld) {
    const double d = 0.01, dt = 1e-3;
    BlockSpec spec{planar(0.3, 0.5), planar(0.04, 0.04), 0.0, 2000.0, 0.5};
    spec.tow = planar(0.25, -0.05);
    BlockCoupling bc({spec}, {}, d, planar(0, -9.81), 1, 1e-3);
    bc.setReleaseTime(1.0);
    Particles p;
    bc.addParticles(p);
    const Vec first = p.pos[0];
    std::vector<Vec> f(p.size(), planar(-3.0, 7.0));  // a load that would move a free block otherwise
    for (int k = 1; k <= 100; ++k) bc.afterStep(p, f, dt, k * dt);
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR((p.vel[i] - spec.tow).norm(), 0.0, 1e-12);
    EXPECT_NEAR((p.pos[0] - first - 100 * dt * spec.tow).norm(), 0.0, 1e-12);
    bc.record(0.1, p);
    EXPECT_NEAR((bc.history()[0].back().center - spec.center - 100 * dt * spec.tow).norm(), 0.0, 1e-12);
}

TEST(Coupling, InsideTestFollowsTheRotatedBlock) {
    BlockSpec spec{planar(0, 0), planar(0.1, 0.02), M_PI / 2, 2000.0, 0.5};  // stood on end
    BlockCoupling bc({spec}, {}, 0.01, planar(0, -9.81), 1, 1e-3);
    EXPECT_TRUE(bc.inside(planar(0.0, 0.04)));
    EXPECT_FALSE(bc.inside(planar(0.04, 0.0)));
}

// Uplift on a permeable bed: fluid beside a block resting on a fixed bed,
// with the hydrostatic pressures of 0.1 m of water on the left and 0.2 m on
// the right, gives the pore-pressure resultant rho g h_mean w along the base
// normal and the torque (p_R - p_L) w^2 / 12; a block lifted off the bed gets none.
TEST(Coupling, UpliftFromThePressureBesideARestingBlock) {
    const double d = 0.01, re = 0.021, w = 0.06, h = 0.04, rho = 1000, g = 9.81;
    for (double lift : {0.0, 0.02}) {
        BlockSpec spec{planar(0.5, 0.5 * h + lift), planar(w, h), 0.0, 2000.0, 0.5};
        const Box bed{planar(0.0, -0.1), planar(1.0, 0.0)};
        BlockCoupling bc({spec}, {bed}, d, planar(0, -g), 1, 1e-3);
        bc.setUplift(true, rho, re);
        Particles p;
        bc.addParticles(p);
        // Two rows of three columns in each window (r_e beyond each side).
        for (int side = 0; side < 2; ++side)
            for (int c = 0; c < 3; ++c)
                for (int k = 0; k < 2; ++k) {
                    const double x = side ? 0.5 + 0.5 * w + re + (c + 0.5) * d : 0.5 - 0.5 * w - re - (c + 0.5) * d;
                    const double z = (k + 0.5) * d, depth = side ? 0.2 : 0.1;
                    p.add(planar(x, z), Vec::Zero(), Kind::Fluid);
                    p.pressure.back() = rho * g * (depth - z);
                }
        bc.afterStep(p, std::vector<Vec>(p.size(), Vec::Zero()), 1e-6);
        bc.record(0, p);
        const double pl = rho * g * 0.1, pr = rho * g * 0.2;
        const Vec F = bc.lastForce()[0];
        if (lift == 0.0) {
            EXPECT_NEAR(F[kUp], 0.5 * (pl + pr) * w, 1e-9);
            EXPECT_NEAR(bc.history()[0].back().torque, (pr - pl) * w * w / 12, 1e-9);
        } else {
            EXPECT_EQ(F[kUp], 0.0);  // water reaches the base: no modelled uplift
        }
        EXPECT_NEAR(F[0], 0.0, 1e-12);
    }
}

// The surface load (rigid.load = "surface_pressure") of still water H deep:
// each block particle holding the hydrostatic pressure at its centre (what
// the extrapolation gives it), the faces take it hydrostatically to d/2
// out, so the load is the buoyancy rho g w h exactly, tilted or not, and
// without torque when upright. A block resting on a permeable bed (uplift
// on) gets the same: its base takes the pore pressure beside it instead. On
// an impermeable bed its base takes nothing: the load is the water above,
// -rho g (H - h) w.
TEST(Coupling, SurfaceLoadOfStillWaterIsTheBuoyancy) {
    const double d = 0.01, re = 0.021, w = 0.06, h = 0.04, rho = 1000, g = 9.81, H = 0.3;
    struct Setup {
        double angle, lift;
        bool uplift;
    };
    for (const Setup& c : {Setup{0.0, 0.02, false}, Setup{0.3, 0.05, false}, Setup{0.0, 0.0, true}, Setup{0.0, 0.0, false}}) {
        BlockSpec spec{planar(0.5, 0.5 * h + c.lift), planar(w, h), c.angle, 2000.0, 0.5};
        const Box bed{planar(0.0, -0.1), planar(1.0, 0.0)};
        BlockCoupling bc({spec}, {bed}, d, planar(0, -g), 1, 1e-3);
        bc.setUplift(c.uplift, rho, re);
        bc.setSurfaceLoad(true);
        Particles p;
        bc.addParticles(p);
        for (std::size_t i = 0; i < p.size(); ++i) p.pressure[i] = rho * g * (H - p.pos[i][kUp]);
        for (int side = 0; side < 2; ++side)  // the uplift's windows, r_e beyond each side
            for (int col = 0; col < 3; ++col)
                for (int k = 0; k < 2; ++k) {
                    const double x = side ? 0.5 + 0.5 * w + re + (col + 0.5) * d : 0.5 - 0.5 * w - re - (col + 0.5) * d;
                    p.add(planar(x, (k + 0.5) * d), Vec::Zero(), Kind::Fluid);
                    p.pressure.back() = rho * g * (H - p.pos.back()[kUp]);
                }
        bc.afterStep(p, std::vector<Vec>(p.size(), planar(5.0, 5.0)), 1e-6);  // pair forces: ignored
        bc.record(0, p);
        const Vec F = bc.lastForce()[0];
        EXPECT_NEAR(F[0], 0.0, 1e-9) << c.angle;
        const bool impermeableBase = c.lift == 0.0 && !c.uplift;
        EXPECT_NEAR(F[kUp], impermeableBase ? -rho * g * (H - h) * w : rho * g * w * h, 1e-9) << c.angle;
        if (c.angle == 0.0) {
            EXPECT_NEAR(bc.history()[0].back().torque, 0.0, 1e-9);
        }
    }
}

// The velocities recorded beside a block: the water's mean u over the
// block's height one block length upstream, and within r_e above its top;
// NaN where no water is.
TEST(Coupling, RecordsApproachAndTopVelocities) {
    const double d = 0.01, w = 0.04, h = 0.04;
    BlockSpec spec{planar(0.5, 0.5 * h), planar(w, h), 0.0, 2300.0, 0.6};
    BlockCoupling bc({spec}, {}, d, planar(0, -9.81), 1, 1e-3);
    bc.setUplift(false, 1000.0, 2.1 * d);
    Particles p;
    bc.addParticles(p);
    for (int i = 0; i < 100; ++i)
        for (int k = 0; k < 10; ++k) {
            const Vec x = planar((i + 0.5) * d, (k + 0.5) * d);
            if (insideBlock(spec, x)) continue;
            // u = 0.3 m/s below the block's top, 0.7 m/s above it.
            p.add(x, planar(x[kUp] < h ? 0.3 : 0.7, 0.0), Kind::Fluid);
        }
    bc.record(0, p);
    EXPECT_DOUBLE_EQ(bc.history()[0].back().approach, 0.3);
    EXPECT_DOUBLE_EQ(bc.history()[0].back().top, 0.7);
    Particles dry;
    bc.addParticles(dry);
    bc.record(1, dry);
    EXPECT_TRUE(std::isnan(bc.history()[0].back().approach));
    EXPECT_TRUE(std::isnan(bc.history()[0].back().top));
}

// The load filter (rigid.load_filter_time): a block resting on a bed under a
// mean push below its friction capacity plus a 100 Hz fluctuation whose
// peaks exceed it (the weakly compressible water's sound, as measured under
// the plunging jet) creeps on the raw load and stays with the filter; a
// steady push above the capacity moves it either way, the filtered one a
// filter time later.
TEST(Coupling, LoadFilterKeepsTheSoundOfTheWaterFromCreepingABlock) {
    const double d = 0.005, w = 0.04, h = 0.04, dt = 1e-4;
    const double capacity = 0.6 * 2300 * w * h * 9.81;  // mu m g, N/m
    auto displacement = [&](double tau, double mean, double amplitude) {
        BlockSpec spec{planar(0.0, 0.5 * h), planar(w, h), 0.0, 2300.0, 0.6};
        BlockCoupling bc({spec}, {Box{planar(-1.0, -0.1), planar(1.0, 0.0)}}, d, planar(0, -9.81), 1, 1e-4);
        bc.setLoadFilter(tau);
        Particles p;
        bc.addParticles(p);
        for (int k = 1; k <= 5000; ++k) {
            const double F = mean + amplitude * std::sin(2 * M_PI * 100.0 * k * dt);
            bc.afterStep(p, std::vector<Vec>(p.size(), planar(F / p.size(), 0.0)), dt, k * dt);
        }
        bc.record(0.5, p);
        return bc.history()[0].back().center[0] - spec.center[0];
    };
    const double creep = displacement(0.0, 0.5 * capacity, 2.0 * capacity);
    const double filtered = displacement(0.02, 0.5 * capacity, 2.0 * capacity);
    EXPECT_GT(creep, 1e-3);             // crept over a millimetre in 0.5 s
    EXPECT_LT(std::abs(filtered), 1e-5);  // the 100 Hz part is cut to 1/12.6: peaks 0.66 of the capacity
    const double raw = displacement(0.0, 1.5 * capacity, 0.0), late = displacement(0.02, 1.5 * capacity, 0.0);
    EXPECT_GT(raw, 1e-3);
    // Raw: slides from the onset at (1.5 - 1) C / m. Filtered: the push 1.5 C (1 - exp(-t / tau)) passes
    // the capacity at tau ln 3 and then approaches 1.5 C; integrating that with Coulomb's law over 0.5 s
    // gives 0.841 of the raw displacement.
    EXPECT_NEAR(late / raw, 0.841, 0.01);
}

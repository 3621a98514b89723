// The Bullet wrapper: planar dynamics (World) and six degrees of freedom (World3), resting contact, Coulomb friction.
#include <cmath>
#include <gtest/gtest.h>

#include "rigid/world.hpp"

using namespace emps::rigid;

namespace {
// A 4 cm x 2 cm concrete block on a fixed bed whose top is z = 0.
struct BlockOnBed {
    World world;
    int block;
    explicit BlockOnBed(const Vec2& gravity, double friction = 0.6) : world(gravity) {
        world.addBox({Vec2(0, -0.05), Vec2(2.0, 0.1), 0, 0, 1.0});  // bed, friction 1: the block's sets the product
        block = world.addBox({Vec2(0, 0.01), Vec2(0.04, 0.02), 0, 2300, friction});
    }
};
}  // namespace

TEST(Rigid, FreeBodyFollowsNewtonInThePlane) {
    World w(Vec2(0, 0));
    const int b = w.addBox({Vec2(0, 0), Vec2(0.04, 0.02), 0, 2300, 0.5});
    const double m = 2300 * 0.04 * 0.02, inertia = m * (0.04 * 0.04 + 0.02 * 0.02) / 12;
    EXPECT_NEAR(w.mass(b), m, 1e-12);
    const Vec2 f(0.3, -0.2);
    const double tq = 1e-4;
    w.setLoad(b, f, tq);
    const double t = 0.1;
    for (int k = 0; k < 100; ++k) w.step(t / 100, 1);
    const State s = w.state(b);
    // Semi-implicit Euler over 100 steps: x = a t^2/2 (1 + 1/N); 2% covers it.
    EXPECT_NEAR(s.center.x(), f.x() / m * t * t / 2, 0.02 * std::abs(f.x() / m * t * t / 2));
    EXPECT_NEAR(s.center.y(), f.y() / m * t * t / 2, 0.02 * std::abs(f.y() / m * t * t / 2));
    EXPECT_NEAR(s.velocity.x(), f.x() / m * t, 1e-9);
    EXPECT_NEAR(s.angularVelocity, tq / inertia * t, 1e-6 * tq / inertia * t);
}

TEST(Rigid, BlockAtRestStaysAtRest) {
    BlockOnBed s(Vec2(0, -9.81));
    double maxMove = 0, maxSpeed = 0;
    for (int k = 0; k < 20000; ++k) {  // 2 s at the fluid's 1e-4 s
        s.world.step(1e-4, 1);
        const State st = s.world.state(s.block);
        maxMove = std::max(maxMove, (st.center - Vec2(0, 0.01)).norm());
        maxSpeed = std::max(maxSpeed, st.velocity.norm());
    }
    // No creep, sinking or jitter: under 0.1 mm (0.5% of the block height),
    // which includes the settling into Bullet's 1 mm collision margin.
    EXPECT_LT(maxMove, 1e-4);
    EXPECT_LT(maxSpeed, 1e-2);
    EXPECT_TRUE(s.world.inContact(s.block));
}

// A slope of angle alpha is gravity tilted by alpha against the bed.
static double slideAfter(double alphaDeg, double mu, double t) {
    const double a = alphaDeg * M_PI / 180;
    BlockOnBed s(Vec2(9.81 * std::sin(a), -9.81 * std::cos(a)), mu);
    const int n = static_cast<int>(t / 1e-4);
    for (int k = 0; k < n; ++k) s.world.step(1e-4, 1);
    return s.world.state(s.block).center.x();
}

TEST(Rigid, FrictionHoldsBelowTheFrictionAngleAndSlidesAbove) {
    const double mu = 0.5;  // friction angle atan(0.5) = 26.6 degrees
    EXPECT_LT(std::abs(slideAfter(20, mu, 0.5)), 1e-4);
    // Above it the block slides with a = g (sin a - mu cos a); over 0.5 s:
    const double a = 35 * M_PI / 180, t = 0.5;
    const double expected = 0.5 * 9.81 * (std::sin(a) - mu * std::cos(a)) * t * t;
    EXPECT_NEAR(slideAfter(35, mu, t), expected, 0.1 * expected);
}

// Sub-stepping (World::step(dt, n)): the fluid's load is held for the whole
// fluid step and Bullet takes n semi-implicit Euler steps of dt/n. Then the
// velocity gains exactly a dt whatever n, and the displacement is
// a dt^2 (n + 1) / (2n): from a dt^2 (one Bullet step, first order) towards
// the exact a dt^2 / 2 as n grows. Checked to round-off for n = 1, 10, 100.
TEST(Rigid, SubstepsHoldTheLoadAndRefineTheStep) {
    for (int n : {1, 10, 100}) {
        World w(Vec2(0, -9.81));
        const int b = w.addBox({Vec2(0, 0), Vec2(0.04, 0.04), 0, 2300, 0.5});
        const double m = w.mass(b), dt = 1e-3;
        const Vec2 f(0.5, 2.0);
        w.setLoad(b, f, 0.0);
        w.step(dt, n);
        const Vec2 a = f / m + Vec2(0, -9.81);
        const State s = w.state(b);
        EXPECT_NEAR(s.velocity.x(), a.x() * dt, 1e-12) << n;
        EXPECT_NEAR(s.velocity.y(), a.y() * dt, 1e-12) << n;
        const double k = (n + 1.0) / (2.0 * n);
        EXPECT_NEAR(s.center.x(), a.x() * dt * dt * k, 1e-12) << n;
        EXPECT_NEAR(s.center.y(), a.y() * dt * dt * k, 1e-12) << n;
    }
}

// World3: the same bodies in space, all six degrees of freedom.
TEST(Rigid3, FreeBodyFollowsNewtonInSpace) {
    World3 w(Vec3(0, 0, 0));
    const Vec3 size(0.04, 0.03, 0.02);
    const int b = w.addBox({Vec3(0, 0, 0), size, Quat::Identity(), 2300, 0.5});
    const double m = 2300 * size.prod();
    EXPECT_NEAR(w.mass(b), m, 1e-12);
    const Vec3 f(0.3, -0.1, -0.2), tq(2e-5, 0, 0);  // a torque about x: I_x = m (b^2 + c^2) / 12
    const double ix = m * (size.y() * size.y() + size.z() * size.z()) / 12;
    w.setLoad(b, f, tq);
    const double t = 0.1;
    for (int k = 0; k < 100; ++k) w.step(t / 100, 1);
    const State3 s = w.state(b);
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(s.velocity[a], f[a] / m * t, 1e-9) << a;
        EXPECT_NEAR(s.center[a], f[a] / m * t * t / 2, 0.02 * std::abs(f[a] / m * t * t / 2)) << a;
    }
    EXPECT_NEAR(s.angularVelocity.x(), tq.x() / ix * t, 1e-6 * tq.x() / ix * t);
    EXPECT_NEAR(s.angularVelocity.y(), 0.0, 1e-12);
    // The turn about x: the quaternion's angle, its axis x.
    const Eigen::AngleAxisd turn(s.orientation);
    EXPECT_NEAR(turn.angle(), tq.x() / ix * t * t / 2, 0.02 * tq.x() / ix * t * t / 2);
    EXPECT_NEAR(std::abs(turn.axis().x()), 1.0, 1e-9);
}

TEST(Rigid3, BlockAtRestStaysAtRestAndSlidesAcrossAboveTheFrictionAngle) {
    // A 4 x 3 x 2 cm block on a fixed bed whose top is z = 0; gravity tilted
    // by alpha in y: a slope across the flow.
    auto slide = [](double alphaDeg, double mu) {
        const double a = alphaDeg * M_PI / 180;
        World3 w(Vec3(0, 9.81 * std::sin(a), -9.81 * std::cos(a)));
        w.addBox({Vec3(0, 0, -0.05), Vec3(2, 2, 0.1), Quat::Identity(), 0, 1.0});
        const int b = w.addBox({Vec3(0, 0, 0.01), Vec3(0.04, 0.03, 0.02), Quat::Identity(), 2300, mu});
        double maxMove = 0;
        for (int k = 0; k < 5000; ++k) {  // 0.5 s at the fluid's 1e-4 s
            w.step(1e-4, 1);
            maxMove = std::max(maxMove, (w.state(b).center - Vec3(0, 0, 0.01)).norm());
        }
        EXPECT_TRUE(w.inContact(b));
        return std::make_pair(maxMove, w.state(b));
    };
    const double still = slide(0, 0.6).first;
    EXPECT_LT(still, 1e-4);  // as the planar block: within Bullet's 1 mm margin's settling
    // tan 30 deg = 0.577: mu 0.7 holds it, mu 0.3 lets it slide along +y by
    // g (sin a - mu cos a) t^2 / 2 = 0.28 m over 0.5 s.
    EXPECT_LT(slide(30, 0.7).first, 1e-3);
    const auto [moved, s] = slide(30, 0.3);
    const double expected = 9.81 * (std::sin(M_PI / 6) - 0.3 * std::cos(M_PI / 6)) * 0.25 / 2;
    EXPECT_NEAR(s.center.y(), expected, 0.05 * expected);
    EXPECT_NEAR(s.center.x(), 0.0, 1e-6);
    EXPECT_LT(Eigen::AngleAxisd(s.orientation).angle(), 1e-3);  // it slides, it does not tip
}

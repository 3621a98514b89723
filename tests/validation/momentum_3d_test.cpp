// Action equals reaction between fluid and a block in 3D (run as 3d:...),
// as the 2D test (momentum_test.cpp) shows it in the plane: in a closed
// tank the only horizontal forces on fluid plus block are the walls', so the
// horizontal momentum of fluid plus block, along x and along y, equals minus
// the impulse the fluid gave the walls at every step, to round-off (1e-6 of
// the largest fluid momentum of the run).
#include <cmath>
#include <gtest/gtest.h>

#include "coupling/blocks.hpp"
#include "support.hpp"

using namespace emps;

TEST(Momentum3D, FluidPlusBlockMomentumEqualsMinusWallImpulse) {
    // A block turned 0.6 rad about (1, 1, 1), dropped into the tank off its centre
    // in x and y: an asymmetric splash, the block pushed about and tumbling.
    Scene scene = buildScene(loadCaseTable(cases_test::casePath("3d/floating_block.toml"),
                                           {"particles.spacing=0.01", "time.dt=2e-4", "blocks.0.center=[0.06, 0.1, 0.11]",
                                            "blocks.0.orientation=[0.955336489, 0.170618671, 0.170618671, 0.170618671]", "blocks.0.density=800"}));
    cases_test::CoupledBlocks coupled(scene);
    BlockCoupling& blocks = coupled.blocks;
    Solver& solver = coupled.solver;
    const Rigid& rigid = *scene.rigid;
    const double m = scene.fluid.density * scene.res.volume, dt = scene.fluid.dt;
    const double blockMass = rigid.blocks[0].density * rigid.blocks[0].size.prod();
    Eigen::Vector2d wallImpulse = Eigen::Vector2d::Zero();
    double largest = 0, worst = 0, blockLargest = 0, turnLargest = 0;
    for (int step = 0; step < 1500; ++step) {  // 0.3 s: fall, impact at 0.17 s, tumbling
        ASSERT_FALSE(coupled.step());
        const auto& p = solver.particles();
        Eigen::Vector2d fluid = Eigen::Vector2d::Zero();
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.kind[i] == Kind::Fluid) fluid += m * p.vel[i].head<2>();
            if (p.kind[i] == Kind::Wall || p.kind[i] == Kind::Dummy) wallImpulse += solver.boundaryForce()[i].head<2>() * dt;
        }
        const auto body = blocks.state().bodies[0];
        const Eigen::Vector2d block = blockMass * body.velocity.head<2>();
        largest = std::max(largest, fluid.cwiseAbs().maxCoeff());
        blockLargest = std::max(blockLargest, block.cwiseAbs().minCoeff());
        turnLargest = std::max(turnLargest, body.angularVelocity.norm());
        worst = std::max(worst, (fluid + block + wallImpulse).cwiseAbs().maxCoeff());
    }
    std::printf("largest |P_fluid| %.3g, block's smaller of |P_x|, |P_y| %.3g, largest |omega| %.3g rad/s, "
                "largest |P_fluid + P_block + J_walls| %.3g N s\n", largest, blockLargest, turnLargest, worst);
    EXPECT_GT(blockLargest, 1e-6);  // the block moved along both x and y: the test means something
    EXPECT_GT(turnLargest, 0.1);    // and turned
    EXPECT_LT(worst, 1e-6 * largest);
}

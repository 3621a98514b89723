// Action equals reaction between fluid and blocks (issue 4). In a closed tank
// the only horizontal forces on fluid plus block are the walls' (gravity is
// vertical, the block touches nothing but water): so the horizontal momentum
// of fluid plus block must equal minus the impulse the fluid gave the walls,
// at every step. The pair forces of the scheme are antisymmetric and the
// block's load is the exact reaction of the fluid's pair terms, so this holds
// to round-off; the bound is 1e-6 of the largest fluid momentum of the run.
#include <cmath>
#include <gtest/gtest.h>

#include "coupling/blocks.hpp"
#include "support.hpp"

using namespace emps;

TEST(Momentum, FluidPlusBlockMomentumEqualsMinusWallImpulse) {
    // A tilted block dropped into the tank off its centre: an asymmetric
    // splash and sideways sloshing, the block pushed about.
    Scene scene = buildScene(loadCaseTable(cases_test::casePath("floating_block.toml"),
                                           {"particles.spacing=0.01", "time.dt=2e-4", "blocks.0.center.0=0.2",
                                            "blocks.0.center.1=0.26", "blocks.0.angle=0.3", "blocks.0.density=800"}));
    cases_test::CoupledBlocks coupled(scene);
    BlockCoupling& blocks = coupled.blocks;
    Solver& solver = coupled.solver;
    const Rigid& rigid = *scene.rigid;
    const double m = scene.fluid.density * scene.res.volume, dt = scene.fluid.dt;
    const double blockMass = rigid.blocks[0].density * rigid.blocks[0].size.prod();
    double wallImpulse = 0, largest = 0, worst = 0, blockLargest = 0;
    for (int step = 0; step < 2500; ++step) {  // 0.5 s: fall, impact, sloshing
        ASSERT_FALSE(coupled.step());
        const auto& p = solver.particles();
        double fluid = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.kind[i] == Kind::Fluid) fluid += m * p.vel[i][0];
            if (p.kind[i] == Kind::Wall || p.kind[i] == Kind::Dummy) wallImpulse += solver.boundaryForce()[i][0] * dt;
        }
        const double block = blockMass * blocks.state().bodies[0].velocity.x();
        largest = std::max(largest, std::abs(fluid));
        blockLargest = std::max(blockLargest, std::abs(block));
        worst = std::max(worst, std::abs(fluid + block + wallImpulse));
    }
    std::printf("largest |P_fluid| %.3g, |P_block| %.3g, largest |P_fluid + P_block + J_walls| %.3g N s/m\n", largest,
                blockLargest, worst);
    EXPECT_GT(blockLargest, 1e-4);  // the block did move sideways: the test means something
    EXPECT_LT(worst, 1e-6 * largest);
}

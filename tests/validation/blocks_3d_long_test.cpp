// Rigid blocks in a 3D still tank (run as 3d:..., label long: about 10
// minutes each on 2 cores): Archimedes for a floating block at two
// densities, and a resting block that stays put.
#include <cstdio>
#include <gtest/gtest.h>
#include <string>

#include "support.hpp"

using namespace emps;

// Issue 21: the draft within 5% of rho_b / rho_w h, measured from the water
// level the run reaches (the tank's outer fifths in x), the block's centre
// averaged over the last half (mean_position; about 4 bob periods).
TEST(FloatingBlock3D, DraftIsDensityRatioTimesHeight) {
    for (double rho : {500.0, 800.0}) {
        const RunResult r = cases_test::runCase("3d/floating_block.toml", {"blocks.0.density=" + std::to_string(rho)});
        ASSERT_EQ(r.status, "ok");
        const double height = 0.03, expected = rho / 1000.0 * height;
        const double draft = r.summary["water_level"].get<double>() -
                             (r.summary["blocks"][0]["mean_position"][2].get<double>() - 0.5 * height);
        std::printf("block density %.0f: draft %.5f m, expected %.5f m\n", rho, draft, expected);
        EXPECT_NEAR(draft, expected, 0.05 * expected) << "block density " << rho;
    }
}

// A concrete block on the permeable bed stays where it was put: it moves
// less than the motion threshold (1 mm), and never tips.
TEST(RestingBlock3D, StaysPut) {
    const RunResult r = cases_test::runCase("3d/resting_block.toml");
    ASSERT_EQ(r.status, "ok");
    const auto& b = r.summary["blocks"][0];
    // Reported: the vertical fluid force beyond the buoyancy (the 2D block's is within 2.3% of it).
    const double buoyancy = 1000 * 9.81 * 0.06 * 0.04 * 0.03;
    std::printf("vertical fluid force / buoyancy %.4f\n", 1 + b["mean_lift"].get<double>() / buoyancy);
    EXPECT_TRUE(b["first_motion_time"].is_null()) << b.dump();
    EXPECT_LT(b["max_displacement"].get<double>(), 1e-3);
    EXPECT_LT(b["max_rotation"].get<double>(), 0.01);
}

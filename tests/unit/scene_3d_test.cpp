// The scene builders in 3D (linked to the 3D libraries, run as 3d:...): the
// tank's box of walls, the channel between its side walls, blocks oriented
// by quaternions, armour layers across the channel, and what has no 3D
// layout refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cases/case_file.hpp"
#include "cases/scene.hpp"

using namespace emps;

namespace {
const std::string kCase = std::string(EMPS_SOURCE_DIR) + "/cases/3d/hydrostatic.toml";

std::string errorOf(const std::string& path, const std::vector<std::string>& overrides) {
    try {
        buildScene(loadCaseTable(path, overrides));
    } catch (const CaseError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

// The tank's water fills its inner box on the lattice, with a wall layer on
// the floor and each of the four sides and none on top.
TEST(Scene3D, TankIsABoxOfWallsAroundItsWater) {
    const Scene s = buildScene(loadCaseTable(kCase, {}));
    ASSERT_TRUE(s.stillTank);
    EXPECT_EQ(s.particles.count(Kind::Fluid), 30u * 15u * 15u);  // 0.15 x 0.075 x 0.075 m at d = 5 mm
    EXPECT_DOUBLE_EQ(s.stillTank->width * acrossWidth(s), 0.15 * 0.075);
    const double d = s.fluid.spacing;
    Vec lo = Vec::Constant(1e9), hi = Vec::Constant(-1e9);
    Vec wallLo = lo, wallHi = hi;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const Vec& x = s.particles.pos[i];
        if (s.particles.kind[i] == Kind::Fluid) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
        if (s.particles.kind[i] == Kind::Wall) wallLo = wallLo.cwiseMin(x), wallHi = wallHi.cwiseMax(x);
    }
    const Vec inner{0.15, 0.075, 0.075};
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(lo[a], 0.5 * d, 1e-12) << "axis " << a;
        EXPECT_NEAR(hi[a], inner[a] - 0.5 * d, 1e-12) << "axis " << a;
        EXPECT_LT(wallLo[a], 0.0) << "no wall below axis " << a;
    }
    EXPECT_GT(wallHi[0], 0.15);
    EXPECT_GT(wallHi[1], 0.075);
    EXPECT_LT(wallHi[2], 0.12);  // the walls end at their height: the top is open
}

// The drop-jet channel in 3D: every shape spans the width, with a side wall
// on either side; the initial water lies between them.
TEST(Scene3D, ChannelLiesBetweenItsSideWalls) {
    const Scene s = buildScene(loadCaseTable(std::string(EMPS_SOURCE_DIR) + "/cases/3d/drop_jet.toml", {}));
    ASSERT_TRUE(s.channel);
    EXPECT_DOUBLE_EQ(acrossWidth(s), 0.1);
    int sides = 0;
    for (const auto& sh : s.geometry.solids) sides += sh.name == "channel.side_front" || sh.name == "channel.side_back";
    EXPECT_EQ(sides, 2);
    for (std::size_t i = 0; i < s.particles.size(); ++i)
        if (s.particles.kind[i] == Kind::Fluid) {
            EXPECT_GT(s.particles.pos[i][1], 0.0);
            EXPECT_LT(s.particles.pos[i][1], 0.1);
        }
}

// [[block_layers]] in 3D: blocks square in plan, in lanes across the
// channel within the layer's y range, each on the bed or on the row below,
// no two overlapping, the same for a seed.
TEST(Scene3D, BlockLayersFillLanesAcrossTheChannel) {
    const std::string jet = std::string(EMPS_SOURCE_DIR) + "/cases/3d/drop_jet.toml";
    const std::string layer = "block_layers=[{x_start=0.02, x_end=0.3, size_min=0.02, size_max=0.03, gap=0.005, "
                              "density=2300.0, friction=0.6, seed=1";
    auto blocks = [&](const std::string& extra) { return buildScene(loadCaseTable(jet, {layer + extra + "}]"})).rigid->blocks; };
    const auto a = blocks(""), again = blocks("");
    const double d = 0.01;  // the 3D channel's spacing
    std::vector<int> lanes;  // a lane is size_max wide, gap from the next
    for (std::size_t b = 0; b < a.size(); ++b) {
        const Vec& c = a[b].center;
        const Vec& sz = a[b].size;
        EXPECT_DOUBLE_EQ(sz[0], sz[1]);
        EXPECT_NEAR(std::remainder(sz[0], d), 0.0, 1e-12);
        EXPECT_GE(c[1] - 0.5 * sz[1], 0.005 - 1e-12);  // gap from the side walls by default
        EXPECT_LE(c[1] + 0.5 * sz[1], 0.095 + 1e-12);
        EXPECT_NEAR(c[2] - 0.5 * sz[2], 0.0, 1e-12);  // on the flat bed below the drop
        EXPECT_EQ(c, again[b].center);
        const int lane = static_cast<int>((c[1] - 0.005) / (0.03 + 0.005));
        if (std::find(lanes.begin(), lanes.end(), lane) == lanes.end()) lanes.push_back(lane);
    }
    EXPECT_GE(lanes.size(), 2u);  // two lanes of 3 cm fit in 9 cm with 5 mm between them
    EXPECT_GE(a.size(), 2u * 8u);
    // Two rows: every block of the second rests on one of the first, and none overlaps another.
    const auto two = blocks(", rows=2");
    ASSERT_GT(two.size(), a.size());
    int raised = 0;
    for (std::size_t p = 0; p < two.size(); ++p) {
        raised += two[p].center[2] - 0.5 * two[p].size[2] > 0.01;
        for (std::size_t q = p + 1; q < two.size(); ++q) {
            bool overlap = true;
            for (int ax = 0; ax < 3; ++ax)
                overlap = overlap && std::abs(two[p].center[ax] - two[q].center[ax]) <
                                         0.5 * (two[p].size[ax] + two[q].size[ax]) - 1e-9;
            EXPECT_FALSE(overlap) << "blocks " << p << " and " << q;
        }
    }
    EXPECT_GT(raised, 0);
    const std::string narrow = errorOf(jet, {layer + ", y_start=0.04, y_end=0.06}]"});
    EXPECT_NE(narrow.find("block_layers.0.y_end"), std::string::npos) << narrow;
}

TEST(Scene3D, WhatHasNo3DLayoutIsRefusedByKey) {
    // A 3D block: placed one by one, oriented by a unit quaternion, not by a 2D angle.
    const std::string block = "blocks=[{center=[0.05, 0.03, 0.02], size=[0.02, 0.02, 0.02], density=2400.0, friction=0.6";
    EXPECT_EQ(errorOf(kCase, {block + ", orientation=[0.9238795, 0.0, 0.3826834, 0.0]}]"}), "");
    EXPECT_NE(errorOf(kCase, {block + ", angle=0.3}]"}).find("a 3D block takes orientation"), std::string::npos);
    const std::string q = errorOf(kCase, {block + ", orientation=[1.0, 0.0, 1.0, 0.0]}]"});
    EXPECT_NE(q.find("unit quaternion"), std::string::npos) << q;
    // And a 2D case in the 3D solver names the one that runs it.
    const std::string two = errorOf(std::string(EMPS_SOURCE_DIR) + "/cases/hydrostatic.toml", {});
    EXPECT_NE(two.find("emps_cli runs it"), std::string::npos) << two;
}

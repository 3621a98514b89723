// The Simulation object: a simulation built from another's state() continues
// bit for bit, with the blocks and the diagnostics' sums; and the scene's
// optional parts decide which parts it runs.
#include <gtest/gtest.h>

#include "cases/case_file.hpp"
#include "diagnostics/blocks.hpp"
#include "sim/simulation.hpp"
#include "tank_case.hpp"

using namespace emps;

namespace {
// The small still tank with a floating block in it (and `extra` TOML).
Scene tankWithBlock(const std::string& extra = "") {
    toml::table t = parseCaseText(std::string(kTank) + extra);
    applyOverride(t, "particles.spacing=0.01");
    applyOverride(t, "time.dt=1e-4");
    toml::table block;
    block.insert("center", toml::array{0.1, 0.1});
    block.insert("size", toml::array{0.04, 0.04});
    block.insert("density", 500.0);
    block.insert("friction", 0.5);
    t.insert("blocks", toml::array{block});
    return buildScene(t);
}

void expectSame(const Particles& a, const Particles& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a.id[i], b.id[i]);
        ASSERT_EQ(a.pos[i], b.pos[i]) << "particle " << i;
        ASSERT_EQ(a.vel[i], b.vel[i]) << "particle " << i;
        ASSERT_EQ(a.pressure[i], b.pressure[i]) << "particle " << i;
    }
}
}  // namespace

TEST(Simulation, ContinuesBitForBitFromItsState) {
    // With the block's load filter too: its state (the filtered load) is part of the saved state.
    for (const char* extra : {"", "[rigid]\nload_filter_time = 0.01\n"}) {
        SCOPED_TRACE(extra);
        const Scene scene = tankWithBlock(extra);
        ASSERT_TRUE(scene.rigid && scene.stillTank && !scene.channel);
        Simulation through(scene, 0.02);
        for (int k = 0; k < 100; ++k) through.step();
        through.record();
        SimState saved = through.state();
        // The state survives its JSON form (what a checkpoint stores besides the particles).
        SimState copy = saved;
        stateFromJson(stateToJson(saved), copy);
        EXPECT_EQ(stateToJson(copy), stateToJson(saved));
        Simulation resumed(scene, 0.02, std::move(copy));
        EXPECT_EQ(resumed.steps(), 100);
        for (int k = 0; k < 100; ++k) {
            through.step();
            resumed.step();
        }
        expectSame(through.particles(), resumed.particles());
        nlohmann::json a, b;
        std::map<std::string, Series> sa, sb;
        std::vector<NamedArray> xa, xb;
        through.record();
        resumed.record();
        through.finish(a, sa, xa);
        resumed.finish(b, sb, xb);
        EXPECT_EQ(a, b);
        ASSERT_EQ(xa.size(), 1u);  // the block's series, and no mean-flow grid without a channel
        EXPECT_EQ(xa[0].path, "blocks/0/series");
    }
}

// A load cell on a block reads, every step, the very load the block's series records at output times.
TEST(Simulation, BlockForceProbeReadsTheBlocksLoadEveryStep) {
    const Scene scene = tankWithBlock("[[probes]]\nname = \"cell\"\nquantity = \"block_force\"\nblock = 0\n");
    Simulation sim(scene, 0.02);
    for (int k = 0; k < 60; ++k) sim.step();
    sim.record();
    nlohmann::json j;
    std::map<std::string, Series> series;
    std::vector<NamedArray> arrays;
    sim.finish(j, series, arrays);
    const auto& probe = j["probes"][0];
    EXPECT_EQ(probe["quantity"], "block_force");
    EXPECT_EQ(probe["block"], 0);
    EXPECT_EQ(probe["position"][0], 0.1);  // the block's centre
    ASSERT_EQ(probe["series"].size(), 60u);
    const NamedArray& s = arrays.at(0);
    ASSERT_EQ(s.path, "blocks/0/series");
    const double* last = s.data.data() + (s.rows - 1) * s.cols;  // t, x, z, angle, u, w, omega, fx, fz, ...
    const auto& sample = probe["series"].back();
    EXPECT_EQ(sample[0].get<double>(), last[0]);
    EXPECT_EQ(sample[1][0].get<double>(), last[7]);
    EXPECT_EQ(sample[1][1].get<double>(), last[8]);
    EXPECT_GT(sample[1][1].get<double>(), 0.0);  // the water holds the block up
    // Consecutive steps differ: it is sampled every step, not held between outputs.
    EXPECT_NE(probe["series"][10][1][1], probe["series"][11][1][1]);
}

TEST(Simulation, RefusesAStateWithOtherParts) {
    const Scene withBlock = tankWithBlock();
    const Scene plain = buildScene(parseCaseText(kTank));
    Simulation sim(plain, 0.1);
    EXPECT_THROW(Simulation(withBlock, 0.1, sim.state()), std::invalid_argument);
}

TEST(Simulation, LoadFilterLongerThanTheFlowsTimeScalesIsRefused) {
    try {
        tankWithBlock("[rigid]\nload_filter_time = 0.1\n");
        FAIL() << "a 0.1 s load filter was accepted";
    } catch (const CaseError& e) {
        EXPECT_NE(std::string(e.what()).find("rigid.load_filter_time"), std::string::npos) << e.what();
    }
    EXPECT_EQ(tankWithBlock("[rigid]\nload_filter_time = 0.02\n").rigid->loadFilterTime, 0.02);
}

// rigid.load = "surface_pressure" reads the blocks' extrapolated pressure:
// without numerics.wall_pressure = "extrapolated" the case is refused, naming
// both keys; an unknown load is refused too.
TEST(Simulation, SurfaceLoadNeedsTheExtrapolatedWallPressure) {
    auto refusal = [](const std::string& extra) -> std::string {
        try {
            tankWithBlock(extra);
        } catch (const CaseError& e) {
            return e.what();
        }
        return "";
    };
    const std::string eos = refusal("[rigid]\nload = \"surface_pressure\"\n");
    EXPECT_NE(eos.find("rigid.load"), std::string::npos) << eos;
    EXPECT_NE(eos.find("numerics.wall_pressure"), std::string::npos) << eos;
    const std::string unknown = refusal("[rigid]\nload = \"surface\"\n");
    EXPECT_NE(unknown.find("pair_forces"), std::string::npos) << unknown;
    const Scene ok = tankWithBlock("[rigid]\nload = \"surface_pressure\"\n[numerics]\nwall_pressure = \"extrapolated\"\n");
    EXPECT_TRUE(ok.rigid->surfaceLoad);
    EXPECT_FALSE(tankWithBlock().rigid->surfaceLoad);
}

// Bullet's angle wraps at +-pi; a block that tumbles over turns on, and its
// largest rotation says so.
TEST(Simulation, MaxRotationCountsATumbleThroughHalfATurn) {
    const Scene scene = tankWithBlock();
    BlockCoupling bc(scene.rigid->blocks, {}, scene.fluid.spacing, scene.fluid.gravity, 1, 1e-3);
    BlockCoupling::State st = bc.state();
    const Vec c = scene.rigid->blocks[0].center;
    for (double a : {0.0, 1.5, 3.0, -1.8, -0.3})  // 0, 1.5, 3.0, 4.48, 5.98 rad turned
        st.history[0].push_back({0.1 * st.history[0].size(), c, a, Vec::Zero(), 0.0, Vec::Zero(), 0.0, true});
    bc.restore(st);
    std::vector<NamedArray> arrays;
    const nlohmann::json j = blockSummary(scene, bc, 0.0, arrays);
    EXPECT_NEAR(j[0]["max_rotation"].get<double>(), 2 * M_PI - 0.3, 1e-12);
    EXPECT_TRUE(j[0]["dislodged"].get<bool>());
}

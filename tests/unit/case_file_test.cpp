// Bad input gets a clear error naming the key and the line.
#include <chrono>
#include <gtest/gtest.h>
#include <string>
#include <utility>
#include <vector>

#include "cases/case_file.hpp"
#include "cases/scene.hpp"
#include "tank_case.hpp"

using namespace emps;

namespace {


std::string errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
        toml::table t = parseCaseText(text);
        for (const auto& o : overrides) applyOverride(t, o);
        buildScene(t);
    } catch (const CaseError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(CaseFile, ValidCaseBuilds) {
    EXPECT_EQ(errorOf(kTank), "");
    const Scene s = buildScene(parseCaseText(kTank));
    EXPECT_EQ(s.particles.count(Kind::Fluid), 10u * 5u);
    EXPECT_GT(s.particles.count(Kind::Wall), 0u);
    EXPECT_GT(s.particles.count(Kind::Dummy), 0u);
}

TEST(CaseFile, SyntaxErrorNamesLine) {
    std::string bad = kTank;
    bad.replace(bad.find("end = 0.1"), 9, "end = = 0.1");
    EXPECT_NE(errorOf(bad).find("line 9"), std::string::npos) << errorOf(bad);
}

TEST(CaseFile, UnknownKeyNamesKeyAndLine) {
    std::string bad = kTank;
    bad.replace(bad.find("density = 1000.0"), 16, "densty = 1000.0");
    const std::string e = errorOf(bad);
    EXPECT_NE(e.find("fluid.densty"), std::string::npos) << e;
    EXPECT_NE(e.find("line 12"), std::string::npos) << e;
}

TEST(CaseFile, MissingKeyIsNamed) {
    std::string bad = kTank;
    bad.erase(bad.find("sound_speed = 15.0"), 18);
    EXPECT_NE(errorOf(bad).find("fluid.sound_speed"), std::string::npos);
}

TEST(CaseFile, RulesAreEnforced) {
    EXPECT_NE(errorOf(kTank, {"particles.spacing=-0.01"}).find("must be > 0"), std::string::npos);
    EXPECT_NE(errorOf(kTank, {"particles.influence_ratio=1.2"}).find("[1.5, 4]"), std::string::npos);
    EXPECT_NE(errorOf(kTank, {"time.dt=1e-3"}).find("acoustic CFL"), std::string::npos);
    EXPECT_NE(errorOf(kTank, {"water.depth=0.5"}).find("water.depth"), std::string::npos);
    EXPECT_NE(errorOf(kTank, {"fluid.viscosity=-1"}).find("fluid.viscosity"), std::string::npos);
    EXPECT_NE(errorOf(kTank, {"scene=\"tsunami\""}).find("unknown scene"), std::string::npos);
}

TEST(CaseFile, OverridesSetNestedKeysAndArrayElements) {
    toml::table t = parseCaseText(kTank);
    applyOverride(t, "particles.spacing=0.01");
    applyOverride(t, "gravity.1=-9.80665");
    const Scene s = buildScene(t);
    EXPECT_DOUBLE_EQ(s.fluid.spacing, 0.01);
    EXPECT_DOUBLE_EQ(s.fluid.gravity[kUp], -9.80665);
    EXPECT_THROW(applyOverride(t, "gravity.5=1"), CaseError);
    EXPECT_THROW(applyOverride(t, "tank.*.width=1"), CaseError);  // not an array
    EXPECT_THROW(applyOverride(t, "novalue"), CaseError);
    // A key the scene does not know is refused once the case is built, and
    // the message says where it came from.
    applyOverride(t, "fluid.colour=\"blue\"");
    try {
        buildScene(t);
        FAIL();
    } catch (const CaseError& e) {
        EXPECT_NE(std::string(e.what()).find("'fluid.colour' (from --set)"), std::string::npos) << e.what();
    }
}

TEST(CaseFile, MissingFileIsNamed) {
    try {
        loadCaseTable("/nonexistent/case.toml");
        FAIL();
    } catch (const CaseError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/case.toml"), std::string::npos);
    }
}

// The drop jet's analysis windows are case keys; a bad one is named.
TEST(CaseFile, DiagnosticsWindowsAreKeysWithChecks) {
    const std::string path = std::string(EMPS_SOURCE_DIR) + "/cases/drop_jet.toml";
    const Scene s = buildScene(loadCaseTable(path, {"diagnostics.judged_region=[0.0, 0.5]", "diagnostics.profile_bin=0.02"}));
    ASSERT_TRUE(s.channel && s.jetDiagnostics && !s.stillTank && !s.rigid);
    EXPECT_EQ(s.jetDiagnostics->regionX0, 0.0);
    EXPECT_EQ(s.jetDiagnostics->regionX1, 0.5);
    EXPECT_EQ(s.jetDiagnostics->profileBin, 0.02);
    EXPECT_EQ(s.jetDiagnostics->jetX0, 0.1);  // the default
    EXPECT_EQ(s.jetDiagnostics->momentumX1, s.channel->tailwaterStation);
    // The momentum sections: one on each side of the drop, the upstream one past the inflow buffer.
    for (const std::string bad : {"diagnostics.judged_region=[0.8, -0.1]", "diagnostics.bottom_jet_x=[0.1]",
                                  "diagnostics.sample_interval=1e-6", "outlet.control_time=0",
                                  "diagnostics.momentum_sections=[0.1, 0.7]", "diagnostics.momentum_sections=[-0.39, 0.7]",
                                  "diagnostics.momentum_sections=[-0.1, 2.0]"}) {
        const std::string key = bad.substr(0, bad.find('='));
        try {
            buildScene(loadCaseTable(path, {bad, "outlet.type=\"level\"", "outlet.target_depth=0.11",
                                            "outlet.sink_length=0.1"}));
            ADD_FAILURE() << bad << " was accepted";
        } catch (const CaseError& e) {
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        }
    }
}

// The top-level dimension: 2 by default; a 3D case in this 2D build is
// refused for its dimension, before its vectors' lengths.
TEST(CaseFile, DimensionIsCheckedFirst) {
    EXPECT_EQ(errorOf(kTank, {"dimension=2"}), "");
    const std::string three = errorOf(kTank, {"dimension=3", "gravity=[0.0, 0.0, -9.81]"});
    EXPECT_NE(three.find("dimension"), std::string::npos) << three;
    EXPECT_NE(three.find("emps_cli3d"), std::string::npos) << three;
    EXPECT_NE(errorOf(kTank, {"dimension=1"}).find("must be 2 or 3"), std::string::npos);
    // The extent in y is a 3D key: in a 2D case it is refused by name, not ignored.
    EXPECT_NE(errorOf(kTank, {"tank.depth=0.1"}).find("only a 3D case"), std::string::npos);
    try {
        buildScene(loadCaseTable(std::string(EMPS_SOURCE_DIR) + "/cases/drop_jet.toml", {"channel.width=0.1"}));
        ADD_FAILURE() << "channel.width was accepted in 2D";
    } catch (const CaseError& e) {
        EXPECT_NE(std::string(e.what()).find("only a 3D case"), std::string::npos) << e.what();
    }
}

TEST(CaseFile, LoadOptionsAreCheckedByKey) {
    EXPECT_EQ(errorOf(kTank, {"numerics.density=\"continuity\"", "numerics.wall_pressure=\"extrapolated\""}), "");
    EXPECT_NE(errorOf(kTank, {"numerics.density=\"summed\""}).find("numerics.density"), std::string::npos);
    EXPECT_NE(errorOf(kTank, {"numerics.density_diffusion=0.1"}).find("only with numerics.density"), std::string::npos);
    EXPECT_NE(errorOf(kTank, {"numerics.wall_pressure=\"fixed\""}).find("numerics.wall_pressure"), std::string::npos);
    EXPECT_EQ(errorOf(kTank, {"numerics.gradient=\"renormalized\""}), "");
    EXPECT_NE(errorOf(kTank, {"numerics.gradient=\"corrected\""}).find("numerics.gradient"), std::string::npos);
    EXPECT_EQ(errorOf(kTank, {"numerics.gradient_weight=\"wendland\""}), "");
    EXPECT_NE(errorOf(kTank, {"numerics.gradient_weight=\"cubic\""}).find("numerics.gradient_weight"), std::string::npos);
    EXPECT_NE(errorOf(kTank, {"numerics.density=\"continuity\"", "numerics.density_diffusion=5"}).find("diffusion limit"),
              std::string::npos);
    const Scene s = buildScene(parseCaseText(kTank));
    EXPECT_FALSE(s.fluid.loads.any());  // the paper's scheme unless asked
    EXPECT_EQ(s.fluid.loads.gradientWeight, GradientWeight::paper);
}

// An ensemble member's perturbation moves every fluid particle by exactly
// jitter * d, the same way for the same seed and another way for another.
TEST(CaseFile, PerturbationMovesFluidByJitterAndSeed) {
    const double d = 0.02, jitter = 1e-6;
    auto scene = [&](int seed) {
        toml::table t = parseCaseText(kTank);
        applyOverride(t, "perturbation.jitter=1e-6");
        applyOverride(t, "perturbation.seed=" + std::to_string(seed));
        return buildScene(t);
    };
    const Scene plain = buildScene(parseCaseText(kTank)), one = scene(1), again = scene(1), two = scene(2);
    ASSERT_EQ(plain.particles.size(), one.particles.size());
    for (std::size_t i = 0; i < plain.particles.size(); ++i) {
        const double moved = (one.particles.pos[i] - plain.particles.pos[i]).norm();
        if (isFluid(plain.particles.kind[i])) EXPECT_NEAR(moved, jitter * d, 1e-15);
        else EXPECT_EQ(moved, 0.0);
        EXPECT_EQ(one.particles.pos[i], again.particles.pos[i]);
    }
    std::size_t f = 0;
    while (!isFluid(plain.particles.kind[f])) ++f;
    EXPECT_NE(one.particles.pos[f], two.particles.pos[f]);
    EXPECT_NE(errorOf(kTank, {"perturbation.jitter=0.1"}).find("perturbation.jitter"), std::string::npos);
    EXPECT_NE(errorOf(kTank, {"perturbation.seed=-1"}).find("perturbation.seed"), std::string::npos);
}

// [[block_layers]]: the shipped armour layer holds at least 30 blocks of
// whole-spacing sizes within its range, each resting on the bed or on the
// row below, none overlapping, the same for a seed and not for another.
TEST(CaseFile, BlockLayersRestWithoutOverlapAndFollowTheirSeed) {
    const std::string path = std::string(EMPS_SOURCE_DIR) + "/cases/armour_layer.toml";
    auto blocks = [&](const std::vector<std::string>& o) { return buildScene(loadCaseTable(path, o)).rigid->blocks; };
    const auto a = blocks({}), again = blocks({}), other = blocks({"block_layers.0.seed=2"});
    ASSERT_GE(a.size(), 30u);
    const double d = 0.005;
    bool differs = other.size() != a.size();
    for (std::size_t b = 0; b < a.size(); ++b) {
        const double w = a[b].size[0], h = a[b].size[kUp];
        EXPECT_NEAR(std::remainder(w, d), 0.0, 1e-12);
        EXPECT_GE(w, 0.015 - 1e-12);
        EXPECT_LE(w, 0.030 + 1e-12);
        EXPECT_DOUBLE_EQ(h, w);  // height_ratio 1
        EXPECT_NEAR(a[b].center[kUp] - 0.5 * h, 0.0, 1e-12);  // on the flat bed
        EXPECT_EQ(a[b].center, again[b].center);
        if (b < other.size() && other[b].size != a[b].size) differs = true;
        if (b > 0) {
            EXPECT_GE(a[b].center[0] - 0.5 * w, a[b - 1].center[0] + 0.5 * a[b - 1].size[0] + 0.005 - 1e-12);
        }
    }
    EXPECT_TRUE(differs);
    // Two rows: the second rests on the first.
    const auto two = blocks({"block_layers.0.rows=2", "block_layers.0.x_end=0.3"});
    const auto top = std::max_element(two.begin(), two.end(), [](const auto& p, const auto& q) { return p.center[kUp] < q.center[kUp]; });
    EXPECT_GT(top->center[kUp] - 0.5 * top->size[kUp], 0.01);
    for (const std::string bad : {"block_layers.0.size_min=0.005", "block_layers.0.x_end=0.0", "block_layers.0.rows=3",
                                  "block_layers.0.size_max=0.01", "block_layers.0.y_start=0.0"})
        try {
            blocks({bad});
            ADD_FAILURE() << bad << " was accepted";
        } catch (const CaseError& e) {
            EXPECT_NE(std::string(e.what()).find("block_layers.0."), std::string::npos) << e.what();
        }
}

namespace {
// The error a shipped case gives with the overrides, and how long it took (s).
std::pair<std::string, double> shippedError(const std::string& file, const std::vector<std::string>& overrides) {
    const auto start = std::chrono::steady_clock::now();
    std::string what;
    try {
        buildScene(loadCaseTable(std::string(EMPS_SOURCE_DIR) + "/cases/" + file, overrides));
    } catch (const CaseError& e) {
        what = e.what();
    }
    return {what, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}
}  // namespace

// A length typed in the wrong unit or a spacing far too fine is refused
// before the particles are made, naming the key (issue 19: these two
// lengths once kept the builder busy for minutes); a step 10^4 too large is
// refused for the acoustic limit, not for the output interval it exceeds.
TEST(CaseFile, TooLargeOrTooCoarseCasesNameTheirRootCause) {
    struct Bad {
        const char* file;
        std::vector<std::string> overrides;
        const char* key;   // the root cause named
        const char* rule;  // and why
    };
    const Bad bad[] = {{"drop_jet_level.toml", {"channel.downstream_length=1300000.0"}, "channel.downstream_length", "too large"},
                       {"block_dislodgement.toml", {"channel.bed_drop=2300.0"}, "channel.bed_drop", "too large"},
                       {"drop_jet.toml", {"particles.spacing=5e-6", "time.dt=1e-7"}, "particles.spacing", "too large"},
                       {"drop_jet.toml", {"limits.max_particles=1e3"}, "particles.spacing", "too large"},
                       {"drop_jet.toml", {"time.dt=0.5"}, "time.dt", "acoustic"}};
    for (const auto& b : bad) {
        const auto [what, seconds] = shippedError(b.file, b.overrides);
        EXPECT_NE(what.find(std::string("'") + b.key + "'"), std::string::npos) << what;
        EXPECT_NE(what.find(b.rule), std::string::npos) << what;
        EXPECT_LT(seconds, 2.0) << what;
    }
}

// The single-block channel's keys: the subcritical buffer reads the depth it
// follows over the upstream bed, its keys belong to the subcritical mode
// only, and the carried density's relaxation to the continuity density.
TEST(CaseFile, CriticalBlockChannelKeysAreChecked) {
    const std::string path = std::string(EMPS_SOURCE_DIR) + "/cases/critical_block.toml";
    auto error = [&](const std::vector<std::string>& o) {
        try {
            buildScene(loadCaseTable(path, o));
        } catch (const CaseError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(error({}), "");
    EXPECT_EQ(error({"inflow.follow_distance=0.2"}), "");
    EXPECT_NE(error({"inflow.follow_distance=0.3"}).find("inflow.follow_distance"), std::string::npos);
    EXPECT_NE(error({"inflow.follow_distance=-0.1"}).find("inflow.follow_distance"), std::string::npos);
    EXPECT_NE(error({"inflow.mode=\"supercritical\"", "inflow.follow_distance=0.1"}).find("only with inflow.mode"),
              std::string::npos);
    // The carried density's relaxation: with that density only, and slow against a step.
    EXPECT_NE(error({"numerics.density_relaxation=1e-4"}).find("at least 10 time steps"), std::string::npos);
    EXPECT_NE(error({"numerics.density=\"summation\""}).find("numerics.density_relaxation"), std::string::npos);
    EXPECT_EQ(error({"numerics.density_relaxation=0"}), "");
}

// Regression tests of the fluid-only mode: small, fast versions of the shipped
// cases; their scalar time series are compared with references stored in
// tests/regression/reference/. To regenerate them after an intended change:
//   EMPS_REGENERATE_REFERENCES=1 ./emps test -L regression
// and review the diff of the reference files like any other change.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>

#include "fluid/parallel.hpp"
#include "support.hpp"

using namespace emps;

namespace {
struct Regression {
    std::string name;                    // reference file stem
    std::string caseFile;
    std::vector<std::string> overrides;  // what makes the case small
    double endTime;
};

std::string referencePath(const std::string& name) {
    return std::string(EMPS_SOURCE_DIR) + "/tests/regression/reference/" + name + ".json";
}

// Series equal within rtol of the series' largest magnitude at every sample.
// Why 1%: the references were made by this build; another compiler or CPU may
// contract or reorder floating-point operations differently, and the flows
// amplify such round-off over a few thousand steps (the dam-break tip is
// chaotic). A change of the scheme (a coefficient, an operator, the step
// order) moves these series by far more than 1%.
constexpr double kRtol = 0.01;

void compareOrRegenerate(const Regression& c, const RunResult& r) {
    ASSERT_EQ(r.status, "ok");
    const std::string path = referencePath(c.name);
    if (std::getenv("EMPS_REGENERATE_REFERENCES")) {
        nlohmann::json j;
        j["case"] = c.caseFile;
        j["overrides"] = c.overrides;
        j["end_time"] = c.endTime;
        j["series"] = r.series;
        std::ofstream(path) << j.dump(1) << "\n";
        GTEST_SKIP() << "reference written to " << path;
    }
    std::ifstream in(path);
    ASSERT_TRUE(in) << "no reference " << path << " (EMPS_REGENERATE_REFERENCES=1 makes it)";
    const auto ref = nlohmann::json::parse(in)["series"].get<std::map<std::string, Series>>();
    for (const auto& [name, want] : ref) {
        ASSERT_TRUE(r.series.count(name)) << "series " << name << " missing";
        const Series& got = r.series.at(name);
        ASSERT_EQ(got.size(), want.size()) << name;
        double scale = 0;
        for (const auto& p : want) scale = std::max(scale, std::abs(p[1]));
        for (std::size_t k = 0; k < want.size(); ++k)
            EXPECT_NEAR(got[k][1], want[k][1], kRtol * scale) << name << " at t = " << want[k][0];
    }
}

RunResult run(const Regression& c) { return cases_test::runCase(c.caseFile, c.overrides, c.endTime); }
}  // namespace

TEST(Regression, HydrostaticCoarse) {
    const Regression c{"hydrostatic_coarse", "hydrostatic.toml",
                       {"particles.spacing=0.02", "time.dt=4e-4", "time.output_interval=0.02"}, 0.6};
    compareOrRegenerate(c, run(c));
}

TEST(Regression, DamBreakCoarse) {
    const Regression c{"dam_break_coarse", "dam_break.toml",
                       {"particles.spacing=0.005", "time.dt=1e-4", "time.output_interval=0.01"}, 0.2};
    compareOrRegenerate(c, run(c));
}

// The drop jet at d = 10 mm for 10 s (diagnostics over the last 6 s) against
// a stored ensemble of the same case (tests/regression/reference/
// drop_jet_coarse_ensemble.json, made by the command it records). The flow is
// turbulent: a change of summation order alone moves its results as far as
// another member's, so series compared at 1% failed on every such change.
// Each result must lie within the members' mean +- 3 std (ddof 1), with a
// floor of 1% of the mean where the members nearly agree (the imposed
// inflow): a change of physics moves a result out, round-off does not
// (docs/validation.md: 10 round-off variants pass, the inflow at +5% fails).
// With a 2 s window the roller's region split in one variant of 14 and its
// centre left the band: the window is 6 s.
TEST(Regression, DropJetCoarseWithinReferenceEnsemble) {
    const RunResult r = cases_test::runCase("drop_jet.toml", {"particles.spacing=0.01", "time.dt=2e-4",
                                                              "diagnostics.average_window=6"}, 10.0);
    ASSERT_EQ(r.status, "ok");
    std::ifstream in(referencePath("drop_jet_coarse_ensemble"));
    ASSERT_TRUE(in) << "no reference ensemble (README, Tests)";
    const auto ref = nlohmann::json::parse(in);
    for (const char* key : {"discharge_in", "discharge_out", "tailwater_depth", "step_face_force", "bottom_jet_velocity",
                            "surface_roller_velocity", "roller_x", "roller_z", "roller_circulation", "corner_eddy_x",
                            "corner_eddy_z", "corner_eddy_circulation"}) {
        const auto& e = ref.at(key);
        ASSERT_EQ(e.at("missing").get<int>(), 0) << key << ": the reference lacks members";
        ASSERT_TRUE(r.summary.at(key).is_number()) << key << " is missing from the run";
        const double mean = e.at("mean"), tol = std::max(3.0 * e.at("std").get<double>(), 0.01 * std::abs(mean));
        EXPECT_NEAR(r.summary.at(key).get<double>(), mean, tol) << key << " left the reference ensemble";
    }
    // The paper's flow, already at this resolution: the inflow delivers its q
    // within 2% (issue 3), the outflow matches it within 3% once the start-up
    // wave has passed (4 s), and the jet runs along the bed: the mean
    // streamwise velocity of the lowest 2 cm over x = 0.1-0.5 m is more than a
    // quarter of v_in = 0.8 m/s (near zero or negative without a bottom jet).
    const double qIn = r.summary["discharge_in"], qOut = r.summary["discharge_out"], q = r.summary["discharge_in_target"];
    EXPECT_NEAR(qIn / q, 1.0, 0.02);
    EXPECT_NEAR(qOut / qIn, 1.0, 0.03);
    EXPECT_GT(r.summary["bottom_jet_velocity"].get<double>(), 0.2);
}

// The tailwater-level outlet at d = 10 mm: asked for 10.92 cm, it must hold
// it within 3 mm (issue 3) after 8 s (four integral times of the controller).
TEST(Regression, DropJetLevelOutletCoarse) {
    const RunResult r = cases_test::runCase(
        "drop_jet_level.toml", {"particles.spacing=0.01", "time.dt=2e-4", "diagnostics.average_window=2"}, 8.0);
    ASSERT_EQ(r.status, "ok");
    EXPECT_NEAR(r.summary["tailwater_depth"].get<double>(), r.summary["target_depth"].get<double>(), 0.003);
    EXPECT_NEAR(r.summary["discharge_out"].get<double>() / r.summary["discharge_in"].get<double>(), 1.0, 0.03);
}

namespace {
// The summary without what the clock and the thread count decide.
nlohmann::json results(const RunResult& r) {
    nlohmann::json j = cases_test::physics(r.summary);
    j.erase("threads");
    return j;
}
}  // namespace

// Deterministic results: the same case twice, and at 1 and 2 threads, gives
// the same series to the last bit (rows are built and summed in a fixed
// order; a block's load is summed over its particles serially, in particle
// order). This is what lets ./emps test run one test per core at one thread
// each, and ./emps sweep, ensemble and critical run one case per core: the
// results are those of a run on every core.
TEST(Regression, DeterministicAcrossRunsAndThreadCounts) {
    const Regression dam{"", "dam_break.toml", {"particles.spacing=0.005", "time.dt=1e-4", "time.output_interval=0.01"}, 0.1};
    // A free block in Bullet (load options, smooth gradient weight, and here the collision
    // model) and the step face's load metric of the drop jet.
    const Regression block{"", "floating_block.toml", {"time.output_interval=0.01", "stability.collision=true"}, 0.2};
    const Regression jet{"", "drop_jet.toml", {"time.output_interval=0.01"}, 0.1};
    const int saved = threadCount();
    for (const Regression& c : {dam, block, jet}) {
        omp_set_num_threads(1);
        const RunResult one = run(c);
        omp_set_num_threads(2);
        const RunResult two = run(c), again = run(c);
        EXPECT_EQ(one.status, "ok") << c.caseFile;
        EXPECT_EQ(two.series, again.series) << c.caseFile;
        EXPECT_EQ(one.series, two.series) << c.caseFile;
        const nlohmann::json diff = nlohmann::json::diff(results(one), results(two));
        EXPECT_TRUE(diff.empty()) << c.caseFile << ": " << diff.dump();
    }
    omp_set_num_threads(saved);
}

// The optimisations change no result beyond round-off (issue 5): the neighbour
// skin (one search per step at r^n instead of two at r^n and r*, with rows
// holding pairs up to 1.1 r_e), skipping dry wall rows, and the cell sort
// (the cell size follows the search radius, so the summation order differs).
// The plain scheme: skin 0 (rows for the density searched again at r* with
// radius r_e exactly) and a row for every wall particle. Round-off is all that
// differs, but the flows amplify it: the dam-break front within the
// regression tests' 1% (measured: 0.45%); the still tank's instantaneous
// pressures follow the start-up sloshing, whose phase the round-off moves by
// percents, so its time averages are compared: bed load within 0.5% (measured
// 0.29%), surface within d/20 (measured 7 um). A change of the scheme (a
// missed pair, a wrong weight) moves these by far more.
TEST(Regression, OptimisedSchemeAgreesWithPlain) {
    const std::vector<std::string> plain = {"numerics.neighbour_skin=0", "numerics.skip_dry_walls=false"};
    auto with = [](std::vector<std::string> a, const std::vector<std::string>& b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    };
    const std::vector<std::string> dam = {"particles.spacing=0.01", "time.dt=2e-4"};
    const RunResult fast = cases_test::runCase("dam_break.toml", dam), ref = cases_test::runCase("dam_break.toml", with(dam, plain));
    ASSERT_EQ(fast.status, "ok");
    ASSERT_EQ(ref.status, "ok");
    const Series &got = fast.series.at("front"), &want = ref.series.at("front");
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t k = 0; k < want.size(); ++k)
        EXPECT_NEAR(got[k][1], want[k][1], kRtol * want.back()[1]) << "front at t = " << want[k][0];
    const std::vector<std::string> tank = {"particles.spacing=0.02", "time.dt=4e-4"};
    const RunResult a = cases_test::runCase("hydrostatic.toml", tank), b = cases_test::runCase("hydrostatic.toml", with(tank, plain));
    ASSERT_EQ(a.status, "ok");
    ASSERT_EQ(b.status, "ok");
    EXPECT_NEAR(a.summary["bottom_pressure"].get<double>() / b.summary["bottom_pressure"].get<double>(), 1.0, 0.005);
    EXPECT_NEAR(a.summary["water_level"].get<double>(), b.summary["water_level"].get<double>(), 0.02 / 20);
}

// Regression tests of the fluid-only mode: small, fast versions of the shipped
// cases; their scalar time series are compared with references stored in
// tests/regression/reference/. To regenerate them after an intended change:
//   EMPS_REGENERATE_REFERENCES=1 ./emps test -L regression
// and review the diff of the reference files like any other change.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>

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

void compareOrRegenerate(const Regression& c) {
    const RunResult r = cases_test::runCase(c.caseFile, c.overrides, c.endTime);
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
}  // namespace

TEST(Regression, HydrostaticCoarse) {
    compareOrRegenerate({"hydrostatic_coarse", "hydrostatic.toml",
                         {"particles.spacing=0.02", "time.dt=4e-4", "time.output_interval=0.02"}, 0.6});
}

TEST(Regression, DamBreakCoarse) {
    compareOrRegenerate({"dam_break_coarse", "dam_break.toml",
                         {"particles.spacing=0.005", "time.dt=1e-4", "time.output_interval=0.01"}, 0.2});
}

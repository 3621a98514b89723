// The dam break in 3D (cases/3d/dam_break.toml, run as 3d:...): a column
// across a narrow tank with side walls makes the flow of the 2D case, so its
// front is the 2D front of the same resolution, whose discrepancy with
// Martin & Moyce (1952) is the 2D code's own (docs/validation.md).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include "support.hpp"

using namespace emps;

namespace {
// The front Z = x/a at dimensionless time T = t sqrt(2 g / a) of a summary.
double frontAt(const nlohmann::json& summary, double T) {
    const double a = summary["column_width"];
    return cases_test::interpolate(summary["front"].get<Series>(), T / std::sqrt(2 * 9.81 / a)) / a;
}

// The 2D case at the 3D case's spacing and step, run by the 2D solver.
nlohmann::json twoDimensionalSummary() {
    const auto dir = std::filesystem::temp_directory_path() / "emps_dam_break_2d_for_3d";
    std::filesystem::remove_all(dir);
    const std::string cmd = std::string(EMPS_CLI) + " run " + cases_test::casePath("dam_break.toml") +
                            " --set particles.spacing=0.005 --set time.dt=1e-4 --end-time 0.22 --quiet --out " +
                            dir.string() + " > /dev/null";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("the 2D run failed: " + cmd);
    return nlohmann::json::parse(std::ifstream(dir / "summary.json"));
}
}  // namespace

// Halfway across the tank the flow of a column across it is that of the 2D
// case: the front within 5% of the 2D front at a/20 for T <= 3 (5%: one
// particle spacing of a/20 is 5% of a, the bound of the 2D resolution test).
// Measured (session 15): within 0.5% up to T = 1.4, then up to 3.6% ahead
// (T = 2.6), the farthest of ten particles across the tank against the one
// of a 2D row; both 14-19% ahead of the data for 0.8 < T < 1.5.
TEST(DamBreak3D, FrontFollowsThe2DFront) {
    const RunResult r = cases_test::runCase("3d/dam_break.toml");
    ASSERT_EQ(r.status, "ok");
    const nlohmann::json two = twoDimensionalSummary();
    for (const auto& [T, Z] : cases_test::referenceData("martin_moyce_1952_n2.csv")) {
        if (T > 3.0) continue;
        const double z3 = frontAt(r.summary, T), z2 = frontAt(two, T);
        EXPECT_NEAR(z3, z2, 0.05 * z2) << "T = " << T;
        std::printf("T = %.3f: Martin & Moyce %.3f, 2D %.3f (%+.1f%%), 3D %.3f (%+.1f%%)\n", T, Z, z2,
                    100 * (z2 / Z - 1), z3, 100 * (z3 / Z - 1));
    }
}

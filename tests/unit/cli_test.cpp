// The command line on bad input (issue 6): each class of bad input gives its
// message and exit code 2, never a crash and never a silent run.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <sys/wait.h>

#include "tank_case.hpp"

namespace {

struct Outcome {
    int code;       // exit code, or -signal when killed by one
    std::string text;
};

// One folder per test: the suite runs tests side by side (./emps test).
std::filesystem::path testDir() {
    return std::filesystem::temp_directory_path() / "emps_cli_test" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

Outcome cli(const std::string& args) {
    std::filesystem::create_directories(testDir());
    const auto log = testDir() / "log.txt";
    const std::string cmd = std::string(EMPS_CLI) + " " + args + " > " + log.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    return {WIFSIGNALED(status) ? -WTERMSIG(status) : WEXITSTATUS(status), text.str()};
}

// Writes the tank case with `from` replaced by `to` and checks it.
Outcome checkEdited(const std::string& from, const std::string& to, const std::string& extra = "") {
    std::string text = kTank;
    if (!from.empty()) text.replace(text.find(from), from.size(), to);
    const auto path = testDir() / "case.toml";
    std::filesystem::create_directories(testDir());
    std::ofstream(path) << text << extra;
    return cli("check " + path.string());
}

void expectRefused(const Outcome& o, const std::string& message) {
    EXPECT_EQ(o.code, 2) << o.text;
    EXPECT_NE(o.text.find(message), std::string::npos) << "expected '" << message << "' in: " << o.text;
}
}  // namespace

TEST(CommandLine, GoodCaseChecksAndRuns) {
    EXPECT_EQ(checkEdited("", "").code, 0);
    const auto path = (testDir() / "case.toml").string();
    const Outcome r = cli("run " + path + " --out " + (testDir() / "out").string() + " --quiet");
    EXPECT_EQ(r.code, 0) << r.text;
    EXPECT_TRUE(std::filesystem::exists(testDir() / "out" / "summary.json"));
}

// A 3D case given to emps_cli runs in emps_cli3d, its neighbour: the same
// command for either dimension; the 3D solver's own refusals come back.
TEST(CommandLine, ThreeDimensionalCaseIsHandedToThe3DSolver) {
    const Outcome ok = cli("check " + std::string(EMPS_SOURCE_DIR) + "/cases/3d/hydrostatic.toml");
    EXPECT_EQ(ok.code, 0) << ok.text;
    EXPECT_NE(ok.text.find("fluid 6750"), std::string::npos) << ok.text;  // 30 x 15 x 15 layers
    expectRefused(checkEdited("gravity = [0.0, -9.81]", "dimension = 3\ngravity = [0.0, 0.0, -9.81]"), "tank.depth");
}

TEST(CommandLine, EachClassOfBadInputIsRefusedWithItsMessage) {
    expectRefused(cli("check /nonexistent/case.toml"), "/nonexistent/case.toml");
    expectRefused(checkEdited("end = 0.1", "end = = 0.1"), "line 9");
    expectRefused(checkEdited("density = 1000.0", "densty = 1000.0"), "densty");
    expectRefused(checkEdited("spacing = 0.02", "spacing = -0.02"), "particles.spacing");
    expectRefused(checkEdited("influence_ratio = 2.1", "influence_ratio = 1.2"), "[1.5, 4]");
    expectRefused(checkEdited("dt = 2.0e-4", "dt = 1.0e-3"), "acoustic CFL");
    expectRefused(checkEdited("viscosity = 1.0e-6", "viscosity = 1.0"), "viscous limit");
    expectRefused(checkEdited("sound_speed = 15.0", "sound_speed = 4.0"), "Mach");  // u_max = sqrt(2 g 0.1) = 1.4 m/s
    expectRefused(checkEdited("depth = 0.1", "depth = -0.1"), "water.depth");
    expectRefused(checkEdited("depth = 0.1", "depth = 0.3"), "tank");
    const std::string block = "[[blocks]]\ncenter = [0.1, 0.03]\nsize = [0.04, 0.04]\ndensity = 2300.0\nfriction = 0.6\n";
    expectRefused(checkEdited("", "", block + block), "overlap");
    expectRefused(checkEdited("", "", "[[blocks]]\ncenter = [0.1, 0.01]\nsize = [0.04, 0.04]\ndensity = 2300.0\nfriction = 0.6\n"),
                  "overlap");
    checkEdited("", "");  // the good case again
    expectRefused(cli("check " + (testDir() / "case.toml").string() + " --set time.dt=abc"), "time.dt");
    expectRefused(cli("check " + (testDir() / "case.toml").string() + " --set time.dtt=1e-4"), "time.dtt");
    std::filesystem::remove_all(testDir() / "empty");
    expectRefused(cli("run " + (testDir() / "case.toml").string() + " --resume --out " + (testDir() / "empty").string()),
                  "no checkpoint");
}

// Command-line conventions: --version names the build, usage errors exit 2
// like bad input, and messages go to stderr (stdout carries only results).
TEST(CommandLine, VersionUsageErrorsAndStreams) {
    const Outcome v = cli("--version");
    EXPECT_EQ(v.code, 0);
    EXPECT_EQ(v.text.rfind("emps ", 0), 0u) << v.text;
    EXPECT_NE(v.text.find("commit"), std::string::npos) << v.text;
    EXPECT_EQ(cli("run --no-such-option x.toml").code, 2);
    EXPECT_EQ(cli("").code, 2);
    EXPECT_EQ(cli("--help").code, 0);
    const std::string out = (testDir() / "stdout.txt").string();
    const int status = std::system((std::string(EMPS_CLI) + " check /nonexistent/case.toml > " + out + " 2>/dev/null").c_str());
    EXPECT_EQ(WEXITSTATUS(status), 2);
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), "") << "an error went to stdout";
}

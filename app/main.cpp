// Command line of the E-MPS tool; the ./emps wrapper builds and calls it.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include "app/run.hpp"
#include "app/version.hpp"
#include "cases/case_file.hpp"

namespace {
// The command line built for the other number of space dimensions, beside
// this one, if the case asks for that dimension: a 3D case given to the 2D
// binary runs in the 3D one with the same arguments. Without it the scene's
// own check refuses the case by its dimension key.
std::filesystem::path otherDimension(const toml::table& c) {
    const auto dim = c["dimension"].value<std::int64_t>().value_or(2);
    if (dim == emps::kDim || (dim != 2 && dim != 3)) return {};
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    auto other = self.parent_path() / EMPS_OTHER_CLI;
    return std::filesystem::exists(other) ? other : std::filesystem::path{};
}
}  // namespace

int main(int argc, char** argv) {
    // Messages and progress go to stderr: stdout carries only what a command
    // prints as its result (check's parameters, --version).
    spdlog::set_default_logger(spdlog::stderr_color_mt("emps"));
    CLI::App app{"E-MPS particle solver for river hydraulics"};
    app.set_version_flag("--version", fmt::format("emps {} (commit {})", emps::version(), emps::commit()));
    app.require_subcommand(1);

    std::string casePath, outDir;
    std::vector<std::string> overrides;
    std::optional<double> endTime;
    bool resume = false, quiet = false, verbose = false, foregroundOutput = false;

    auto* run = app.add_subcommand("run", "run a case");
    run->add_option("case", casePath, "case file (TOML)")->required();
    run->add_option("--out", outDir, "output folder (default out/<case name>)");
    run->add_option("--set", overrides, "override a case entry: dotted.key=value (repeatable)");
    run->add_option("--end-time", endTime, "simulated time to stop at, s (overrides time.end)");
    run->add_flag("--resume", resume, "continue from the latest checkpoint in --out");
    run->add_flag("--quiet", quiet, "no progress line");
    run->add_flag("--verbose", verbose, "also a line per frame and per checkpoint");
    run->add_flag("--foreground-output", foregroundOutput,
                  "write frames and checkpoints on the stepping thread (to measure what that costs)");

    auto* check = app.add_subcommand("check", "validate a case and print resolved and derived values");
    check->add_option("case", casePath, "case file (TOML)")->required();
    check->add_option("--set", overrides, "override a case entry: dotted.key=value (repeatable)");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // Help and version exit 0; every usage error exits 2, as bad input does (README).
        const int shown = app.exit(e);
        return shown == 0 ? 0 : 2;
    }
    try {
        const toml::table table = emps::loadCaseTable(casePath, overrides);
        if (const auto other = otherDimension(table); !other.empty()) {
            execv(other.c_str(), argv);
            throw std::runtime_error(fmt::format("cannot start {}: {}", other.string(), std::strerror(errno)));
        }
        emps::Scene scene = emps::buildScene(table);
        if (check->parsed()) {
            std::cout << emps::describe(scene);
            return 0;
        }
        if (endTime && !(*endTime > 0)) throw emps::CaseError("--end-time must be > 0");
        emps::RunOptions opt;
        opt.outDir = outDir.empty() ? "out/" + scene.name : outDir;
        opt.endTime = endTime;
        opt.progress = !quiet;
        opt.resume = resume;
        opt.backgroundOutput = !foregroundOutput;
        if (verbose) spdlog::set_level(spdlog::level::debug);
        spdlog::info("{}: {} particles ({} fluid), output in {}", scene.name, scene.particles.size(),
                     scene.particles.count(emps::Kind::Fluid), opt.outDir);
        if (const std::string w = emps::underResolvedBlocks(scene); !w.empty()) spdlog::warn("{}", w);
        const auto res = emps::runScene(scene, opt);
        std::cout << opt.outDir << "\n";  // the run's result: where its output is (./emps plots it)
        spdlog::info("{}: {} steps in {:.1f} s, {:.3g} particle-steps/s, status: {}", scene.name,
                     res.summary["steps"].get<long>(), res.summary["wall_seconds"].get<double>(),
                     res.summary["particle_steps_per_second"].get<double>(), res.status);
        if (res.summary.value("inflow_depth_at_bound", false))
            spdlog::warn("{}: the subcritical inflow's depth ended at its bound ({:.4g} m; half or twice inflow.depth): "
                         "the water at inflow.follow_distance is not the flow the buffer feeds",
                         scene.name, res.summary["inflow_depth"].get<double>());
        return res.status == "ok" ? 0 : 3;
    } catch (const emps::CaseError& e) {
        spdlog::error("{}", e.what());
        return 2;
    } catch (const std::exception& e) {
        spdlog::error("{}", e.what());
        return 1;
    }
}

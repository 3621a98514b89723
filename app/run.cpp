#include "app/run.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <spdlog/spdlog.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "app/output.hpp"

namespace emps {

namespace {
std::atomic<int> gSignal{0};
extern "C" void onSignal(int sig) { gSignal = sig; }

// Installs the handlers for the duration of a run and restores the old ones.
struct SignalGuard {
    using Handler = void (*)(int);
    Handler oldInt, oldTerm;
    SignalGuard() : oldInt(std::signal(SIGINT, onSignal)), oldTerm(std::signal(SIGTERM, onSignal)) { gSignal = 0; }
    ~SignalGuard() {
        std::signal(SIGINT, oldInt);
        std::signal(SIGTERM, oldTerm);
    }
};

void writeJson(const std::string& path, const nlohmann::json& j) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        out << j.dump(2) << "\n";
    }
    std::filesystem::rename(tmp, path);
}
}  // namespace

RunResult runScene(Scene& scene, const RunOptions& opt) {
    using Clock = std::chrono::steady_clock;
    const double endTime = opt.endTime.value_or(scene.endTime);
    Solver solver(scene.fluid, scene.particles, scene.domain);
    Metrics metrics(scene);
    std::unique_ptr<FrameWriter> writer;
    if (!opt.outDir.empty() && opt.frames) writer = std::make_unique<FrameWriter>(opt.outDir, scene.resolved);
    SignalGuard guard;
    RunResult res;

    const double dt = scene.fluid.dt;
    const long totalSteps = static_cast<long>(std::llround(endTime / dt));
    const long outputEvery = std::max(1L, static_cast<long>(std::llround(scene.outputInterval / dt)));
    auto output = [&] {
        metrics.atOutput(solver);
        if (writer) writer->write(solver.particles(), solver.time(), solver.steps());
    };
    output();

    const auto start = Clock::now();
    auto lastReport = start;
    double particleSteps = 0.0;
    while (solver.steps() < totalSteps) {
        solver.step();
        particleSteps += static_cast<double>(solver.particles().size());
        metrics.afterStep(solver);
        if (auto fault = solver.check()) {
            res.status = fmt::format("blow-up at step {} (t = {:.6g} s): {}", solver.steps(), solver.time(), fault->cause);
            spdlog::error("{}", res.status);
            output();
            break;
        }
        if (gSignal) {
            res.status = fmt::format("interrupted by signal {} at step {} (t = {:.6g} s)", gSignal.load(), solver.steps(), solver.time());
            spdlog::warn("{}", res.status);
            output();
            break;
        }
        if (solver.steps() % outputEvery == 0) output();
        const auto now = Clock::now();
        if (opt.progress && now - lastReport > std::chrono::seconds(2)) {
            lastReport = now;
            const double wall = std::chrono::duration<double>(now - start).count();
            const double rate = solver.steps() / wall;
            spdlog::info("t = {:.4f} / {:.4f} s | step {} | {:.3g} particle-steps/s | ETA {:.0f} s", solver.time(), endTime,
                         solver.steps(), particleSteps / wall, (totalSteps - solver.steps()) / rate);
        }
    }
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    auto& j = res.summary;
    j["case"] = scene.name;
    j["scene"] = scene.type;
    j["status"] = res.status;
    j["steps"] = solver.steps();
    j["particles"] = solver.particles().size();
    j["fluid_particles"] = solver.particles().count(Kind::Fluid);
    j["simulated_time"] = solver.time();
    j["wall_seconds"] = wall;
    j["particle_steps_per_second"] = wall > 0 ? particleSteps / wall : 0.0;
    j["neighbour_rebuilds"] = solver.neighbourRebuilds();
#ifdef _OPENMP
    j["threads"] = omp_get_max_threads();
#endif
    metrics.finish(j);
    res.series = metrics.series();
    j["series"] = res.series;
    if (!opt.outDir.empty()) {
        std::filesystem::create_directories(opt.outDir);
        writeJson(opt.outDir + "/summary.json", j);
    }
    return res;
}

}  // namespace emps

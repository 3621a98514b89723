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
#include "fluid/open_channel.hpp"

namespace emps {

namespace {
std::atomic<int> gSignal{0};

OpenChannelSpec openChannelSpec(const Scene& s) {
    const Channel& c = s.channel;
    OpenChannelSpec o;
    o.inletX = -c.upstreamLength;
    o.inletBed = c.stepHeight;
    o.depth = c.inflowDepth;
    o.velocity = c.inflowVelocity;
    o.bufferLayers = c.bufferLayers;
    o.outletX = c.downstreamLength;
    if (c.outlet == "level") {
        o.targetDepth = c.targetDepth;
        o.sinkX0 = c.downstreamLength - c.sillLength;
        o.sinkX1 = c.downstreamLength;
        o.stationX = c.tailwaterStation;
    }
    return o;
}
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
    std::unique_ptr<OpenChannel> channel;
    Particles initial = scene.particles;
    if (scene.type == "drop_jet") {
        channel = std::make_unique<OpenChannel>(openChannelSpec(scene), scene.fluid.spacing);
        channel->initialise(initial);
    }
    Solver solver(scene.fluid, std::move(initial), scene.domain);
    Metrics metrics(scene, endTime);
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
        solver.setBoundaryForces(metrics.samples(solver.steps() + 1));
        solver.step();
        particleSteps += static_cast<double>(solver.particles().size());
        if (channel) channel->afterStep(solver.particles(), dt);
        metrics.afterStep(solver, channel.get());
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
        if (metrics.done()) {
            spdlog::info("steady at t = {:.3f} s and averaged over the window: stopping early", solver.time());
            if (solver.steps() % outputEvery != 0) output();
            break;
        }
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
    if (channel) {
        j["inflow_particles_added"] = channel->added();
        j["outflow_particles_removed"] = channel->removed();
        if (scene.channel.outlet == "level") j["outlet_crest"] = channel->crest();
    }
    metrics.finish(j, writer.get());
    res.series = metrics.series();
    j["series"] = res.series;
    if (!opt.outDir.empty()) {
        std::filesystem::create_directories(opt.outDir);
        writeJson(opt.outDir + "/summary.json", j);
    }
    return res;
}

}  // namespace emps

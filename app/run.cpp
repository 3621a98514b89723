#include "app/run.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <spdlog/spdlog.h>

#include "app/checkpoint.hpp"
#include "app/output.hpp"
#include "cases/case_file.hpp"
#include "coupling/blocks.hpp"
#include "fluid/open_channel.hpp"
#include "fluid/parallel.hpp"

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
        o.stationBed = c.bedDrop > 0 && c.tailwaterStation > c.apronLength ? -c.bedDrop : 0.0;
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

// Per block: where it started and ended, how far it went, when it first moved,
// whether it was dislodged; the time series go into run.h5 under /blocks/N/.
nlohmann::json blockSummary(const Scene& scene, const BlockCoupling& bc, FrameWriter* writer) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t b = 0; b < bc.count(); ++b) {
        const auto& h = bc.history()[b];
        const auto& spec = bc.specs()[b];
        double maxDisp = 0, maxRot = 0;
        nlohmann::json firstMotion = nullptr;
        std::vector<double> rows;
        for (const auto& s : h) {
            const double disp = (s.center - spec.center).norm(), rot = std::abs(s.angle - spec.angle);
            maxDisp = std::max(maxDisp, disp);
            maxRot = std::max(maxRot, rot);
            if (firstMotion.is_null() && disp > scene.motionThreshold) firstMotion = s.t;
            rows.insert(rows.end(), {s.t, s.center[0], s.center[kUp], s.angle, s.velocity[0], s.velocity[kUp],
                                     s.angularVelocity, s.force[0], s.force[kUp], s.torque, s.contact ? 1.0 : 0.0});
        }
        const auto& last = h.back();
        const double size = spec.size.minCoeff();
        list.push_back({{"id", b},
                        {"initial", {spec.center[0], spec.center[kUp], spec.angle}},
                        {"final", {last.center[0], last.center[kUp], last.angle}},
                        {"max_displacement", maxDisp},
                        {"max_rotation", maxRot},
                        {"first_motion_time", firstMotion},
                        {"dislodged", maxDisp > scene.dislodgedFraction * size || maxRot > scene.dislodgedAngle},
                        {"mass", spec.density * spec.size.prod()},
                        {"final_fluid_force", {last.force[0], last.force[kUp]}}});
        if (writer)
            writer->writeArray(fmt::format("blocks/{}/series", b), rows, h.size(), 11);
    }
    return list;
}

// The case as it decides the numbers: time.end may change on a resume.
std::string caseFingerprint(const Scene& s) {
    toml::table t = s.resolved;
    if (auto* time = t["time"].as_table()) time->erase("end");
    std::ostringstream text;
    text << t;
    return text.str();
}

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
    std::unique_ptr<BlockCoupling> blocks;
    if (!scene.blocks.empty()) {
        std::vector<Box> fixed;
        for (const auto& sh : scene.geometry.solids) fixed.push_back(sh.box);
        blocks = std::make_unique<BlockCoupling>(scene.blocks, fixed, scene.fluid.spacing, scene.fluid.gravity,
                                                 scene.rigidSubsteps, scene.rigidMargin);
        blocks->addParticles(initial);
        blocks->setUplift(scene.rigidUplift, scene.fluid.density, scene.fluid.influenceRatio * scene.fluid.spacing);
        blocks->setReleaseTime(scene.rigidRelease);
    }
    std::optional<Checkpoint> resumed;
    if (opt.resume) {
        resumed = readCheckpoint(opt.outDir);
        if (resumed->state.at("case").get<std::string>() != caseFingerprint(scene))
            throw CaseError("--resume: the case differs from the one " + checkpointPath(opt.outDir) +
                            " was written with (only time.end may change)");
        const std::size_t room = initial.capacity();
        initial = std::move(resumed->particles);
        initial.reserve(room);
    }
    Solver solver(scene.fluid, std::move(initial), scene.domain);
    Metrics metrics(scene, endTime);
    std::unique_ptr<FrameWriter> writer;
    if (resumed) {
        const auto& st = resumed->state;
        solver.setClock(resumed->time, resumed->steps, st.at("rebuilds").get<long>(), st.value("compactions", 0L));
        solver.resumePairs({resumed->searchPositions, resumed->searchNeeds});
        if (channel) {
            const auto& c = st.at("channel");
            channel->restore({c.at("shift"), c.at("crest"), c.at("station_depth"), c.at("added"), c.at("removed")});
        }
        if (blocks) blocks->restore(blocksFromJson(st.at("blocks")));
        metrics.restore(st.at("metrics"));
        if (opt.frames) writer = std::make_unique<FrameWriter>(opt.outDir, FrameLog{st.at("frame_times"), st.at("frame_counts")});
        if (st.at("threads").get<int>() != threadCount())
            spdlog::warn("resuming with {} threads, checkpoint written with {}: with blocks or force metrics the sums "
                         "are added in another order, so the result is no longer bit-identical", threadCount(),
                         st.at("threads").get<int>());
        spdlog::info("resumed from {} at t = {:.6g} s (step {})", checkpointPath(opt.outDir), solver.time(), solver.steps());
    } else if (!opt.outDir.empty() && opt.frames) {
        writer = std::make_unique<FrameWriter>(opt.outDir, scene.resolved);
    }
    auto checkpoint = [&] {
        if (opt.outDir.empty()) return;
        Solver::SearchState search = solver.searchState();
        Checkpoint c{solver.particles(), solver.time(), solver.steps(), {}, std::move(search.positions),
                     std::move(search.needs)};
        auto& st = c.state;
        st["case"] = caseFingerprint(scene);
        st["rebuilds"] = solver.neighbourRebuilds();
        st["compactions"] = solver.pairCompactions();
        st["threads"] = threadCount();
        if (channel) {
            const auto s = channel->state();
            st["channel"] = {{"shift", s.shift}, {"crest", s.crest}, {"station_depth", s.stationDepth},
                             {"added", s.added}, {"removed", s.removed}};
        }
        if (blocks) st["blocks"] = blocksToJson(blocks->state());
        st["metrics"] = metrics.state();
        st["frame_times"] = writer ? writer->log().times : std::vector<double>{};
        st["frame_counts"] = writer ? writer->log().counts : std::vector<std::size_t>{};
        writeCheckpoint(opt.outDir, c);
    };
    SignalGuard guard;
    RunResult res;

    const double dt = scene.fluid.dt;
    const long totalSteps = static_cast<long>(std::llround(endTime / dt));
    const long outputEvery = std::max(1L, static_cast<long>(std::llround(scene.outputInterval / dt)));
    const long checkpointEvery = std::max(1L, static_cast<long>(std::llround(scene.checkpointInterval / dt)));
    auto output = [&] {
        metrics.atOutput(solver);
        if (blocks) blocks->record(solver.time());
        if (writer) writer->write(solver.particles(), solver.time(), solver.steps());
    };
    if (!resumed) output();

    const auto start = Clock::now();
    auto lastReport = start;
    double particleSteps = 0.0;
    while (solver.steps() < totalSteps) {
        // Blocks need the fluid's load every step; metrics only on their sampling steps.
        solver.setBoundaryForces(blocks || metrics.samples(solver.steps() + 1));
        solver.step();
        particleSteps += static_cast<double>(solver.particles().size());
        if (blocks) blocks->afterStep(solver.editParticles(), solver.boundaryForce(), dt, solver.time());
        if (channel) channel->afterStep(solver.editParticles(), dt);
        metrics.afterStep(solver, channel.get());
        // A blow-up or a signal ends the run with a last frame and a status that
        // says why. A blown-up state is no place to continue from: the last good
        // checkpoint stays. On a signal the checkpoint comes before the extra
        // frame, so a resumed run drops that frame and writes the scheduled ones.
        if (auto fault = solver.check()) {
            res.status = fmt::format("blow-up at step {} (t = {:.6g} s): {}", solver.steps(), solver.time(), fault->cause);
            spdlog::error("{}", res.status);
            output();
            break;
        }
        const bool scheduled = solver.steps() % outputEvery == 0;
        if (scheduled) output();
        if (solver.steps() % checkpointEvery == 0 || gSignal) checkpoint();
        if (gSignal) {
            res.status = fmt::format("interrupted by signal {} at step {} (t = {:.6g} s); continue with --resume",
                                     gSignal.load(), solver.steps(), solver.time());
            spdlog::error("{}", res.status);
            if (!scheduled) output();
            break;
        }
        if (metrics.done()) {
            spdlog::info("steady at t = {:.3f} s and averaged over the window: stopping early", solver.time());
            if (!scheduled) output();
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
    // The end of a run is a checkpoint too: --resume with a later --end-time extends it.
    if (res.status == "ok" && solver.steps() % checkpointEvery != 0) checkpoint();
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
    j["pair_list_compactions"] = solver.pairCompactions();
    j["threads"] = threadCount();
    if (channel) {
        j["inflow_particles_added"] = channel->added();
        j["outflow_particles_removed"] = channel->removed();
        if (scene.channel.outlet == "level") j["outlet_crest"] = channel->crest();
    }
    metrics.finish(j, writer.get());
    if (blocks) j["blocks"] = blockSummary(scene, *blocks, writer.get());
    res.series = metrics.series();
    if (blocks)
        for (std::size_t b = 0; b < blocks->count(); ++b)
            for (const auto& h : blocks->history()[b]) {
                res.series[fmt::format("block{}_x", b)].push_back({h.t, h.center[0]});
                res.series[fmt::format("block{}_z", b)].push_back({h.t, h.center[kUp]});
                res.series[fmt::format("block{}_angle", b)].push_back({h.t, h.angle});
                res.series[fmt::format("block{}_fz", b)].push_back({h.t, h.force[kUp]});
            }
    j["series"] = res.series;
    if (!opt.outDir.empty()) {
        std::filesystem::create_directories(opt.outDir);
        writeJson(opt.outDir + "/summary.json", j);
    }
    return res;
}

}  // namespace emps

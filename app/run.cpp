#include "app/run.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <fmt/chrono.h>
#include <cstdio>
#include <filesystem>
#include <fmt/os.h>
#include <fstream>
#include <memory>
#include <sstream>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include "app/checkpoint.hpp"
#include "app/io_queue.hpp"
#include "app/output.hpp"
#include "app/version.hpp"
#include "cases/case_file.hpp"
#include "diagnostics/probes.hpp"
#include "fluid/parallel.hpp"
#include "sim/simulation.hpp"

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

// The checkpoint in outDir, refused when it was written for another case.
std::optional<Checkpoint> readResume(const Scene& scene, const RunOptions& opt) {
    if (!opt.resume) return std::nullopt;
    Checkpoint c = readCheckpoint(opt.outDir);
    if (c.run.at("case").get<std::string>() != caseFingerprint(scene))
        throw CaseError("--resume: the case differs from the one " + checkpointPath(opt.outDir) +
                        " was written with (only time.end may change)");
    return c;
}

// Which build made a run, with how many threads, started when (UTC): the
// same in summary.json and as root attributes of run.h5.
std::vector<std::pair<std::string, std::string>> provenance() {
    return {{"emps_version", version()},
            {"emps_commit", commit()},
            {"emps_build_type", buildType()},
            {"emps_compiler", compiler()},
            {"threads", std::to_string(threadCount())},
            {"start_time", fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::time(nullptr)))}};
}

// run.h5: a new one, or the resumed run's continued after its checkpoint's frames.
std::unique_ptr<FrameWriter> openFrames(const Scene& scene, const RunOptions& opt, const nlohmann::json* resumed,
                                        const std::vector<std::pair<std::string, std::string>>& origin) {
    if (!opt.frames || opt.outDir.empty()) return nullptr;
    if (resumed) return std::make_unique<FrameWriter>(opt.outDir, FrameLog{resumed->at("frame_times"), resumed->at("frame_counts")});
    return std::make_unique<FrameWriter>(opt.outDir, scene.resolved, origin);
}

// What a checkpoint holds beside the simulation's state.
nlohmann::json runKeys(const Scene& scene, const FrameWriter* writer) {
    return {{"case", caseFingerprint(scene)}, {"threads", threadCount()},
            {"frame_times", writer ? writer->log().times : std::vector<double>{}},
            {"frame_counts", writer ? writer->log().counts : std::vector<std::size_t>{}}};
}

// The progress line: simulated time, throughput and ETA, every 2 s of wall
// time on a terminal, every 60 s into a log (which a line every 2 s floods).
class Progress {
public:
    Progress(bool on, double endTime, long totalSteps) : on_(on), endTime_(endTime), totalSteps_(totalSteps) {}
    double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
    void report(const Simulation& sim, double particleSteps) {
        const auto now = Clock::now();
        if (!on_ || now - last_ <= every_) return;
        last_ = now;
        const double wall = seconds(), rate = sim.steps() / wall;
        spdlog::info("t = {:.4f} / {:.4f} s | step {} | {:.3g} particle-steps/s | ETA {:.0f} s", sim.time(), endTime_,
                     sim.steps(), particleSteps / wall, (totalSteps_ - sim.steps()) / rate);
    }

private:
    using Clock = std::chrono::steady_clock;
    bool on_;
    double endTime_;
    long totalSteps_;
    Clock::time_point start_ = Clock::now(), last_ = start_;
    std::chrono::seconds every_{isatty(fileno(stderr)) ? 2 : 60};
};

// probes.csv: one row per probe sample; value is the pressure (Pa), the
// level (m), u (m/s) or Fx (N/m), w the vertical component (velocity and
// block force only); in 3D v, the component across, as a last column (2D
// readers find theirs where they were).
void writeProbesCsv(const std::string& path, const Probes& probes) {
    const std::string tmp = path + ".tmp";
    {
        auto out = fmt::output_file(tmp);
        out.print("probe,quantity,t,value,w{}\n", kDim == 3 ? ",v" : "");
        auto component = [](const std::vector<double>& c, std::size_t i, const char* before = "") {
            return c.empty() ? std::string(before) : fmt::format("{}{:.9g}", before, c[i]);
        };
        for (std::size_t k = 0; k < probes.specs().size(); ++k) {
            const auto& s = probes.specs()[k];
            const auto& v = probes.series()[k];
            for (std::size_t i = 0; i < v.t.size(); ++i)
                out.print("{},{},{:.9g},{:.9g},{}{}\n", s.name, probeQuantityName(s.quantity), v.t[i], v.value[i],
                          component(v.w, i), kDim == 3 ? component(v.v, i, ",") : std::string());
        }
    }
    std::filesystem::rename(tmp, path);
}

// summary.json: the run's own keys, then the simulation's results.
// Where the wall time of a run went (s): the steps (with their checks), the
// frames and the records of the diagnostics, the checkpoints.
struct WallTimes {
    double step = 0, output = 0, checkpoint = 0;
};

// Adds the wall time of f() to `to`.
template <class F>
void timed(double& to, F&& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    to += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void finishRun(const Scene& scene, const Simulation& sim, RunResult& res, double wall, const WallTimes& times,
               double particleSteps, FrameWriter* writer, const RunOptions& opt,
               const std::vector<std::pair<std::string, std::string>>& origin) {
    auto& j = res.summary;
    j["case"] = scene.name;
    j["scene"] = scene.type;
    for (const auto& [name, value] : origin)
        if (name != "threads") j[name] = value;
    j["status"] = res.status;
    j["wall_seconds"] = wall;
    j["particle_steps_per_second"] = wall > 0 ? particleSteps / wall : 0.0;
    j["step_seconds"] = times.step;
    j["output_seconds"] = times.output;
    j["checkpoint_seconds"] = times.checkpoint;
    j["threads"] = threadCount();
    std::vector<NamedArray> arrays;
    sim.finish(j, res.series, arrays);
    if (writer) {
        for (const auto& a : arrays) writer->writeArray(a);
        std::vector<Vec> sizes;
        if (scene.rigid)
            for (const auto& b : scene.rigid->blocks) sizes.push_back(b.size);
        writer->writeViews(arrays, sizes);
    }
    j["series"] = res.series;
    if (opt.outDir.empty()) return;
    std::filesystem::create_directories(opt.outDir);
    writeJson(opt.outDir + "/summary.json", j);
    if (sim.probes()) writeProbesCsv(opt.outDir + "/probes.csv", *sim.probes());
}
}  // namespace

RunResult runScene(Scene& scene, const RunOptions& opt) {
    const double endTime = opt.endTime.value_or(scene.endTime);
    std::optional<Checkpoint> resumed = readResume(scene, opt);
    Simulation sim(scene, endTime, resumed ? std::optional<SimState>(std::move(resumed->sim)) : std::nullopt);
    scene.particles = {};
    const auto origin = provenance();
    std::unique_ptr<FrameWriter> writer = openFrames(scene, opt, resumed ? &resumed->run : nullptr, origin);
    if (resumed) spdlog::info("resumed from {} at t = {:.6g} s (step {})", checkpointPath(opt.outDir), sim.time(), sim.steps());
    // Declared after the writer: destroyed (drained) before it.
    IoQueue io(opt.backgroundOutput);
    WallTimes times;
    // The state and the particles are copied for the writer thread; the frame
    // log that a checkpoint stores is read there, after the frames before it.
    auto checkpoint = [&] {
        timed(times.checkpoint, [&] {
            if (opt.outDir.empty()) return;
            spdlog::debug("checkpoint at t = {:.6g} s (step {})", sim.time(), sim.steps());
            auto state = std::make_shared<SimState>(sim.state());
            io.submit([&, state] { writeCheckpoint(opt.outDir, {std::move(*state), runKeys(scene, writer.get())}); });
        });
    };
    auto output = [&] {
        timed(times.output, [&] {
            sim.record();
            if (!writer) return;
            spdlog::debug("frame at t = {:.6g} s (step {}): {} particles, {} pair searches so far", sim.time(),
                          sim.steps(), sim.particles().size(), sim.solver().neighbourRebuilds());
            auto frame = std::make_shared<Particles>(sim.particles());
            io.submit([w = writer.get(), frame, t = sim.time(), n = sim.steps()] { w->write(*frame, t, n); });
        });
    };
    SignalGuard guard;
    RunResult res;
    const double dt = scene.fluid.dt;
    const long totalSteps = static_cast<long>(std::llround(endTime / dt));
    const long outputEvery = stepsPer(scene.outputInterval, dt);
    const long checkpointEvery = stepsPer(scene.checkpointInterval, dt);
    if (!resumed) output();
    Progress progress(opt.progress, endTime, totalSteps);
    double particleSteps = 0.0;
    while (sim.steps() < totalSteps) {
        std::optional<Fault> fault;
        timed(times.step, [&] {
            particleSteps += static_cast<double>(sim.step());
            fault = sim.check();
        });
        // A blow-up or a signal ends the run with a last frame and a status that
        // says why. A blown-up state is no place to continue from: the last good
        // checkpoint stays. On a signal the checkpoint comes before the extra
        // frame, so a resumed run drops that frame and writes the scheduled ones.
        if (fault) {
            res.status = fmt::format("blow-up at step {} (t = {:.6g} s): {}", sim.steps(), sim.time(), fault->cause);
            spdlog::error("{}", res.status);
            output();
            break;
        }
        const bool scheduled = sim.steps() % outputEvery == 0;
        if (scheduled) output();
        if (sim.steps() % checkpointEvery == 0 || gSignal) checkpoint();
        if (gSignal) {
            res.status = fmt::format("interrupted by signal {} at step {} (t = {:.6g} s); continue with --resume",
                                     gSignal.load(), sim.steps(), sim.time());
            spdlog::error("{}", res.status);
            if (!scheduled) output();
            break;
        }
        if (sim.done()) {
            spdlog::info("steady at t = {:.3f} s and averaged over the window: stopping early", sim.time());
            if (!scheduled) output();
            break;
        }
        progress.report(sim, particleSteps);
    }
    // The end of a run is a checkpoint too: --resume with a later --end-time extends it.
    if (res.status == "ok" && sim.steps() % checkpointEvery != 0) checkpoint();
    timed(times.output, [&] { io.drain(); });
    finishRun(scene, sim, res, progress.seconds(), times, particleSteps, writer.get(), opt, origin);
    return res;
}

}  // namespace emps

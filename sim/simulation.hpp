#pragma once
// One simulation of a scene: the solver and, where the scene has them, the
// open channel, the blocks, the diagnostics and the probes, advanced together. step()
// is the one place that states the coupled order; state() and the resuming
// constructor are all a checkpoint needs.
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cases/scene.hpp"
#include "diagnostics/metrics.hpp"
#include "sim/state.hpp"

namespace emps {

class BlockCoupling;
class OpenChannel;
class Probes;

class Simulation {
public:
    // From the scene's particles, or (resumed) from a state that state()
    // gave for the same scene. endTime: where the diagnostics' windows end.
    Simulation(const Scene& scene, double endTime, std::optional<SimState> resumed = std::nullopt);
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    // One coupled step; returns the number of particles the fluid step advanced.
    std::size_t step();
    // At output times: the diagnostics' series and the blocks' samples.
    void record();
    std::optional<Fault> check() const { return solver_->check(); }
    // The diagnostics have what they came for (the drop jet's early stop).
    bool done() const { return metrics_->done(); }
    SimState state() const;

    const Solver& solver() const { return *solver_; }
    const Particles& particles() const { return solver_->particles(); }
    const Probes* probes() const { return probes_.get(); }  // null without [[probes]]
    double time() const { return solver_->time(); }
    long steps() const { return solver_->steps(); }

    // The scene's results: summary keys, the series at output times, and the arrays for run.h5.
    void finish(nlohmann::json& summary, std::map<std::string, Series>& series, std::vector<NamedArray>& arrays) const;

private:
    const Scene& scene_;
    std::unique_ptr<OpenChannel> channel_;
    std::unique_ptr<BlockCoupling> blocks_;
    std::unique_ptr<Solver> solver_;
    std::unique_ptr<Metrics> metrics_;
    std::unique_ptr<Probes> probes_;
};

}  // namespace emps

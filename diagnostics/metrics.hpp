#pragma once
// What a run measures besides the particles: scene metrics for summary.json
// and scalar time series for the regression tests and plots. Which metrics
// a scene gets follows from its optional parts (still tank, column, channel).
#include <array>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cases/scene.hpp"
#include "fluid/solver.hpp"

namespace emps {

using Series = std::vector<std::array<double, 2>>;  // [t, value]

// An array that a diagnostic leaves for run.h5: rows x cols doubles at path.
struct NamedArray {
    std::string path;
    std::vector<double> data;
    std::size_t rows, cols;
    std::string columns = {}, units = {};  // comma-separated, one per column (units: one for all when alone)
};

class DropJetDiagnostics;
class OpenChannel;

class Metrics {
public:
    Metrics(const Scene& scene, double endTime);
    ~Metrics();
    // Whether step number `step` samples (and so needs the boundary forces).
    bool samples(long step) const;
    // Called after every step, between them the open channel's; both do work
    // only on sampling steps. afterFluidStep reads the loads on solids, whose
    // forces index the particles as the fluid step left them.
    void afterFluidStep(const Solver& s);
    void afterStep(const Solver& s, const OpenChannel* oc);
    // Called at every output time.
    void atOutput(const Solver& s);
    // Early stop: the scene's own criterion says the run has what it needs.
    bool done() const;
    void finish(nlohmann::json& summary, std::vector<NamedArray>& arrays) const;
    const std::map<std::string, Series>& series() const { return series_; }
    // Everything accumulated so far, for checkpoints.
    nlohmann::json state() const;
    void restore(const nlohmann::json& j);

private:
    bool overMiddleHalf(const Vec& x) const;
    double bottomProbe(const Solver& s) const;
    double bedLoad(const Solver& s) const;
    double endWallLoad(const Solver& s) const;
    double front(const Solver& s) const;
    void addProfile(const Solver& s);

    const Scene& scene_;
    double endTime_;
    static constexpr long kSampleEvery = 10;  // steps: the still tank changes slowly, and a sample costs a pass
    std::map<std::string, Series> series_;
    double probeSum_ = 0, loadSum_ = 0, lastLoad_ = 0, levelSum_ = 0, endWallSum_ = 0;
    std::vector<double> profileSum_, profileCount_;  // still tank: pressure per layer of height d
    long samples_ = 0;
    double time_ = 0;  // of the last step seen
    std::unique_ptr<DropJetDiagnostics> jet_;
};

double kineticEnergy(const Particles& p, double particleMass);

}  // namespace emps

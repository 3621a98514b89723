#pragma once
// What a run measures besides the particles: scene metrics for summary.json
// and scalar time series for the regression tests and plots.
#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cases/scene.hpp"
#include "fluid/solver.hpp"

namespace emps {

using Series = std::vector<std::array<double, 2>>;  // [t, value]

class Metrics {
public:
    explicit Metrics(const Scene& scene);
    // Called after every step; cheap unless this step is a sampling step.
    void afterStep(const Solver& s);
    // Called at every output time.
    void atOutput(const Solver& s);
    void finish(nlohmann::json& summary) const;
    const std::map<std::string, Series>& series() const { return series_; }

private:
    double bottomProbe(const Solver& s) const;
    double bedLoad(const Solver& s) const;
    double front(const Solver& s) const;

    const Scene& scene_;
    std::map<std::string, Series> series_;
    double probeSum_ = 0, loadSum_ = 0;
    long samples_ = 0;
};

double kineticEnergy(const Particles& p, double particleMass);

}  // namespace emps

#pragma once
// Gauges placed where a flume had them ([[probes]]): pressure, velocity or
// water level at a point, sampled every step or at a stated interval.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cases/scene.hpp"

namespace emps {

struct ProbeSeries {
    std::vector<double> t;
    std::vector<double> value;  // pressure (Pa) or level (m); u for velocity, Fx (N/m) for a block's force
    std::vector<double> w;      // velocity and block force only: the vertical component
    std::vector<double> v;      // the same in 3D: the component across (y)
};

class Probes {
public:
    // across: the water's extent in y (3D; 1 in 2D), over which a level probe's depth is spread.
    Probes(const std::vector<ProbeSpec>& specs, const Resolution& res, const FluidParams& fluid, double across = 1.0);
    // After a step: the probes whose interval has come round sample the
    // particles, or the blocks' fluid force of that step (N/m, one per block).
    void sample(const Particles& p, const std::vector<Vec>& blockForce, double t, long step);
    const std::vector<ProbeSpec>& specs() const { return specs_; }
    const std::vector<ProbeSeries>& series() const { return series_; }
    // summary.json's "probes": [{name, quantity, position, series: [[t, value], ...]}]
    // (velocity: [t, [u, w]]; block force: [t, [Fx, Fz]], plus "block"; in
    // 3D the position is [x, y, z] and the vectors [u, v, w] and [Fx, Fy, Fz]).
    nlohmann::json summary() const;
    nlohmann::json state() const;
    void restore(const nlohmann::json& j);

private:
    std::vector<ProbeSpec> specs_;
    std::vector<long> every_;  // steps between samples
    Resolution res_;
    double across_;
    double density_;
    Vec gravity_;
    std::vector<ProbeSeries> series_;
};

// The fluid pressure at point x: the kernel-weighted mean over the fluid
// within r_e, each particle's pressure carried to x hydrostatically,
// sum_j W_j (P_j - rho0 g . (r_j - x)) / sum_j W_j. At a point on a wall it
// is the pressure the water puts on the wall; with no fluid within r_e, 0.
double probePressure(const Particles& p, const Vec& x, double re, double rho0, const Vec& gravity);
// The kernel-weighted mean fluid velocity within r_e of x (zero without fluid).
Vec probeVelocity(const Particles& p, const Vec& x, double re);
// The water level at x (m): the bottom of the lowest water particle in a
// column 3 d wide plus the column's water volume over its width, so spray
// above the surface counts as the water it is, not as the surface.
double probeLevel(const Particles& p, double x, double d, double across = 1.0);

}  // namespace emps

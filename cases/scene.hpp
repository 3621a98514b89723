#pragma once
// A case file turned into a scene: parameters, geometry and particles.
#include <string>
#include <vector>
#include <toml++/toml.h>

#include "cases/geometry.hpp"
#include "fluid/solver.hpp"

namespace emps {

// Open-channel boundaries of the drop-jet scene (filled for scene = "drop_jet").
struct Channel {
    double upstreamLength = 0, downstreamLength = 0, stepHeight = 0, wallHeight = 0;
    double inflowDepth = 0, inflowVelocity = 0;
    int bufferLayers = 4;
    std::string outlet;        // "sill" or "level"
    double sillHeight = 0, sillLength = 0, sillX = 0;
    double targetDepth = 0;    // tailwater-level outlet, m
    double tailwaterStation = 0;
    double averageWindow = 5.0;     // s, diagnostics are averaged over the last window
    double gridCell = 0.01;         // m, cell of the mean velocity grid
    bool stopWhenSteady = false;    // early stop: steady, then one averaging window
    double steadyTolerance = 0.002; // m, largest change of the 1 s mean surface counted as steady
};

struct Scene {
    std::string name;
    std::string type;  // "hydrostatic", "dam_break", "drop_jet"
    FluidParams fluid;
    double endTime = 0, outputInterval = 0;
    Geometry geometry;
    Box domain;        // leaving it stops the run
    Particles particles;
    double velocityScale = 0;  // expected largest speed, m/s (for the Mach number)
    // Scene metrics' inputs.
    double tankWidth = 0, waterDepth = 0, columnWidth = 0;
    Channel channel;
    toml::table resolved;  // the case after overrides, echoed into the output
};

Scene buildScene(const toml::table& root);
// Human-readable resolved parameters and derived numbers (./emps check).
std::string describe(const Scene& s);

}  // namespace emps

#pragma once
// A case file turned into a scene: parameters, geometry and particles.
#include <string>
#include <vector>
#include <toml++/toml.h>

#include "cases/geometry.hpp"
#include "coupling/blocks.hpp"
#include "fluid/solver.hpp"

namespace emps {

// Open-channel boundaries of the drop-jet scene (filled for scene = "drop_jet").
struct Channel {
    double upstreamLength = 0, downstreamLength = 0, stepHeight = 0, wallHeight = 0;
    double apronLength = 0, bedDrop = 0;  // bed protection apron, and the lowered bed beyond it
    double inflowDepth = 0, inflowVelocity = 0;
    int bufferLayers = 4;
    std::string outlet;        // "sill" or "level"
    double sillHeight = 0, sillLength = 0, sillX = 0;
    double targetDepth = 0;    // tailwater-level outlet, m
    double tailwaterStation = 0;
    double averageWindow = 5.0;     // s, diagnostics are averaged over the last window
    double gridCell = 0.01;         // m, cell of the mean velocity grid
    bool stopWhenSteady = false;    // early stop: steady, then one averaging window
    double steadyTolerance = 0.003; // m, mean change of the 2 s mean surface counted as steady
    double eddyThreshold = 0.6366;  // |Gamma1| a local peak must exceed to be an eddy centre (2/pi)
};

struct Scene {
    std::string name;
    std::string type;  // "hydrostatic", "dam_break", "drop_jet"
    FluidParams fluid;
    double endTime = 0, outputInterval = 0;
    double checkpointInterval = 1.0;  // s of simulated time between checkpoints
    Geometry geometry;
    Box domain;        // leaving it stops the run
    Particles particles;
    double velocityScale = 0;  // expected largest speed, m/s (for the Mach number)
    // Scene metrics' inputs.
    double tankWidth = 0, waterDepth = 0, columnWidth = 0;
    Channel channel;
    std::vector<BlockSpec> blocks;  // [[blocks]]: rigid bodies (coupling/)
    int rigidSubsteps = 10;         // Bullet steps per fluid step
    double rigidMargin = 1e-3;      // Bullet collision margin, m
    bool rigidUplift = false;       // permeable bed: pore pressure under resting blocks
    double rigidRelease = 0;        // s: blocks held until then
    double motionThreshold = 1e-3;  // m: a block "moves" once displaced this far
    double dislodgedFraction = 0.5; // of its size: displaced this far, a block is dislodged
    double dislodgedAngle = 0.5236; // rad (30 degrees): or rotated this far
    toml::table resolved;  // the case after overrides, echoed into the output
};

Scene buildScene(const toml::table& root);
// Human-readable resolved parameters and derived numbers (./emps check).
std::string describe(const Scene& s);

}  // namespace emps

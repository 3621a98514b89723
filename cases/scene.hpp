#pragma once
// A case file turned into a scene: the common parameters, the geometry and
// particles, and the optional parts that only some scenes have. Code asks
// for a part (`if (scene.channel)`), never for the scene's type.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>
#include <toml++/toml.h>

#include "cases/geometry.hpp"
#include "coupling/blocks.hpp"
#include "fluid/resolution.hpp"
#include "fluid/solver.hpp"

namespace emps {

// Still water in a tank (hydrostatic scene): the bed load and level metrics.
struct StillTank {
    double width = 0, depth = 0;  // m (in 3D the extent in y is acrossWidth's)
};

// A water column released against the tank's left wall (dam break): the surge front.
struct Column {
    double width = 0;  // a, m
};

// Open-channel boundaries of the drop-jet scene.
struct Channel {
    double upstreamLength = 0, downstreamLength = 0, stepHeight = 0, wallHeight = 0;
    double apronLength = 0, bedDrop = 0;  // bed protection apron, and the lowered bed beyond it
    double inflowDepth = 0, inflowVelocity = 0;
    int bufferLayers = 4;
    bool subcriticalInflow = false;  // inflow.mode = "subcritical": discharge imposed, depth follows the water
    double followTime = 0.5;         // s, the subcritical buffer's relaxation time
    double followDistance = 0;       // m past the buffer's end where it reads the depth (default: the inflow depth)
    std::string outlet;        // "sill" or "level"
    double sillHeight = 0, sillLength = 0, sillX = 0;
    double targetDepth = 0;    // tailwater-level outlet, m
    double controlTime = 2.0;  // s, integral time of the level outlet's crest controller
    double tailwaterStation = 0;  // m, where the level outlet holds its depth and the diagnostics read the tailwater
};

// What the drop-jet diagnostics average and where ([diagnostics]; README).
struct JetDiagnostics {
    double averageWindow = 5.0;       // s, averaged over the last window (or the window after steadiness)
    double sampleInterval = 0.01;     // s between samples
    double gridCell = 0.01;           // m, cell of the mean velocity grid
    double profileBin = 0.01;         // m, bin width of the surface profile
    double regionX0 = -0.1, regionX1 = 0.8;  // m, judged for steadiness; eddies reported inside it
    bool stopWhenSteady = false;      // early stop: steady, then one averaging window
    double steadyBlock = 2.0;         // s, length of the mean surfaces compared for steadiness
    double steadyTolerance = 0.003;   // m, mean change between consecutive block means counted as steady
    double eddyThreshold = 0.6366;    // |Gamma1| a local peak must exceed to be an eddy centre (2/pi)
    double jetX0 = 0.1, jetX1 = 0.5, jetHeight = 0.02;  // m, the bottom jet's window: lowest cells over x0..x1
    double rollerX0 = 0.15, rollerX1 = 0.35;             // m, the surface roller's window: top cells over x0..x1
    double momentumX0 = -0.1, momentumX1 = 0;  // m, the momentum balance's sections (x1: the tailwater station)
};

// [[blocks]] and [rigid]: rigid blocks (coupling/), in any scene.
struct Rigid {
    std::vector<BlockSpec> blocks;
    int substeps = 10;               // Bullet steps per fluid step
    double margin = 1e-3;            // Bullet collision margin, m
    int solverIterations = 50;       // Bullet's constraint-solver iterations per Bullet step
    bool uplift = false;             // permeable bed: pore pressure under resting blocks
    double releaseTime = 0;          // s: blocks held until then
    double loadFilterTime = 0;       // s: Bullet's load low-passed over it (0: raw; coupling/blocks.hpp)
    bool surfaceLoad = false;        // rigid.load = "surface_pressure" (coupling/blocks.hpp)
    double motionThreshold = 1e-3;   // m: a block "moves" once displaced this far
    double dislodgedFraction = 0.5;  // of its size: displaced this far, a block is dislodged
    double dislodgedAngle = 0.5236;  // rad (30 degrees): or rotated this far
};

// A gauge ([[probes]]): diagnostics/probes.hpp says what each quantity reads.
struct ProbeSpec {
    enum Quantity { Pressure, Velocity, Level, BlockForce };
    std::string name;
    Vec position = Vec::Zero();  // m; a level probe uses only x, a block-force probe the block's centre
    Quantity quantity = Pressure;
    double interval = 0;  // s between samples; 0: every step
    std::size_t block = 0;  // block_force: which block (its index in summary.json's blocks)
};
const char* probeQuantityName(ProbeSpec::Quantity q);

struct Scene {
    std::string name;
    std::string type;  // the scene builder's name (scene registry), echoed in summary.json
    FluidParams fluid;
    Resolution res;
    double endTime = 0, outputInterval = 0;
    double checkpointInterval = 1.0;  // s of simulated time between checkpoints
    Geometry geometry;
    Box domain;        // leaving it stops the run
    Particles particles;
    double velocityScale = 0;  // expected largest speed, m/s (for the Mach number)
    std::optional<StillTank> stillTank;
    std::optional<Column> column;
    std::optional<Channel> channel;
    std::optional<JetDiagnostics> jetDiagnostics;
    std::optional<Rigid> rigid;  // present when the case has blocks
    std::vector<ProbeSpec> probes;
    toml::table resolved;  // the case after overrides, echoed into the output
};

Scene buildScene(const toml::table& root);
// The open space's extent across the flow (y), m: what the per-metre-of-width
// quantities of a 3D scene divide by; 1 in 2D, whose quantities are per metre.
inline double acrossWidth(const Scene& s) { return kDim == 3 ? s.geometry.open.hi[1] - s.geometry.open.lo[1] : 1.0; }
// Steps from one sample (frame, checkpoint, probe, diagnostic) to the next:
// the interval in steps of dt, at least one.
inline long stepsPer(double interval, double dt) { return std::max(1L, static_cast<long>(std::llround(interval / dt))); }
// Human-readable resolved parameters and derived numbers (./emps check).
std::string describe(const Scene& s);
// The blocks whose smallest side holds fewer than 8 particle spacings, as a
// warning ("" if none): the pressure such a block feels is off by up to tens
// of per cent (docs/validation.md, "A block needs about 8 spacings a side").
std::string underResolvedBlocks(const Scene& s);

}  // namespace emps

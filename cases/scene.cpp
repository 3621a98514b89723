#include "cases/scene.hpp"

#include <cmath>
#include <fmt/format.h>
#include <map>
#include <spdlog/spdlog.h>
#include <sstream>

#include "cases/builders.hpp"
#include "cases/random.hpp"

namespace emps {

namespace {
// Bounds that a case is refused beyond, before any step is taken, as
// measured in docs/stability.md. Acoustic Courant number c dt / d: explicit
// E-MPS carries pressure waves one neighbour shell per step at most; the
// collision model (not shifting) earns the larger step.
constexpr double kMaxAcousticCfl = 0.3;
constexpr double kMaxAcousticCflAided = 0.4;
constexpr double kMaxMach = 0.3;
// Viscous number nu dt / d^2: explicit diffusion with the MPS Laplacian is stable below ~1/(2 dim).
constexpr double kMaxViscousNumber = 1.0 / (2.0 * kDim);
// Lattice points a case may hold unless limits.max_particles says more:
// 2D runs of that size take days; it builds in about 1 s with 0.2 GB.
constexpr double kMaxParticles = 2e6;
// A block's load filter (rigid.load_filter_time): the flows here vary over 0.1 s and more.
constexpr double kMaxLoadFilterTime = 0.05;

// dimension = 2 (default) or 3, checked first: a case of the other dimension
// would otherwise be refused for the length of its first vector.
void readDimension(const CaseReader& in) {
    const long dim = in.integer("dimension", 2);
    if (dim != 2 && dim != 3) in.fail("dimension", fmt::format("must be 2 or 3 (got {})", dim));
    if (dim != kDim)
        in.fail("dimension", fmt::format("the case is {}D{}, but this is the {}D solver: {} runs it (emps_cli hands "
                                         "it over by itself)",
                                         dim, in.has("dimension") ? "" : " (no dimension key: 2 by default)", kDim,
                                         dim == 3 ? "emps_cli3d" : "emps_cli"));
}

// The scenes that have a 3D layout so far (issue 21): the tanks and the drop-jet channel.
void checkBuiltIn3D(const CaseReader& in, const Scene& s) {
    if constexpr (kDim == 3) {
        if (s.type != "hydrostatic" && s.type != "dam_break" && s.type != "drop_jet")
            in.fail("scene", fmt::format("'{}' has no 3D layout yet (3D scenes: hydrostatic, dam_break, drop_jet)", s.type));
    }
}

void readCommon(const CaseReader& in, Scene& s) {
    readDimension(in);
    s.name = in.text("name");
    s.type = in.text("scene");
    auto& f = s.fluid;
    f.spacing = in.positive("particles.spacing");
    f.influenceRatio = in.number("particles.influence_ratio");
    if (f.influenceRatio < 1.5 || f.influenceRatio > 4.0)
        in.fail("particles.influence_ratio", fmt::format("must lie in [1.5, 4] (got {})", f.influenceRatio));
    s.res = Resolution::of(f.spacing, f.influenceRatio);
    f.dt = in.positive("time.dt");
    s.endTime = in.positive("time.end");
    s.outputInterval = in.positive("time.output_interval");
    s.checkpointInterval = in.positive("time.checkpoint_interval", s.checkpointInterval);
    f.density = in.positive("fluid.density");
    f.viscosity = in.nonNegative("fluid.viscosity");
    f.soundSpeed = in.positive("fluid.sound_speed");
    f.gravity = in.vec("gravity");
    f.skin = in.nonNegative("numerics.neighbour_skin", f.skin);
    // A skin below the slowest particles' default is every particle's.
    f.minSkin = in.nonNegative("numerics.neighbour_min_skin", std::min(f.minSkin, f.skin));
    if (f.minSkin > f.skin)
        in.fail("numerics.neighbour_min_skin", fmt::format("the slowest particles' skin must not exceed "
                                                           "numerics.neighbour_skin ({:g}), the fastest's", f.skin));
    f.skinLead = in.positive("numerics.neighbour_skin_lead", f.skinLead);
    f.skipDryWalls = in.flag("numerics.skip_dry_walls", f.skipDryWalls);
    auto& l = f.loads;
    const std::string density = in.text("numerics.density", "summation");
    if (density != "summation" && density != "continuity")
        in.fail("numerics.density", fmt::format("must be \"summation\" (the paper's) or \"continuity\" (got \"{}\")", density));
    l.continuity = density == "continuity";
    if (!l.continuity && in.has("numerics.density_diffusion"))
        in.fail("numerics.density_diffusion", "applies only with numerics.density = \"continuity\"");
    l.diffusion = in.nonNegative("numerics.density_diffusion", l.diffusion);
    if (!l.continuity && in.has("numerics.density_relaxation"))
        in.fail("numerics.density_relaxation", "applies only with numerics.density = \"continuity\"");
    l.relaxation = in.nonNegative("numerics.density_relaxation", l.relaxation);
    if (l.relaxation > 0 && l.relaxation < 10 * f.dt)
        in.fail("numerics.density_relaxation", "must be 0 (off) or at least 10 time steps");
    const std::string walls = in.text("numerics.wall_pressure", "eos");
    if (walls != "eos" && walls != "extrapolated")
        in.fail("numerics.wall_pressure", fmt::format("must be \"eos\" (the paper's) or \"extrapolated\" (got \"{}\")", walls));
    l.extrapolatedWalls = walls == "extrapolated";
    const std::string gradient = in.text("numerics.gradient", "paper");
    if (gradient != "paper" && gradient != "renormalized")
        in.fail("numerics.gradient", fmt::format("must be \"paper\" or \"renormalized\" (got \"{}\")", gradient));
    l.renormalized = gradient == "renormalized";
    const std::string weight = in.text("numerics.gradient_weight", "paper");
    if (weight != "paper" && weight != "wendland")
        in.fail("numerics.gradient_weight",
                fmt::format("must be \"paper\" (eq. 5) or \"wendland\" (got \"{}\")", weight));
    l.gradientWeight = weight == "wendland" ? GradientWeight::wendland : GradientWeight::paper;
    auto& a = f.aids;
    a.collision = in.flag("stability.collision", a.collision);
    a.collisionDistance = in.positive("stability.collision_distance", a.collisionDistance);
    a.collisionRestitution = in.nonNegative("stability.collision_restitution", a.collisionRestitution);
    if (a.collisionDistance >= 1.0) in.fail("stability.collision_distance", "must be < 1 (a fraction of the spacing)");
    if (a.collisionRestitution > 1.0) in.fail("stability.collision_restitution", "must lie in [0, 1]");
    a.shifting = in.flag("stability.shifting", a.shifting);
    a.shiftingCoefficient = in.positive("stability.shifting_coefficient", a.shiftingCoefficient);
    a.surfaceThreshold = in.positive("stability.surface_threshold", a.surfaceThreshold);
}

bool aided(const FluidParams& f) { return f.aids.collision; }
double acousticLimit(const FluidParams& f) { return aided(f) ? kMaxAcousticCflAided : kMaxAcousticCfl; }

// The limits refuse a case before the run; the stress sweeps
// (docs/stability.md) turn them into warnings to find where the scheme fails.
auto limitRule(const CaseReader& in) {
    const bool enforce = in.flag("numerics.enforce_limits", true);
    return [&in, enforce](const std::string& key, const std::string& rule) {
        if (enforce) in.fail(key, rule);
        spdlog::warn("{} {} (numerics.enforce_limits = false)", key, rule);
    };
}

// The time step's limits, checked before anything that follows from the step
// (the intervals, the scene's own sampling): a step 10^4 too large is the
// cause to name, not the output interval it then exceeds.
void checkStepLimits(const CaseReader& in, const Scene& s) {
    const auto& f = s.fluid;
    const auto limit = limitRule(in);
    const double cfl = f.soundSpeed * f.dt / f.spacing;
    if (cfl > acousticLimit(f) + 1e-12)
        limit("time.dt", fmt::format("breaks the acoustic CFL condition: c dt / d = {:.3g} m/s x {:.3g} s / {:.3g} m = {:.3g} "
                                     "> {}{}", f.soundSpeed, f.dt, f.spacing, cfl, acousticLimit(f),
                                     aided(f) ? "" : fmt::format(" ({} with the collision model on)", kMaxAcousticCflAided)));
    const double vis = f.viscosity * f.dt / (f.spacing * f.spacing);
    if (vis > kMaxViscousNumber)
        limit("time.dt", fmt::format("breaks the viscous limit: nu dt / d^2 = {:.3g} > {:.3g}", vis, kMaxViscousNumber));
    // The density diffusion is explicit too: delta c r_e dt / d^2, like the viscous number.
    const double diffusion = f.loads.continuity ? f.loads.diffusion * f.soundSpeed * s.res.re * f.dt / (f.spacing * f.spacing) : 0.0;
    if (diffusion > kMaxViscousNumber)
        limit("numerics.density_diffusion", fmt::format("breaks the diffusion limit: delta c r_e dt / d^2 = {:.3g} > {:.3g}",
                                                        diffusion, kMaxViscousNumber));
    if (s.outputInterval < f.dt) in.fail("time.output_interval", "must be at least one time step");
    if (s.checkpointInterval < f.dt) in.fail("time.checkpoint_interval", "must be at least one time step");
}

// The limits that need the scene: its velocity scale.
void checkLimits(const CaseReader& in, const Scene& s) {
    const auto& f = s.fluid;
    const auto limit = limitRule(in);
    const double mach = s.velocityScale / f.soundSpeed;
    if (mach > kMaxMach)
        limit("fluid.sound_speed", fmt::format("gives a Mach number u_max / c = {:.3g} / {:.3g} = {:.2f} > {} "
                                               "(the paper's is 0.2)", s.velocityScale, f.soundSpeed, mach, kMaxMach));
}

// A block's orientation: `angle` (rad, counter-clockwise in the x-z plane)
// in 2D; `orientation`, a unit quaternion [w, x, y, z], in 3D.
Orientation readOrientation(const CaseReader& in, const std::string& k) {
#if EMPS_DIM == 3
    if (in.has(k + "angle")) in.fail(k + "angle", "is the 2D block's angle: a 3D block takes orientation = [w, x, y, z]");
    if (!in.has(k + "orientation")) return upright();
    const auto q = in.numbers(k + "orientation");
    if (q.size() != 4) in.fail(k + "orientation", fmt::format("must be a quaternion [w, x, y, z] (got {} numbers)", q.size()));
    const rigid::Quat o(q[0], q[1], q[2], q[3]);
    if (std::abs(o.norm() - 1.0) > 1e-6)
        in.fail(k + "orientation", fmt::format("must be a unit quaternion (|q| = {:.6g}; normalised: [{:.6g}, {:.6g}, {:.6g}, "
                                               "{:.6g}])", o.norm(), q[0] / o.norm(), q[1] / o.norm(), q[2] / o.norm(),
                                               q[3] / o.norm()));
    return o.normalized();
#else
    return in.number(k + "angle", 0.0);
#endif
}

// A block's half extents in the world (its rotated box's bounding box).
Vec halfBounds(const BlockSpec& b) {
#if EMPS_DIM == 3
    return 0.5 * (b.angle.toRotationMatrix().cwiseAbs() * b.size);
#else
    const double c = std::abs(std::cos(b.angle)), sn = std::abs(std::sin(b.angle));
    return planar(0.5 * (c * b.size[0] + sn * b.size[kUp]), 0.5 * (sn * b.size[0] + c * b.size[kUp]));
#endif
}

// [[blocks]] and [rigid]: rigid blocks in any scene. The [rigid] keys are
// read (and checked) also without blocks, so a case may keep them.
void readBlocks(const CaseReader& in, Scene& s) {
    Rigid r;
    const std::size_t n = in.arrayLength("blocks");
    for (std::size_t b = 0; b < n; ++b) {
        const std::string k = fmt::format("blocks.{}.", b);
        BlockSpec spec;
        spec.center = in.vec(k + "center");
        spec.size = in.vec(k + "size");
        if (!(spec.size.minCoeff() >= 2 * s.fluid.spacing))
            in.fail(k + "size", "each side must hold at least two particle spacings");
        spec.angle = readOrientation(in, k);
        spec.density = in.positive(k + "density");
        spec.friction = in.nonNegative(k + "friction");
        if (in.has(k + "tow_velocity")) spec.tow = in.vec(k + "tow_velocity");
        r.blocks.push_back(spec);
    }
    for (const BlockSpec& b : readBlockLayers(in, s)) r.blocks.push_back(b);
    // A generated block's fault is its layer's: the key names what to change.
    auto keyOf = [n](std::size_t b) { return b < n ? fmt::format("blocks.{}.center", b) : std::string("block_layers"); };
    r.substeps = static_cast<int>(in.integer("rigid.substeps", r.substeps));
    if (r.substeps < 1) in.fail("rigid.substeps", "must be >= 1");
    r.solverIterations = static_cast<int>(in.integer("rigid.solver_iterations", r.solverIterations));
    if (r.solverIterations < 1) in.fail("rigid.solver_iterations", "must be >= 1");
    r.margin = in.number("rigid.margin", r.margin);
    r.uplift = in.flag("rigid.uplift", r.uplift);
    r.releaseTime = in.nonNegative("rigid.release_time", r.releaseTime);
    r.loadFilterTime = in.nonNegative("rigid.load_filter_time", r.loadFilterTime);
    // The flow that moves a block varies over 0.1 s and more; a longer filter would smooth it away.
    if (r.loadFilterTime > kMaxLoadFilterTime)
        in.fail("rigid.load_filter_time", fmt::format("must be at most {} s: longer smooths the flow's own unsteadiness, "
                                                      "not only the water's sound", kMaxLoadFilterTime));
    const std::string load = in.text("rigid.load", "pair_forces");
    if (load != "pair_forces" && load != "surface_pressure")
        in.fail("rigid.load", fmt::format("must be \"pair_forces\" or \"surface_pressure\" (got \"{}\")", load));
    r.surfaceLoad = load == "surface_pressure";
    if (r.surfaceLoad && !s.fluid.loads.extrapolatedWalls)
        in.fail("rigid.load", "\"surface_pressure\" reads the blocks' pressure extrapolated from the water: "
                              "it needs numerics.wall_pressure = \"extrapolated\"");
    double smallest = 1e30;
    for (const auto& b : r.blocks) smallest = std::min(smallest, b.size.minCoeff());
    // Bullet's contact sits within the margin of the surface: 5% of a block is
    // already 1 mm on a 2 cm block.
    if (!(r.margin > 0) || (!r.blocks.empty() && r.margin > 0.05 * smallest))
        in.fail("rigid.margin", fmt::format("must be > 0 and at most 5% of the smallest block side ({:.3g} m)", 0.05 * smallest));
    r.motionThreshold = in.positive("rigid.motion_threshold", r.motionThreshold);
    r.dislodgedFraction = in.positive("rigid.dislodged_fraction", r.dislodgedFraction);
    r.dislodgedAngle = in.positive("rigid.dislodged_angle", r.dislodgedAngle);
    // Blocks may touch but not overlap each other or the solids (bounding boxes).
    auto bounds = [](const BlockSpec& b) {
        const Vec half = halfBounds(b);
        return Box{b.center - half, b.center + half};
    };
    auto overlap = [](const Box& a, const Box& b) {
        const double tol = 1e-9;
        return ((a.lo.array() < b.hi.array() - tol) && (b.lo.array() < a.hi.array() - tol)).all();
    };
    for (std::size_t b = 0; b < r.blocks.size(); ++b) {
        const Box bb = bounds(r.blocks[b]);
        for (const auto& sh : s.geometry.solids)
            if (overlap(bb, sh.box)) in.fail(keyOf(b), fmt::format("block {} overlaps the solid '{}'", b, sh.name));
        if (!s.geometry.open.contains(bb.lo) || !s.geometry.open.contains(bb.hi))
            in.fail(keyOf(b), fmt::format("block {} lies outside the open space", b));
        for (std::size_t o = 0; o < b; ++o)
            if (overlap(bb, bounds(r.blocks[o]))) in.fail(keyOf(b), fmt::format("block {} overlaps block {}", b, o));
    }
    if (!r.blocks.empty()) s.rigid = std::move(r);
}

// [[probes]]: gauges in any scene.
void readProbes(const CaseReader& in, Scene& s) {
    const Box e = extent(s.geometry);
    for (std::size_t k = 0; k < in.arrayLength("probes"); ++k) {
        const std::string key = fmt::format("probes.{}.", k);
        ProbeSpec p;
        p.name = in.text(key + "name");
        for (const auto& other : s.probes)
            if (other.name == p.name) in.fail(key + "name", fmt::format("'{}' names two probes", p.name));
        const std::string q = in.text(key + "quantity");
        if (q == "pressure") p.quantity = ProbeSpec::Pressure;
        else if (q == "velocity") p.quantity = ProbeSpec::Velocity;
        else if (q == "level") p.quantity = ProbeSpec::Level;
        else if (q == "block_force") p.quantity = ProbeSpec::BlockForce;
        else
            in.fail(key + "quantity",
                    fmt::format("must be \"pressure\", \"velocity\", \"level\" or \"block_force\" (got \"{}\")", q));
        if (p.quantity == ProbeSpec::BlockForce) {
            // A load cell on a block: it sits where the block is, so it takes no position.
            const std::size_t blocks = s.rigid ? s.rigid->blocks.size() : 0;
            const long b = in.integer(key + "block", 0);
            if (b < 0 || static_cast<std::size_t>(b) >= blocks)
                in.fail(key + "block", fmt::format("names block {} of the case's {}", b, blocks));
            if (in.has(key + "position")) in.fail(key + "position", "a block_force probe follows its block: give `block`, not a position");
            p.block = static_cast<std::size_t>(b);
            p.position = s.rigid->blocks[p.block].center;
        } else {
            p.position = in.vec(key + "position");
            if (!e.contains(p.position)) in.fail(key + "position", "lies outside the scene");
        }
        p.interval = in.nonNegative(key + "interval", 0.0);
        if (p.interval > 0 && p.interval < s.fluid.dt) in.fail(key + "interval", "must be 0 (every step) or at least one time step");
        s.probes.push_back(p);
    }
}

// [perturbation]: an ensemble member (./emps ensemble) starts with every
// fluid particle moved by a seeded random vector of length jitter * d, far
// below the scheme's error, so members differ only as round-off would make
// them. The direction by rejection sampling in the unit ball, from draws that
// are the same on every machine (random.hpp).
void perturb(Particles& p, double length, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    auto unit = [&rng] { return 2.0 * unitDraw(rng) - 1.0; };
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!isFluid(p.kind[i])) continue;
        Vec v;
        do {
            for (int a = 0; a < kDim; ++a) v[a] = unit();
        } while (v.norm() > 1.0 || v.norm() < 1e-3);
        p.pos[i] += length * v.normalized();
    }
}

// The scene registry: the one place that knows the scene kinds by name.
using SceneBuilder = void (*)(const CaseReader&, Scene&);
const std::map<std::string, SceneBuilder>& sceneBuilders() {
    static const std::map<std::string, SceneBuilder> builders = {
        {"hydrostatic", buildHydrostatic}, {"dam_break", buildDamBreak}, {"drop_jet", buildDropJet}};
    return builders;
}

// Everything of a scene but its particles.
Scene sceneWithoutParticles(const CaseReader& in) {
    Scene s;
    readCommon(in, s);
    checkStepLimits(in, s);
    const auto builder = sceneBuilders().find(s.type);
    if (builder == sceneBuilders().end()) {
        std::string known;
        for (const auto& [name, build] : sceneBuilders()) known += (known.empty() ? "" : ", ") + name;
        in.fail("scene", fmt::format("unknown scene '{}' ({})", s.type, known));
    }
    checkBuiltIn3D(in, s);
    builder->second(in, s);
    readBlocks(in, s);
    readProbes(in, s);
    checkLimits(in, s);  // before the particles are made: a refused case costs nothing
    return s;
}

// Calls f(path, node) for every number of the table, depth first.
template <class F>
void forEachNumber(const toml::node& node, const std::string& path, F&& f) {
    if (const auto* t = node.as_table()) {
        for (const auto& [k, v] : *t) forEachNumber(v, path.empty() ? std::string(k.str()) : path + "." + std::string(k.str()), f);
    } else if (const auto* a = node.as_array()) {
        for (std::size_t i = 0; i < a->size(); ++i) forEachNumber(*a->get(i), fmt::format("{}.{}", path, i), f);
    } else if (node.is_integer() || node.is_floating_point()) {
        f(path, node);
    }
}

// The key to name when a case is too large. A scene of ordinary shape (its
// extents, water included, within 100:1) is fine in every direction: the
// spacing is at fault.
// An elongated one has a length typed in the wrong unit: the number whose
// change by a power of ten (up to 10^6, down or up) shrinks the scene the
// most, each trial building the geometry only (a trial the checks refuse,
// a sill above its walls say, tells nothing).
std::string largestCause(const toml::table& root, const Scene& scene, double points) {
    Box e = extent(scene.geometry);
    for (const auto& w : scene.geometry.water) e.lo = e.lo.cwiseMin(w.lo), e.hi = e.hi.cwiseMax(w.hi);
    const Vec size = e.hi - e.lo;
    if (size.maxCoeff() <= 100 * size.minCoeff()) return "particles.spacing";
    std::string cause = "particles.spacing";
    double best = points;
    std::vector<std::pair<std::string, const toml::node*>> numbers;
    forEachNumber(root, "", [&](const std::string& path, const toml::node& n) {
        if (path.rfind("particles.", 0) != 0) numbers.emplace_back(path, &n);
    });
    for (const auto& [path, node] : numbers)
        for (double factor : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6}) {
            toml::table trial = root;
            try {
                // The trial value as a --set would give it (an integer stays one).
                const auto* i = node->as_integer();
                applyOverride(trial, path + "=" + (i ? fmt::format("{}", std::llround(static_cast<double>(i->get()) * factor))
                                                     : fmt::format("{:.17e}", node->value<double>().value_or(0.0) * factor)));
                const CaseReader in(trial);
                const Scene s = sceneWithoutParticles(in);
                const double n = latticePoints(s.geometry, s.fluid.spacing);
                if (n < 0.5 * best) best = n, cause = path;
            } catch (const CaseError&) {
            }
        }
    return cause;
}
}  // namespace

Scene buildScene(const toml::table& root) {
    CaseReader in(root);
    Scene s = sceneWithoutParticles(in);
    const double points = latticePoints(s.geometry, s.fluid.spacing);
    const double maxPoints = in.positive("limits.max_particles", kMaxParticles);
    const double jitter = in.nonNegative("perturbation.jitter", 0.0);
    if (jitter > 0.01) in.fail("perturbation.jitter", fmt::format("must be at most 0.01 of the spacing (got {})", jitter));
    const long seed = in.integer("perturbation.seed", 0);
    if (seed < 0) in.fail("perturbation.seed", "must be >= 0");
    in.rejectUnknown();
    if (points > maxPoints)
        in.fail(largestCause(root, s, points),
                fmt::format("makes the case too large: its shapes hold {:.3g} lattice points at d = {:.3g} m, above the "
                            "limit of {:.3g} (limits.max_particles raises it)",
                            points, s.fluid.spacing, maxPoints));
    s.particles = buildParticles(s.geometry, s.fluid.spacing, s.res.re);
    if (s.rigid) {
        // The initial water leaves the blocks' room (coupling/ adds their particles).
        std::vector<std::uint8_t> inBlock(s.particles.size(), 0);
        for (std::size_t i = 0; i < s.particles.size(); ++i)
            if (s.particles.kind[i] == Kind::Fluid)
                for (const auto& b : s.rigid->blocks)
                    if (insideBlock(b, s.particles.pos[i])) inBlock[i] = 1;
        s.particles.removeFlagged(inBlock);
    }
    if (jitter > 0) perturb(s.particles, jitter * s.fluid.spacing, static_cast<std::uint64_t>(seed));
    // An open channel fills itself through its inflow; every other scene needs water to start with.
    if (s.particles.count(Kind::Fluid) == 0 && !s.channel)
        throw CaseError("the geometry leaves no fluid: every water body lies inside a solid or outside the open space");
    const Box e = extent(s.geometry);
    s.domain = {e.lo - Vec::Constant(s.fluid.spacing), e.hi + Vec::Constant(s.fluid.spacing)};
    // Every scene is open at the top: splash may fly above the walls and fall
    // back. Rising higher than the scene is tall again is not physical.
    s.domain.hi[kUp] += e.hi[kUp] - e.lo[kUp];
    s.resolved = root;
    return s;
}

const char* probeQuantityName(ProbeSpec::Quantity q) {
    switch (q) {
        case ProbeSpec::Pressure: return "pressure";
        case ProbeSpec::Velocity: return "velocity";
        case ProbeSpec::Level: return "level";
        case ProbeSpec::BlockForce: return "block_force";
    }
    return "?";
}

std::string describe(const Scene& s) {
    const auto& f = s.fluid;
    const Reference ref = referenceValues(f.spacing, s.res.re, f.loads.gradientWeight);
    std::ostringstream o;
    std::ostringstream toml;
    toml << s.resolved;
    o << toml.str() << "\n\n# derived\n";
    o << fmt::format("particles          {} (fluid {}, wall {}, dummy {})\n", s.particles.size(),
                     s.particles.count(Kind::Fluid), s.particles.count(Kind::Wall), s.particles.count(Kind::Dummy));
    o << fmt::format("r_e                {:.6g} m\n", s.res.re);
    o << fmt::format("n0                 {:.6f}\nn0_grad            {:.6f}\nlambda0            {:.6e} m^2\n", ref.n0,
                     ref.n0Grad, ref.lambda0);
    o << fmt::format("CFL c dt/d         {:.4f} (limit {})\n", f.soundSpeed * f.dt / f.spacing, acousticLimit(f));
    o << fmt::format("viscous nu dt/d^2  {:.3e} (limit {:.3g})\n", f.viscosity * f.dt / (f.spacing * f.spacing),
                     kMaxViscousNumber);
    o << fmt::format("Mach u_max/c       {:.3f} (u_max ~ {:.3g} m/s)\n", s.velocityScale / f.soundSpeed, s.velocityScale);
    o << fmt::format("steps              {}\n", static_cast<long>(std::llround(s.endTime / f.dt)));
    for (std::size_t b = 0; s.rigid && b < s.rigid->blocks.size(); ++b) {
        const auto& k = s.rigid->blocks[b];
        o << fmt::format("block {}            mass {:.4g} {}, relative submerged density {:.3f}, smallest side {:.3g} d\n",
                         b, k.density * k.size.prod(), kDim == 3 ? "kg" : "kg/m", k.density / f.density - 1.0,
                         k.size.minCoeff() / f.spacing);
    }
    if (const std::string w = underResolvedBlocks(s); !w.empty()) o << "warning            " << w << "\n";
    return o.str();
}

std::string underResolvedBlocks(const Scene& s) {
    constexpr double kMinSpacings = 8;
    std::vector<std::size_t> coarse;
    for (std::size_t b = 0; s.rigid && b < s.rigid->blocks.size(); ++b)
        if (s.rigid->blocks[b].size.minCoeff() < kMinSpacings * s.fluid.spacing * (1 - 1e-9)) coarse.push_back(b);
    if (coarse.empty()) return "";
    return fmt::format("{} of {} blocks (first: block {}) have a side under {} particle spacings ({:.3g} m): the "
                       "fluid's load on them is off by up to tens of per cent (docs/validation.md); refine "
                       "particles.spacing or enlarge them",
                       coarse.size(), s.rigid->blocks.size(), coarse[0], kMinSpacings, kMinSpacings * s.fluid.spacing);
}

}  // namespace emps

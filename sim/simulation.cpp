#include "sim/simulation.hpp"

#include <stdexcept>

#include "coupling/blocks.hpp"
#include "diagnostics/blocks.hpp"
#include "diagnostics/probes.hpp"
#include "fluid/open_channel.hpp"

namespace emps {

namespace {
const std::vector<Vec> kNoBlocks;

OpenChannelSpec openChannelSpec(const Channel& c, double width) {
    OpenChannelSpec o;
    o.inletX = -c.upstreamLength;
    o.inletBed = c.stepHeight;
    o.depth = c.inflowDepth;
    o.velocity = c.inflowVelocity;
    o.bufferLayers = c.bufferLayers;
    o.width = width;
    o.followDepth = c.subcriticalInflow;
    o.followTime = c.followTime;
    o.followDistance = c.followDistance;
    o.outletX = c.downstreamLength;
    if (c.outlet == "level") {
        o.targetDepth = c.targetDepth;
        o.sinkX0 = c.downstreamLength - c.sillLength;
        o.sinkX1 = c.downstreamLength;
        o.stationX = c.tailwaterStation;
        o.stationBed = c.bedDrop > 0 && c.tailwaterStation > c.apronLength ? -c.bedDrop : 0.0;
        o.controlTime = c.controlTime;
    }
    return o;
}

std::unique_ptr<BlockCoupling> makeBlocks(const Scene& scene) {
    const Rigid& r = *scene.rigid;
    std::vector<Box> fixed;
    for (const auto& sh : scene.geometry.solids) fixed.push_back(sh.box);
    auto blocks = std::make_unique<BlockCoupling>(r.blocks, fixed, scene.res.spacing, scene.fluid.gravity, r.substeps,
                                                  r.margin, r.solverIterations);
    blocks->setUplift(r.uplift, scene.fluid.density, scene.res.re);
    blocks->setReleaseTime(r.releaseTime);
    blocks->setLoadFilter(r.loadFilterTime);
    blocks->setSurfaceLoad(r.surfaceLoad);
    return blocks;
}
}  // namespace

Simulation::Simulation(const Scene& scene, double endTime, std::optional<SimState> resumed) : scene_(scene) {
    Particles initial = scene.particles;
    if (scene.channel) {
        channel_ = std::make_unique<OpenChannel>(openChannelSpec(*scene.channel, acrossWidth(scene)), scene.res.spacing);
        channel_->initialise(initial);
    }
    if (scene.rigid) {
        blocks_ = makeBlocks(scene);
        blocks_->addParticles(initial);
    }
    if (resumed) {
        // The fresh particles only size the reserve that the inflow grows into.
        const std::size_t room = initial.capacity();
        initial = std::move(resumed->particles);
        initial.reserve(room);
    }
    solver_ = std::make_unique<Solver>(scene.fluid, std::move(initial), scene.domain);
    metrics_ = std::make_unique<Metrics>(scene, endTime);
    if (!scene.probes.empty()) probes_ = std::make_unique<Probes>(scene.probes, scene.res, scene.fluid, acrossWidth(scene));
    if (!resumed) return;
    if (static_cast<bool>(channel_) != resumed->channel.has_value() || static_cast<bool>(blocks_) != resumed->blocks.has_value() ||
        static_cast<bool>(probes_) == resumed->probes.is_null())
        throw std::invalid_argument("the saved state has other parts (open channel, blocks, probes) than the scene");
    solver_->setClock(resumed->time, resumed->steps, resumed->rebuilds, resumed->compactions);
    solver_->resumePairs(resumed->search);
    if (channel_) channel_->restore(*resumed->channel);
    if (blocks_) blocks_->restore(*resumed->blocks);
    metrics_->restore(resumed->metrics);
    if (probes_) probes_->restore(resumed->probes);
}

Simulation::~Simulation() = default;

// The coupled order: the fluid step (with the boundary loads summed where
// blocks or a sampling diagnostic need them), then the blocks move under
// those loads, then the open channel adds, releases and removes particles,
// then the diagnostics and the probes sample the step's end state (the loads
// on walls are read before the open channel changes the particle list).
std::size_t Simulation::step() {
    solver_->setBoundaryForces(blocks_ || metrics_->samples(solver_->steps() + 1));
    solver_->step();
    const std::size_t advanced = solver_->particles().size();
    const double dt = scene_.fluid.dt;
    if (blocks_) blocks_->afterStep(solver_->editParticles(), solver_->boundaryForce(), dt, solver_->time());
    metrics_->afterFluidStep(*solver_);
    if (channel_) channel_->afterStep(solver_->editParticles(), dt);
    metrics_->afterStep(*solver_, channel_.get());
    if (probes_) probes_->sample(solver_->particles(), blocks_ ? blocks_->lastForce() : kNoBlocks, solver_->time(), solver_->steps());
    return advanced;
}

void Simulation::record() {
    metrics_->atOutput(*solver_);
    if (blocks_) blocks_->record(solver_->time(), solver_->particles());
}

SimState Simulation::state() const {
    SimState s;
    s.particles = solver_->particles();
    s.time = solver_->time();
    s.steps = solver_->steps();
    s.rebuilds = solver_->neighbourRebuilds();
    s.compactions = solver_->pairCompactions();
    s.search = solver_->searchState();
    if (channel_) s.channel = channel_->state();
    if (blocks_) s.blocks = blocks_->state();
    s.metrics = metrics_->state();
    if (probes_) s.probes = probes_->state();
    return s;
}

void Simulation::finish(nlohmann::json& j, std::map<std::string, Series>& series, std::vector<NamedArray>& arrays) const {
    j["steps"] = solver_->steps();
    j["particles"] = solver_->particles().size();
    j["fluid_particles"] = solver_->particles().count(Kind::Fluid);
    j["simulated_time"] = solver_->time();
    j["neighbour_rebuilds"] = solver_->neighbourRebuilds();
    j["pair_list_compactions"] = solver_->pairCompactions();
    if (channel_) {
        j["inflow_particles_added"] = channel_->added();
        j["outflow_particles_removed"] = channel_->removed();
        if (scene_.channel->outlet == "level") j["outlet_crest"] = channel_->crest();
        if (scene_.channel->subcriticalInflow) {
            j["inflow_depth"] = channel_->inflowDepth();
            j["inflow_depth_at_bound"] = channel_->followedAtBound();
        }
    }
    metrics_->finish(j, arrays);
    // The blocks' indicators over the drop jet's averaging window, elsewhere over the last half.
    const double t = solver_->time();
    const double window = scene_.jetDiagnostics ? std::max(0.0, t - scene_.jetDiagnostics->averageWindow) : 0.5 * t;
    if (blocks_) j["blocks"] = blockSummary(scene_, *blocks_, window, arrays);
    if (probes_) j["probes"] = probes_->summary();
    series = metrics_->series();
    if (blocks_) addBlockSeries(*blocks_, series);
}

}  // namespace emps

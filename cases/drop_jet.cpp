// The drop-jet scene (docs/scheme.md, the paper's section 3): an upstream
// channel whose bed is step_height above the downstream bed, a vertical drop
// at x = 0, and an outlet at the downstream end held by a sill or by a
// tailwater-level outlet.
#include <cmath>
#include <fmt/format.h>

#include "cases/builders.hpp"

namespace emps {

namespace {
// An x range [x0, x1] from a two-number key, with a default.
void readRange(const CaseReader& in, const std::string& key, double& x0, double& x1) {
    if (!in.has(key)) return;
    const auto v = in.numbers(key);
    if (v.size() != 2 || !(v[0] < v[1])) in.fail(key, "must be [x0, x1] with x0 < x1 (m)");
    x0 = v[0], x1 = v[1];
}

JetDiagnostics readDiagnostics(const CaseReader& in, const Channel& c, double d, double dt) {
    JetDiagnostics j;
    j.averageWindow = in.positive("diagnostics.average_window");
    j.sampleInterval = in.positive("diagnostics.sample_interval", j.sampleInterval);
    if (j.sampleInterval < dt) in.fail("diagnostics.sample_interval", "must be at least one time step");
    j.gridCell = in.number("diagnostics.grid_cell", 2 * d);
    if (j.gridCell < d) in.fail("diagnostics.grid_cell", "must be at least the particle spacing");
    j.profileBin = in.positive("diagnostics.profile_bin", j.profileBin);
    readRange(in, "diagnostics.judged_region", j.regionX0, j.regionX1);
    j.stopWhenSteady = in.flag("diagnostics.stop_when_steady", false);
    j.steadyBlock = in.positive("diagnostics.steady_block", j.steadyBlock);
    j.steadyTolerance = in.number("diagnostics.steady_tolerance", j.steadyTolerance);
    if (!(j.steadyTolerance > 0)) in.fail("diagnostics.steady_tolerance", "must be > 0");
    j.eddyThreshold = in.number("diagnostics.eddy_threshold", j.eddyThreshold);
    if (!(j.eddyThreshold > 0 && j.eddyThreshold < 1)) in.fail("diagnostics.eddy_threshold", "must lie in (0, 1)");
    readRange(in, "diagnostics.bottom_jet_x", j.jetX0, j.jetX1);
    j.jetHeight = in.positive("diagnostics.bottom_jet_height", j.jetHeight);
    readRange(in, "diagnostics.surface_roller_x", j.rollerX0, j.rollerX1);
    if (c.tailwaterStation <= 0 || c.tailwaterStation >= c.downstreamLength)
        in.fail("diagnostics.tailwater_station", "must lie on the downstream bed (0 < x < downstream_length)");
    j.momentumX1 = c.tailwaterStation;
    readRange(in, "diagnostics.momentum_sections", j.momentumX0, j.momentumX1);
    const double buffer = -c.upstreamLength + (c.bufferLayers + 1) * d;
    if (!(j.momentumX0 > buffer && j.momentumX0 < 0 && j.momentumX1 > 0 && j.momentumX1 < c.downstreamLength))
        in.fail("diagnostics.momentum_sections", fmt::format("must be [x_up, x_down] with x_up over the upstream bed past the "
                                                             "inflow buffer ({:.4g} < x_up < 0) and x_down over the "
                                                             "downstream bed (0 < x_down < {:.4g})", buffer, c.downstreamLength));
    return j;
}
}  // namespace

void buildDropJet(const CaseReader& in, Scene& s) {
    Channel c;
    const double d = s.fluid.spacing;
    c.upstreamLength = in.positive("channel.upstream_length");
    c.downstreamLength = in.positive("channel.downstream_length");
    c.stepHeight = in.nonNegative("channel.step_height");
    c.wallHeight = in.positive("channel.wall_height");
    c.inflowDepth = in.positive("inflow.depth");
    if (in.has("inflow.discharge")) {
        if (in.has("inflow.velocity")) in.fail("inflow.discharge", "give inflow.velocity or inflow.discharge, not both");
        c.inflowVelocity = in.positive("inflow.discharge") / c.inflowDepth;
    } else {
        c.inflowVelocity = in.positive("inflow.velocity");
    }
    c.bufferLayers = static_cast<int>(in.integer("inflow.buffer_layers", 4));
    if (c.bufferLayers < static_cast<int>(std::ceil(s.fluid.influenceRatio)))
        in.fail("inflow.buffer_layers", "must cover the influence radius (at least ceil(r_e/d) layers)");
    if (c.inflowDepth < 2 * d) in.fail("inflow.depth", "must hold at least two particle layers");
    const std::string mode = in.text("inflow.mode", "supercritical");
    if (mode != "supercritical" && mode != "subcritical")
        in.fail("inflow.mode", fmt::format("must be \"supercritical\" (depth and velocity imposed, the paper's) or "
                                           "\"subcritical\" (discharge imposed, depth from the water downstream; got \"{}\")",
                                           mode));
    c.subcriticalInflow = mode == "subcritical";
    c.followTime = in.positive("inflow.follow_time", c.followTime);
    c.followDistance = in.positive("inflow.follow_distance", c.inflowDepth);
    for (const char* key : {"inflow.follow_time", "inflow.follow_distance"})
        if (!c.subcriticalInflow && in.has(key)) in.fail(key, "applies only with inflow.mode = \"subcritical\"");
    const double bufferEnd = -c.upstreamLength + c.bufferLayers * d;
    if (c.subcriticalInflow && bufferEnd + c.followDistance + 1.5 * d >= 0)
        in.fail("inflow.follow_distance", fmt::format("the depth the buffer follows is read over the upstream bed: it must be "
                                                      "below {:.4g} m (upstream_length less the buffer and 1.5 spacings)",
                                                      -bufferEnd - 1.5 * d));
    if (c.stepHeight + c.inflowDepth >= c.wallHeight) in.fail("channel.wall_height", "must exceed step_height + inflow depth");

    c.outlet = in.text("outlet.type");
    const double initialTailwater = in.nonNegative("outlet.initial_depth", 0.0);
    c.tailwaterStation = in.number("diagnostics.tailwater_station");
    s.jetDiagnostics = readDiagnostics(in, c, d, s.fluid.dt);

    const double t = s.res.wallThickness;
    const double xu = -c.upstreamLength, xd = c.downstreamLength;
    auto& g = s.geometry;
    g.wallThickness = t;
    // In 3D every shape spans the channel's width, with a side wall on either side.
    double w = 1;  // the open space's extent in y, which acrossWidth reads back
    if constexpr (kDim == 3) {
        w = in.positive("channel.width");
        if (w < 2 * d) in.fail("channel.width", "must hold at least two particle spacings");
    } else if (in.has("channel.width")) {
        in.fail("channel.width", "is the channel's extent in y, which only a 3D case (dimension = 3) has");
    }
    auto box = [w](double x0, double z0, double x1, double z1) { return spanBox(x0, z0, x1, z1, 0.0, w); };
    // Named shapes: the raised upstream bed ends in the step face at x = 0.
    c.apronLength = in.nonNegative("channel.apron_length", 0.0);
    c.bedDrop = in.nonNegative("channel.bed_drop", 0.0);
    g.solids.push_back({"channel.step", box(xu - t, -c.bedDrop - t, 0.0, c.stepHeight)});
    // Bed protection: an apron (fixed bed at z = 0) below the drop, and the
    // degraded bed beyond it lowered by bed_drop (a second, downward step).
    if (c.bedDrop > 0 && !(c.apronLength > 0 && c.apronLength < xd))
        in.fail("channel.apron_length", "a lowered bed needs an apron shorter than the downstream channel");
    if (c.bedDrop > 0) {
        g.solids.push_back({"channel.apron", box(0.0, -c.bedDrop - t, c.apronLength, 0.0)});
        g.solids.push_back({"channel.lowered_bed", box(c.apronLength, -c.bedDrop - t, xd, -c.bedDrop)});
    } else {
        g.solids.push_back({"channel.bed", box(0.0, -t, xd, 0.0)});
    }
    g.solids.push_back({"channel.inlet_wall", box(xu - t, c.stepHeight, xu, c.wallHeight)});
    double pondEnd = xd;
    if (c.outlet == "sill") {
        c.sillHeight = in.positive("outlet.sill_height");
        c.sillLength = in.positive("outlet.sill_length");
        c.sillX = in.number("outlet.sill_x");
        if (c.sillX <= c.tailwaterStation || c.sillX + c.sillLength >= xd)
            in.fail("outlet.sill_x", "the sill must lie between the tailwater station and the channel end");
        // On the bed at the sill (the lowered bed, where there is one).
        g.solids.push_back({"outlet.sill", box(c.sillX, -c.bedDrop, c.sillX + c.sillLength, c.sillHeight - c.bedDrop)});
        pondEnd = c.sillX;
    } else if (c.outlet == "level") {
        c.targetDepth = in.positive("outlet.target_depth");
        c.sillLength = in.positive("outlet.sink_length");  // length of the sink zone before the end wall
        c.controlTime = in.positive("outlet.control_time", c.controlTime);
        if (c.targetDepth >= c.wallHeight) in.fail("outlet.target_depth", "must be below channel.wall_height");
        g.solids.push_back({"outlet.end_wall", box(xd, -c.bedDrop - t, xd + t, c.wallHeight)});
        if (xd - c.sillLength <= c.tailwaterStation) in.fail("outlet.sink_length", "reaches the tailwater station");
        pondEnd = xd - c.sillLength;
    } else {
        in.fail("outlet.type", fmt::format("must be \"sill\" or \"level\" (got \"{}\")", c.outlet));
    }
    // Open space runs past the channel end, where leaving particles are removed.
    g.open = box(xu, -c.bedDrop, xd + 4 * d, c.wallHeight);
    if constexpr (kDim == 3) {
        const double x0 = xu - t, x1 = xd + 4 * d + t, z0 = -c.bedDrop - t;
        g.solids.push_back({"channel.side_front", spanBox(x0, z0, x1, c.wallHeight, -t, 0.0)});
        g.solids.push_back({"channel.side_back", spanBox(x0, z0, x1, c.wallHeight, w, w + t)});
    }
    // Initial water: the inflow's depth over the upstream bed and a still pond.
    g.water.push_back(box(xu, c.stepHeight, 0.0, c.stepHeight + c.inflowDepth));
    if (initialTailwater > 0) g.water.push_back(box(0.0, -c.bedDrop, pondEnd, initialTailwater));
    s.velocityScale = std::sqrt(c.inflowVelocity * c.inflowVelocity +
                                2.0 * std::abs(s.fluid.gravity[kUp]) * (c.stepHeight + c.inflowDepth));
    s.channel = c;
}

}  // namespace emps

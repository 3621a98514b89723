#include "cases/scene.hpp"

#include <cmath>
#include <fmt/format.h>
#include <sstream>

#include "cases/case_file.hpp"

namespace emps {

namespace {
// Bounds that a case is refused beyond, before any step is taken.
// Acoustic Courant number c dt / d: explicit E-MPS carries pressure waves one
// neighbour shell per step at most; the paper runs at 0.3.
constexpr double kMaxAcousticCfl = 0.5;
// Viscous number nu dt / d^2: explicit diffusion with the MPS Laplacian is stable below ~1/(2 dim).
constexpr double kMaxViscousNumber = 1.0 / (2.0 * kDim);

Box box2(double x0, double z0, double x1, double z1) {
    Vec lo = Vec::Zero(), hi = Vec::Zero();
    lo[0] = x0, lo[kUp] = z0, hi[0] = x1, hi[kUp] = z1;
    return {lo, hi};
}

void readCommon(const CaseReader& in, Scene& s) {
    s.name = in.text("name");
    s.type = in.text("scene");
    auto& f = s.fluid;
    f.spacing = in.positive("particles.spacing");
    f.influenceRatio = in.number("particles.influence_ratio");
    if (f.influenceRatio < 1.5 || f.influenceRatio > 4.0)
        in.fail("particles.influence_ratio", fmt::format("must lie in [1.5, 4] (got {})", f.influenceRatio));
    f.dt = in.positive("time.dt");
    s.endTime = in.positive("time.end");
    s.outputInterval = in.positive("time.output_interval");
    if (s.outputInterval < f.dt) in.fail("time.output_interval", "must be at least one time step");
    f.density = in.positive("fluid.density");
    f.viscosity = in.nonNegative("fluid.viscosity");
    f.soundSpeed = in.positive("fluid.sound_speed");
    f.gravity = in.vec("gravity");
    f.skin = in.nonNegative("numerics.neighbour_skin", f.skin);
    const double cfl = f.soundSpeed * f.dt / f.spacing;
    if (cfl > kMaxAcousticCfl)
        in.fail("time.dt", fmt::format("breaks the acoustic CFL condition: c dt / d = {:.3g} > {}", cfl, kMaxAcousticCfl));
    const double vis = f.viscosity * f.dt / (f.spacing * f.spacing);
    if (vis > kMaxViscousNumber)
        in.fail("time.dt", fmt::format("breaks the viscous limit: nu dt / d^2 = {:.3g} > {:.3g}", vis, kMaxViscousNumber));
}

double thicknessFor(const FluidParams& f) {
    // Wall layers within r_e of the fluid plus dummies within r_e of those.
    return 2.0 * std::ceil(f.influenceRatio) * f.spacing;
}

// An open-top tank: bottom at z = 0, side walls at x = 0 and x = width.
void addTank(const CaseReader& in, Scene& s) {
    const double w = in.positive("tank.width"), h = in.positive("tank.height");
    const double t = thicknessFor(s.fluid);
    auto& g = s.geometry;
    g.wallThickness = t;
    g.solids.push_back({"tank.bottom", box2(-t, -t, w + t, 0.0)});
    g.solids.push_back({"tank.left", box2(-t, 0.0, 0.0, h)});
    g.solids.push_back({"tank.right", box2(w, 0.0, w + t, h)});
    g.open = box2(0.0, 0.0, w, h);
    s.tankWidth = w;
}

void buildHydrostatic(const CaseReader& in, Scene& s) {
    addTank(in, s);
    s.waterDepth = in.positive("water.depth");
    if (s.waterDepth > s.geometry.open.hi[kUp]) in.fail("water.depth", "must not exceed tank.height");
    s.geometry.water.push_back(box2(0.0, 0.0, s.tankWidth, s.waterDepth));
    s.velocityScale = std::sqrt(2.0 * std::abs(s.fluid.gravity[kUp]) * s.waterDepth);
}

void buildDamBreak(const CaseReader& in, Scene& s) {
    addTank(in, s);
    s.columnWidth = in.positive("column.width");
    const double h = in.positive("column.height");
    if (s.columnWidth >= s.tankWidth) in.fail("column.width", "must be less than tank.width");
    if (h > s.geometry.open.hi[kUp]) in.fail("column.height", "must not exceed tank.height");
    s.geometry.water.push_back(box2(0.0, 0.0, s.columnWidth, h));
    s.velocityScale = std::sqrt(2.0 * std::abs(s.fluid.gravity[kUp]) * h);
}
}  // namespace

void buildDropJet(const CaseReader& in, Scene& s);  // drop_jet.cpp

Scene buildScene(const toml::table& root) {
    CaseReader in(root);
    Scene s;
    readCommon(in, s);
    if (s.type == "hydrostatic")
        buildHydrostatic(in, s);
    else if (s.type == "dam_break")
        buildDamBreak(in, s);
    else if (s.type == "drop_jet")
        buildDropJet(in, s);
    else
        in.fail("scene", fmt::format("unknown scene '{}' (hydrostatic, dam_break, drop_jet)", s.type));
    in.rejectUnknown();
    const double re = s.fluid.influenceRatio * s.fluid.spacing;
    s.particles = buildParticles(s.geometry, s.fluid.spacing, re);
    if (s.particles.count(Kind::Fluid) == 0 && s.type != "drop_jet")
        throw CaseError("the geometry leaves no fluid: every water body lies inside a solid or outside the open space");
    const Box e = extent(s.geometry);
    s.domain = {e.lo - Vec::Constant(s.fluid.spacing), e.hi + Vec::Constant(s.fluid.spacing)};
    s.resolved = root;
    return s;
}

std::string describe(const Scene& s) {
    const auto& f = s.fluid;
    const Reference ref = referenceValues(f.spacing, f.influenceRatio * f.spacing);
    std::ostringstream o;
    std::ostringstream toml;
    toml << s.resolved;
    o << toml.str() << "\n\n# derived\n";
    o << fmt::format("particles          {} (fluid {}, wall {}, dummy {})\n", s.particles.size(),
                     s.particles.count(Kind::Fluid), s.particles.count(Kind::Wall), s.particles.count(Kind::Dummy));
    o << fmt::format("r_e                {:.6g} m\n", f.influenceRatio * f.spacing);
    o << fmt::format("n0                 {:.6f}\nn0_grad            {:.6f}\nlambda0            {:.6e} m^2\n", ref.n0,
                     ref.n0Grad, ref.lambda0);
    o << fmt::format("CFL c dt/d         {:.4f} (limit {})\n", f.soundSpeed * f.dt / f.spacing, kMaxAcousticCfl);
    o << fmt::format("viscous nu dt/d^2  {:.3e} (limit {:.3g})\n", f.viscosity * f.dt / (f.spacing * f.spacing),
                     kMaxViscousNumber);
    o << fmt::format("Mach u_max/c       {:.3f} (u_max ~ {:.3g} m/s)\n", s.velocityScale / f.soundSpeed, s.velocityScale);
    o << fmt::format("steps              {}\n", static_cast<long>(std::llround(s.endTime / f.dt)));
    return o.str();
}

}  // namespace emps

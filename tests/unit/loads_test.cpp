// The load options of the scheme on fields whose answer is known: the
// continuity density's divergence on a uniform compression, a hydrostatic
// column that the density diffusion leaves alone, and a wall that takes the
// hydrostatic pressure of the water above it.
#include <cmath>
#include <gtest/gtest.h>

#include "fluid/solver.hpp"

using namespace emps;

namespace {
constexpr double kD = 0.01, kRho = 1000, kC = 10, kG = 9.81;

FluidParams params() {
    FluidParams f;
    f.spacing = kD;
    f.dt = 1e-5;
    f.soundSpeed = kC;
    f.density = kRho;
    f.loads.continuity = true;
    return f;
}

// In 3D the blocks are nx deep in y, and a point (x, z) lies at y = kMidY.
constexpr double kMidY = 0.105;
Vec point(double x, double z) {
    Vec v = planar(x, z);
    if constexpr (kDim == 3) v[1] = kMidY;
    return v;
}
const Box kSpace{Vec::Constant(-1), Vec::Constant(1)};

// Water on lattice points (i + 1/2) d, 0 <= i < nx, 0 <= k < nz (and
// 0 <= j < nx in y in 3D), above `wallRows` rows of wall particles; velocity
// u(r) and density change dr(r).
template <class U, class R>
Particles block(int nx, int nz, int wallRows, U u, R dr) {
    Particles p;
    const int ny = kDim == 3 ? nx : 1;
    for (int k = -wallRows; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                Vec x = planar((i + 0.5) * kD, (k + 0.5) * kD);
                if constexpr (kDim == 3) x[1] = (j + 0.5) * kD;
                p.add(x, k < 0 ? Vec(Vec::Zero()) : u(x), k < 0 ? Kind::Wall : Kind::Fluid);
                if (k >= 0) p.densityChange.back() = dr(x);
            }
    return p;
}

std::size_t at(const Particles& p, double x, double z) {
    for (std::size_t i = 0; i < p.size(); ++i)
        if ((p.pos[i] - point(x, z)).norm() < 0.3 * kD) return i;
    return p.size();
}
}  // namespace

// u = -a (r - r_c): div u = -dim a, so one step raises rho by dt rho0 dim a
// where the neighbourhood is full (the lattice's centre).
TEST(LoadOptions, ContinuityDensityFollowsTheDivergence) {
    const double a = 2.0;
    const Vec centre = point(0.1, 0.1);
    const Particles p = block(20, 20, 0, [&](const Vec& x) { return Vec(-a * (x - centre)); }, [](const Vec&) { return 0.0; });
    FluidParams f = params();
    f.loads.diffusion = 0.0;
    Solver s(f, p, kSpace);
    s.step();
    const std::size_t i = at(s.particles(), 0.105, 0.105);
    ASSERT_LT(i, s.particles().size());
    EXPECT_NEAR(s.particles().densityChange[i], f.dt * kRho * kDim * a, 1e-3 * f.dt * kRho * kDim * a);
    EXPECT_NEAR(s.particles().pressure[i], kC * kC * s.particles().densityChange[i], 1e-9);
}

// A column at rest whose density is hydrostatic: the diffusion's hydrostatic
// correction leaves it so, and the wall rows below take rho g (H - z).
TEST(LoadOptions, HydrostaticColumnStaysAndTheWallExtrapolatesIt) {
    const double H = 0.2;
    auto hydro = [&](const Vec& x) { return kRho * kG * (H - x[kUp]) / (kC * kC); };
    const Particles p = block(20, 20, 2, [](const Vec&) { return Vec(Vec::Zero()); }, hydro);
    FluidParams f = params();
    f.gravity = planar(0, -kG);
    f.loads.extrapolatedWalls = true;
    Solver s(f, p, kSpace);
    s.step();
    const Particles& q = s.particles();
    const std::size_t fluid = at(q, 0.105, 0.055), wall = at(q, 0.105, -0.005);
    ASSERT_LT(fluid, q.size());
    ASSERT_LT(wall, q.size());
    // One step of gravity changes the density by O(dt^2): the diffusion adds nothing.
    EXPECT_NEAR(q.densityChange[fluid], hydro(point(0.105, 0.055)), 1e-6 * hydro(planar(0, 0)));
    EXPECT_NEAR(q.pressure[wall], kRho * kG * (H + 0.005), 1e-4 * kRho * kG * H);
}

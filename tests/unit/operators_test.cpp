// The discrete operators on a full lattice against analytic fields.
#include <gtest/gtest.h>

#include "fluid/operators.hpp"
#include "fluid/solver.hpp"

using namespace emps;

namespace {
struct Lattice {
    std::vector<Vec> pos;
    std::size_t centre = 0;
    NeighbourList nl;
};

// A (2m+1)^2 lattice of spacing d around the origin; rows for every particle.
Lattice makeLattice(double d, double re, int m) {
    Lattice L;
    for (int i = -m; i <= m; ++i)
        for (int k = -m; k <= m; ++k) {
            Vec p = Vec::Zero();
            p[0] = i * d;
            p[kUp] = k * d;
            if (i == 0 && k == 0) L.centre = L.pos.size();
            L.pos.push_back(p);
        }
    Box b{Vec::Constant(-(m + 1) * d), Vec::Constant((m + 1) * d)};
    CellList cl;
    Grid g{b.lo, re, IVec::Constant(static_cast<int>(std::ceil((b.hi[0] - b.lo[0]) / re)) + 1)};
    cl.build(g, L.pos);
    std::vector<std::uint8_t> needs(L.pos.size(), 1);
    buildNeighbours(cl, L.pos, needs, re, L.nl);
    return L;
}
}  // namespace

// On a full lattice the sums are exact for these fields (the lattice is
// symmetric under reflection and 90-degree rotation, so sum_j r_ij r_ij^T w_grad/|r|^2
// = n0_grad/dim I): only round-off remains, hence the 1e-9 relative tolerance.
TEST(Operators, GradientOfLinearPressureIsExact) {
    const double d = 0.01, re = 2.1 * d;
    Lattice L = makeLattice(d, re, 4);
    const Reference ref = referenceValues(d, re);
    Vec a;
    a[0] = 1234.0;
    a[kUp] = -9810.0;
    std::vector<double> P(L.pos.size());
    for (std::size_t i = 0; i < P.size(); ++i) P[i] = 5000.0 + a.dot(L.pos[i]);
    std::vector<double> factor(L.nl.index.size());
    numberDensityAt(L.centre, L.pos.data(), L.nl, re, factor.data());
    const Vec g = pressureGradientAt(L.centre, L.pos.data(), P.data(), L.nl, factor.data(), ref);
    EXPECT_NEAR((g - a).norm() / a.norm(), 0.0, 1e-9);
}

TEST(Operators, LaplacianOfQuadraticVelocityIsExact) {
    const double d = 0.01, re = 2.1 * d;
    Lattice L = makeLattice(d, re, 4);
    const Reference ref = referenceValues(d, re);
    // u = (x^2 + 3 z, 2 z^2 - x z): lap u = (2, 4).
    std::vector<Vec> u(L.pos.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
        const double x = L.pos[i][0] + 0.37, z = L.pos[i][kUp] - 0.21;  // off-origin field
        u[i][0] = x * x + 3 * z;
        u[i][kUp] = 2 * z * z - x * z;
    }
    const Vec lap = laplacianAt(L.centre, L.pos.data(), u.data(), L.nl, ref, re);
    EXPECT_NEAR(lap[0], 2.0, 1e-6);
    EXPECT_NEAR(lap[kUp], 4.0, 1e-6);
}

TEST(Operators, NumberDensityOfFullLatticeIsReference) {
    const double d = 0.005, re = 2.1 * d;
    Lattice L = makeLattice(d, re, 4);
    const Reference ref = referenceValues(d, re);
    std::vector<double> factor(L.nl.index.size());
    EXPECT_NEAR(numberDensityAt(L.centre, L.pos.data(), L.nl, re, factor.data()), ref.n0, 1e-12 * ref.n0);
}

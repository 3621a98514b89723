// The discrete operators on a full lattice against analytic fields.
#include <gtest/gtest.h>

#include "fluid/operators.hpp"
#include "fluid/solver.hpp"

using namespace emps;

namespace {
struct Lattice {
    std::vector<Vec> pos;
    std::size_t centre = 0;
    PairList pl;
    std::vector<std::uint8_t> all;  // every particle active
};

// A (2m+1)^2 lattice of spacing d around the origin; rows for every particle.
Lattice makeLattice(double d, double re, int m) {
    Lattice L;
    for (int i = -m; i <= m; ++i)
        for (int k = -m; k <= m; ++k) {
            Vec p = Vec::Zero();
            p[0] = i * d;
            p[kUp] = k * d;
            L.pos.push_back(p);
        }
    Box b{Vec::Constant(-(m + 1) * d), Vec::Constant((m + 1) * d)};
    CellList cl;
    Grid g{b.lo, re, IVec::Constant(static_cast<int>(std::ceil((b.hi[0] - b.lo[0]) / re)) + 1)};
    cl.build(g, L.pos);
    std::vector<Vec> sorted;  // the pair search wants the particles in cell order
    for (std::uint32_t k : cl.sorted) sorted.push_back(L.pos[k]);
    L.pos = sorted;
    for (std::size_t k = 0; k < L.pos.size(); ++k)
        if (L.pos[k].norm() < 1e-3 * d) L.centre = k;
    L.all.assign(L.pos.size(), 1);
    buildPairs(cl, L.pos, L.all, re, L.pl);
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
    std::vector<double> n, factor;
    PairSums<double> ns;
    numberDensities(L.pl, L.pos.data(), re, n, factor, ns);
    std::vector<Vec> grad;
    PairSums<Vec> gs;
    pressureGradients(L.pl, L.pos.data(), P.data(), factor.data(), L.all.data(), ref, grad, gs);
    const Vec g = grad[L.centre];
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
    std::vector<Vec> laps;
    PairSums<Vec> sums;
    laplacians(L.pl, L.pos.data(), u.data(), L.all.data(), ref, re, laps, sums);
    const Vec lap = laps[L.centre];
    EXPECT_NEAR(lap[0], 2.0, 1e-6);
    EXPECT_NEAR(lap[kUp], 4.0, 1e-6);
}

TEST(Operators, NumberDensityOfFullLatticeIsReference) {
    const double d = 0.005, re = 2.1 * d;
    Lattice L = makeLattice(d, re, 4);
    const Reference ref = referenceValues(d, re);
    std::vector<double> n, factor;
    PairSums<double> sums;
    numberDensities(L.pl, L.pos.data(), re, n, factor, sums);
    EXPECT_NEAR(n[L.centre], ref.n0, 1e-12 * ref.n0);
}

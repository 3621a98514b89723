// The discrete operators on a full lattice against analytic fields.
#include <gtest/gtest.h>

#include "fluid/operators.hpp"
#include "fluid/solver.hpp"

#include <omp.h>
#include <random>

#include "random_cloud.hpp"

using namespace emps;

namespace {
struct Lattice {
    std::vector<Vec> pos;
    std::size_t centre = 0;
    PairList pl;
    std::vector<std::uint8_t> all;  // every particle active
};

// A (2m+1)^dim lattice of spacing d around the origin; rows for every particle.
Lattice makeLattice(double d, double re, int m) {
    Lattice L;
    const int side = 2 * m + 1;
    int count = 1;
    for (int a = 0; a < kDim; ++a) count *= side;
    for (int c = 0; c < count; ++c) {  // the last axis fastest
        Vec p = Vec::Zero();
        for (int a = kDim - 1, rest = c; a >= 0; --a, rest /= side) p[a] = (rest % side - m) * d;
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
    buildPairs(cl, L.pos, L.all, re, {}, L.pl);
    return L;
}
// A pair term that reads the particles' positions (which a finish may move):
// each pair pushes its particles apart.
auto pairPush(const Vec* pos) {
    return [pos](std::uint32_t i, std::uint32_t j, std::uint32_t, Vec& ti, Vec& tj) {
        const Vec r = pos[j] - pos[i];
        const Vec t = (1.0 / (1e-4 + r.squaredNorm())) * r;
        ti += t;
        tj -= t;
    };
}

// The slope of the linear pressure fields the gradient tests take, Pa/m.
Vec pressureSlope() {
    Vec a = Vec::Zero();
    a[0] = 1234.0;
    a[kUp] = -9810.0;
    return a;
}

// The finish that moves particle i by step times its total.
auto moveBy(Vec* pos, double step) {
    return [pos, step](std::uint32_t i, const Vec& t) { pos[i] += step * t; };
}
}  // namespace

// On a full lattice the sums are exact for these fields (the lattice is
// symmetric under reflection and 90-degree rotation, in 2D and 3D, so sum_j r_ij r_ij^T w_grad/|r|^2
// = n0_grad/dim I, whatever the weight): only round-off remains, hence the
// 1e-9 relative tolerance. Both gradient weights.
TEST(Operators, GradientOfLinearPressureIsExact) {
    const double d = 0.01, re = 2.1 * d;
    Lattice L = makeLattice(d, re, 4);
    for (const GradientWeight weight : {GradientWeight::paper, GradientWeight::wendland}) {
        SCOPED_TRACE(weight == GradientWeight::wendland ? "wendland" : "paper");
        const Reference ref = referenceValues(d, re, weight);
        const PairKernel k(re, weight);
        const Vec a = pressureSlope();
        std::vector<double> P(L.pos.size());
        for (std::size_t i = 0; i < P.size(); ++i) P[i] = 5000.0 + a.dot(L.pos[i]);
        std::vector<double> n, factor;
        PairSums<double> ns;
        numberDensities(L.pl, L.pos.data(), k, n, factor, ns);
        std::vector<Vec> grad;
        PairSums<Vec> gs;
        pressureGradients(L.pl, L.pos.data(), P.data(), GradWeights{factor.data(), L.pos.data(), k}, L.all.data(), ref,
                          grad, gs);
        const Vec g = grad[L.centre];
        EXPECT_NEAR((g - a).norm() / a.norm(), 0.0, 1e-9);
    }
}

// A lattice compressed to 0.98 d, with the reference values of d: the
// paper's fixed factor D / n0_grad makes the gradient of a linear field too
// large by the ratio of the compressed lattice's sum of w_grad to n0_grad
// (5.4% here, 6.1% in 3D), the renormalized factor D / N_i gives it
// exactly (each N_i summed here from the weight formula; only round-off
// remains). Both gradient weights (Wendland's: 4% in 2D, 6.5% in 3D).
TEST(Operators, RenormalizedGradientIsExactOnACompressedLattice) {
    const double d = 0.01, re = 2.1 * d;
    Lattice L = makeLattice(0.98 * d, re, 4);
    for (const GradientWeight weight : {GradientWeight::paper, GradientWeight::wendland}) {
        SCOPED_TRACE(weight == GradientWeight::wendland ? "wendland" : "paper");
        const Reference ref = referenceValues(d, re, weight);
        const PairKernel k(re, weight);
        const Vec a = pressureSlope();
        std::vector<double> P(L.pos.size()), norm(L.pos.size(), 0.0);
        for (std::size_t i = 0; i < P.size(); ++i) {
            P[i] = 5000.0 + a.dot(L.pos[i]);
            for (const Vec& q : L.pos)
                if (q != L.pos[i]) norm[i] += weightGrad((q - L.pos[i]).norm(), re, weight);
        }
        std::vector<double> n, factor;
        PairSums<double> ns;
        numberDensities(L.pl, L.pos.data(), k, n, factor, ns);
        std::vector<Vec> paper, renormalized;
        PairSums<Vec> gs;
        const GradWeights gw{factor.data(), L.pos.data(), k};
        pressureGradients(L.pl, L.pos.data(), P.data(), gw, L.all.data(), ref, paper, gs);
        renormalizedPressureGradients(L.pl, L.pos.data(), P.data(), gw, L.all.data(), norm.data(), renormalized, gs);
        const double ratio = norm[L.centre] / ref.n0Grad;
        EXPECT_GT(ratio, weight == GradientWeight::paper ? 1.05 : 1.03);
        EXPECT_NEAR((paper[L.centre] - ratio * a).norm() / a.norm(), 0.0, 1e-9);
        EXPECT_NEAR((renormalized[L.centre] - a).norm() / a.norm(), 0.0, 1e-9);
    }
}

TEST(Operators, LaplacianOfQuadraticVelocityIsExact) {
    const double d = 0.01, re = 2.1 * d;
    Lattice L = makeLattice(d, re, 4);
    const Reference ref = referenceValues(d, re);
    // u = (x^2 + 3 z, 2 z^2 - x z): lap u = (2, 4).
    std::vector<Vec> u(L.pos.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
        const double x = L.pos[i][0] + 0.37, z = L.pos[i][kUp] - 0.21;  // off-origin field
        u[i] = Vec::Zero();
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
    numberDensities(L.pl, L.pos.data(), PairKernel(re), n, factor, sums);
    EXPECT_NEAR(n[L.centre], ref.n0, 1e-12 * ref.n0);
}

// A finish that moves its particle (as the prediction and the correction do)
// must run only when every pair holding that particle is summed; the blocks
// are completed while others are still being summed (pair_sums.hpp). The
// result must then be that of two passes, all sums first and every finish
// after, bit for bit, at any thread count: more threads than cores make the
// interleavings vary from one repetition to the next.
TEST(PairSums, FinishThatMovesParticlesEqualsTwoPasses) {
    std::mt19937 rng(11);
    const std::size_t n = 12000;
    cloud_test::Cloud c = cloud_test::randomCloud(n, rng, [](std::size_t) { return true; });
    const PairList pl = cloud_test::search(c, 0.02);
    const std::vector<Vec>& start = c.pos;
    ASSERT_GT(pl.blocks(), 8u);
    const double step = 1e-7;
    std::vector<Vec> expected = start, totals;
    PairSums<Vec> sums;
    sums.run(pl, totals, Vec::Zero(), pairPush(expected.data()));
    for (std::size_t i = 0; i < n; ++i) expected[i] += step * totals[i];

    const int saved = threadCount();
    for (int threads : {1, 2, 3, 4, 7, 16}) {
        omp_set_num_threads(threads);
        for (int rep = 0; rep < 10; ++rep) {
            std::vector<Vec> pos = start;
            Vec* p = pos.data();
            sums.run(pl, totals, Vec::Zero(), pairPush(p), moveBy(p, step));
            std::size_t differ = 0;
            for (std::size_t i = 0; i < n; ++i) differ += pos[i] != expected[i];
            ASSERT_EQ(differ, 0u) << threads << " threads, repetition " << rep;
        }
    }
    omp_set_num_threads(saved);
}

// Inside a caller's parallel region (prepared before it), run() is each
// thread's part: two sums in one region, a barrier between them, give the
// bits of two sums with regions of their own, at any thread count.
TEST(PairSums, RunInsideARegionEqualsRunsOfTheirOwn) {
    std::mt19937 rng(5);
    const std::size_t n = 6000;
    cloud_test::Cloud c = cloud_test::randomCloud(n, rng, [](std::size_t) { return true; });
    const PairList pl = cloud_test::search(c, 0.02);
    const double step = 1e-7;
    std::vector<Vec> expected = c.pos, totals;
    PairSums<Vec> first, second;
    first.run(pl, totals, Vec::Zero(), pairPush(expected.data()), moveBy(expected.data(), step));
    second.run(pl, totals, Vec::Zero(), pairPush(expected.data()), moveBy(expected.data(), step));

    const int saved = threadCount();
    for (int threads : {1, 2, 3, 7}) {
        omp_set_num_threads(threads);
        std::vector<Vec> pos = c.pos, out;
        first.prepare(pl, out);
        second.prepare(pl, out);
#pragma omp parallel
        {
            first.run(pl, out, Vec::Zero(), pairPush(pos.data()), moveBy(pos.data(), step));
#pragma omp barrier
            second.run(pl, out, Vec::Zero(), pairPush(pos.data()), moveBy(pos.data(), step));
        }
        std::size_t differ = 0;
        for (std::size_t i = 0; i < n; ++i) differ += pos[i] != expected[i];
        EXPECT_EQ(differ, 0u) << threads << " threads";
    }
    omp_set_num_threads(saved);
}

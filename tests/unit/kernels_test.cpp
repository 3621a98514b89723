#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <random>
#include <utility>
#include <vector>

#include "fluid/kernels.hpp"
#include "fluid/pair_weights.hpp"

using namespace emps;

TEST(Weights, FormulasAndCutoff) {
    const double re = 2.1;
    EXPECT_DOUBLE_EQ(weight(1.0, re), 2.1 + 1.0 / 2.1 - 2.0);
    EXPECT_DOUBLE_EQ(weightGrad(1.0, re), 2.1 - 1.0 / 2.1);
    EXPECT_EQ(weight(re, re), 0.0);
    EXPECT_EQ(weightGrad(re, re), 0.0);
    EXPECT_EQ(weight(3.0, re), 0.0);
    // Both weights fall to zero continuously at r_e.
    EXPECT_NEAR(weight(re * (1 - 1e-9), re), 0.0, 1e-12);
    EXPECT_NEAR(weightGrad(re * (1 - 1e-9), re), 0.0, 1e-8);
}

TEST(Reference, MatchesHandCountedLattice) {
    // With r_e = 2.1 d the support holds, in 2D, 4 neighbours at d, 4 at
    // sqrt(2) d and 4 at 2 d (the next shell, sqrt(5) d = 2.24 d, is
    // outside); in 3D 6 at d, 12 at sqrt(2) d, 8 at sqrt(3) d and 6 at 2 d.
    const double d = 0.005, re = 2.1 * d;
    const std::vector<std::pair<int, double>> shells =
        kDim == 2 ? std::vector<std::pair<int, double>>{{4, 1.0}, {4, std::sqrt(2.0)}, {4, 2.0}}
                  : std::vector<std::pair<int, double>>{{6, 1.0}, {12, std::sqrt(2.0)}, {8, std::sqrt(3.0)}, {6, 2.0}};
    double n0 = 0, n0g = 0, r2w = 0;
    for (const auto& [count, r] : shells) {
        const double x = r * d;
        n0 += count * (re / x + x / re - 2);
        n0g += count * (re / x - x / re);
        r2w += count * x * x * (re / x + x / re - 2);
    }
    const Reference ref = referenceValues(d, re);
    EXPECT_NEAR(ref.n0, n0, 1e-12 * n0);
    EXPECT_NEAR(ref.n0Grad, n0g, 1e-12 * n0g);
    EXPECT_NEAR(ref.lambda0, r2w / n0, 1e-12 * ref.lambda0);
}

TEST(Eos, ClampsBelowReference) {
    const double n0 = 6.5, c = 15.0, rho0 = 1000.0;
    EXPECT_EQ(eosPressure(n0, n0, c, rho0), 0.0);
    EXPECT_EQ(eosPressure(0.9 * n0, n0, c, rho0), 0.0);
    EXPECT_EQ(eosPressure(0.0, n0, c, rho0), 0.0);
    // 1% compression: P = c^2 rho0 0.01.
    EXPECT_NEAR(eosPressure(1.01 * n0, n0, c, rho0), c * c * rho0 * 0.01, 1e-9);
}

TEST(Weights, PairWeightsAgreeWithFormulas) {
    const double re = 0.0105;
    for (const GradientWeight g : {GradientWeight::paper, GradientWeight::wendland}) {
        const PairKernel k(re, g);
        for (double r : {0.001, 0.005, 0.0071, 0.01, 0.0104999, 0.0105, 0.02}) {
            const PairWeights pw = k.both(r * r);
            const double grad = weightGrad(r, re, g) / (r * r);
            EXPECT_NEAR(pw.w, weight(r, re), 1e-12 * (1 + weight(r, re)));
            EXPECT_NEAR(k.w(r * r), weight(r, re), 1e-12 * (1 + weight(r, re)));
            EXPECT_NEAR(pw.gradOverR2, grad, 1e-9 * (1 + grad)) << "r " << r;
            EXPECT_EQ(k.gradOverR2(r * r), pw.gradOverR2) << "r " << r;
        }
    }
}

// Wendland's C2 kernel of support r_e, W(q) = (1 - q)^4 (1 + 4q): its
// -W'(r)/r is 20/r_e^2 (1 - q)^3, the MPS weight w_grad/r^2 up to that factor.
TEST(Weights, WendlandWeightIsTheKernelsGradient) {
    const double re = 0.0105;
    const auto W = [re](double r) { const double q = r / re; return std::pow(1 - q, 4) * (1 + 4 * q); };
    for (double r : {0.0005, 0.003, 0.0071, 0.01}) {
        const double h = 1e-7, dW = (W(r + h) - W(r - h)) / (2 * h);
        EXPECT_NEAR(-dW / r * re * re / 20.0, weightGrad(r, re, GradientWeight::wendland) / (r * r), 1e-6) << "r " << r;
    }
}

// The packed weights of a run of pairs carry the bits of PairKernel::both,
// pair by pair, in 2D and 3D: runs of even and odd length, partners inside
// and beyond r_e.
TEST(Weights, PackedRunEqualsOnePairAtATime) {
    const double re = 0.0105;
    for (const GradientWeight weight : {GradientWeight::paper, GradientWeight::wendland}) {
        const PairKernel k(re, weight);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(-1.3 * re, 1.3 * re);
        std::vector<Vec> pos(40);
        for (auto& p : pos)
            for (int a = 0; a < kDim; ++a) p[a] = 0.5 + u(rng);
        std::vector<std::uint32_t> idx;
        for (std::uint32_t j = 1; j < pos.size(); ++j) idx.push_back(j);
        for (std::uint32_t s0 : {0u, 3u}) {
            for (std::uint32_t s1 : {s0 + 1, s0 + 6, s0 + 7, static_cast<std::uint32_t>(idx.size())}) {
                std::vector<double> w(idx.size()), g(idx.size());
                bothWeights(pos.data(), idx.data(), 0, s0, s1, k, w.data(), g.data());
                for (std::uint32_t s = s0; s < s1; ++s) {
                    const PairWeights pw = k.both((pos[idx[s]] - pos[0]).squaredNorm());
                    EXPECT_EQ(std::memcmp(&w[s - s0], &pw.w, sizeof(double)), 0) << "w, pair " << s;
                    // Stored by the density pass in 2D, computed again where used in 3D: the same bits either way.
                    const double grad = kStoredGradWeights ? g[s] : GradWeights{nullptr, pos.data(), k}(0, idx[s], s);
                    EXPECT_EQ(std::memcmp(&grad, &pw.gradOverR2, sizeof(double)), 0) << "grad, pair " << s;
                }
            }
        }
    }
}

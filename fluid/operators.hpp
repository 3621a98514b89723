#pragma once
// The MPS particle-interaction operators (paper eqs. 3, 4, 8) for every
// particle at once, over the half-pair list: each pair's weight is computed
// once and its term added to both particles (the density term is symmetric,
// the gradient and Laplacian terms antisymmetric). The list may hold pairs
// beyond r_e: the weights cut them.
#include <cmath>
#include <vector>

#include "fluid/kernels.hpp"
#include "fluid/pair_sums.hpp"
#include "fluid/pair_weights.hpp"

namespace emps {

// The operators' last argument, finish(i, value), runs once per particle with
// its value, inside the operator's parallel region (pair_sums.hpp). The
// arrays that a finish may write (positions, velocities) are not __restrict.
// n_i = sum_j w(|r_j - r_i|). With kStoredGradWeights, also stores for each
// pair s gradFactor[s] = w_grad(|r_ij|) / |r_ij|^2 (0 beyond r_e), which the
// pressure gradient at the same positions reuses instead of a second square
// root (GradWeights).
template <class G = NoFinish>
void numberDensities(const PairList& pl, const Vec* __restrict pos, const PairKernel k, std::vector<double>& n,
                     std::vector<double>& gradFactor, PairSums<double>& sums, G finish = {}) {
    // Inside a region, already sized (Solver::prepareSums): no write.
    if constexpr (kStoredGradWeights) gradFactor.resize(pl.index.size());
    double* __restrict gf = gradFactor.data();
    const std::uint32_t* idx = pl.index.data();
    sums.run(
        pl, n, 0.0,
        [](std::uint32_t, std::uint32_t, std::uint32_t, double w, double& ni, double& nj) {
            ni += w;
            nj += w;
        },
        finish,
        [=](std::uint32_t i, std::uint32_t s0, std::uint32_t s1, double* w) { bothWeights(pos, idx, i, s0, s1, k, w, gf); });
}

// <grad P>_i = dim / n0_grad sum_j (P_j + P_i) (r_j - r_i) / |r_j - r_i|^2 w_grad(|r_j - r_i|),
// with the weights of numberDensities at the same positions (gw), summed over
// the pairs with at least one active particle (the others' totals are not used).
template <class G = NoFinish>
void pressureGradients(const PairList& pl, const Vec* pos, const double* __restrict P, const GradWeights gw,
                       const std::uint8_t* __restrict active, const Reference& ref, std::vector<Vec>& grad,
                       PairSums<Vec>& sums, G finish = {}) {
    const double c = kDim / ref.n0Grad;
    sums.run(pl, grad, Vec::Zero(), [=](std::uint32_t i, std::uint32_t j, std::uint32_t s, Vec& gi, Vec& gj) {
        if (!(active[i] | active[j])) return;
        const Vec t = (c * (P[j] + P[i]) * gw(i, j, s)) * (pos[j] - pos[i]);
        gi += t;
        gj -= t;
    }, finish);
}

// The same with the pair coefficient D / N instead of D / n0_grad: N the
// mean of the pair's norms where both are active, else the active one's
// (LoadOptions::renormalized). Still antisymmetric: a solid takes the exact
// reaction of its pairs.
template <class G = NoFinish>
void renormalizedPressureGradients(const PairList& pl, const Vec* pos, const double* __restrict P,
                                   const GradWeights gw, const std::uint8_t* __restrict active,
                                   const double* __restrict norm, std::vector<Vec>& grad, PairSums<Vec>& sums,
                                   G finish = {}) {
    sums.run(pl, grad, Vec::Zero(), [=](std::uint32_t i, std::uint32_t j, std::uint32_t s, Vec& gi, Vec& gj) {
        if (!(active[i] | active[j])) return;
        const double n = active[i] & active[j] ? 0.5 * (norm[i] + norm[j]) : active[i] ? norm[i] : norm[j];
        const Vec t = (kDim / n * (P[j] + P[i]) * gw(i, j, s)) * (pos[j] - pos[i]);
        gi += t;
        gj -= t;
    }, finish);
}

// <lap u>_i = 2 dim / (lambda0 n0) sum_j (u_j - u_i) w(|r_j - r_i|), over the
// pairs with at least one active particle.
template <class G = NoFinish>
void laplacians(const PairList& pl, const Vec* pos, const Vec* u,
                const std::uint8_t* __restrict active, const Reference& ref, double re, std::vector<Vec>& lap,
                PairSums<Vec>& sums, G finish = {}) {
    const double c = 2.0 * kDim / (ref.lambda0 * ref.n0);
    const PairKernel k(re);
    sums.run(pl, lap, Vec::Zero(), [=](std::uint32_t i, std::uint32_t j, std::uint32_t, Vec& li, Vec& lj) {
        if (!(active[i] | active[j])) return;
        const double w = k.w((pos[j] - pos[i]).squaredNorm());
        const Vec t = (c * w) * (u[j] - u[i]);
        li += t;
        lj -= t;
    }, finish);
}

}  // namespace emps

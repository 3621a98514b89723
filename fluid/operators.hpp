#pragma once
// The MPS particle-interaction operators at particle i over its neighbour row
// (paper eqs. 3, 4, 8). Rows may hold pairs beyond r_e: the weights cut them.
// Fields come as restrict pointers so that the stores into gradFactor do not
// force the compiler to reload every field's address on each pair.
#include <cmath>
#include <vector>

#include "fluid/kernels.hpp"
#include "fluid/neighbours.hpp"

namespace emps {

// n_i = sum_j w(|r_j - r_i|). Also stores, for each pair s of the row,
// gradFactor[s] = w_grad(|r_ij|) / |r_ij|^2 (0 beyond r_e), which the pressure
// gradient at the same positions reuses instead of a second square root.
inline double numberDensityAt(std::size_t i, const Vec* __restrict pos, const NeighbourList& nl, double re,
                              double* __restrict gradFactor) {
    const Vec pi = pos[i];
    const std::uint32_t* __restrict idx = nl.index.data();
    double n = 0.0;
    for (std::uint32_t s = nl.offset[i], e = nl.offset[i + 1]; s < e; ++s) {
        const PairWeights pw = pairWeights((pos[idx[s]] - pi).squaredNorm(), re);
        n += pw.w;
        gradFactor[s] = pw.gradOverR2;
    }
    return n;
}

// <grad P>_i = dim / n0_grad sum_j (P_j + P_i) (r_j - r_i) / |r_j - r_i|^2 w_grad(|r_j - r_i|),
// with gradFactor from numberDensityAt at the same positions.
inline Vec pressureGradientAt(std::size_t i, const Vec* __restrict pos, const double* __restrict P,
                              const NeighbourList& nl, const double* __restrict gradFactor, const Reference& ref) {
    const Vec pi = pos[i];
    const double Pi = P[i];
    const std::uint32_t* __restrict idx = nl.index.data();
    Vec g = Vec::Zero();
    for (std::uint32_t s = nl.offset[i], e = nl.offset[i + 1]; s < e; ++s) {
        const std::uint32_t j = idx[s];
        g += ((P[j] + Pi) * gradFactor[s]) * (pos[j] - pi);
    }
    return (kDim / ref.n0Grad) * g;
}

// <lap u>_i = 2 dim / (lambda0 n0) sum_j (u_j - u_i) w(|r_j - r_i|)
inline Vec laplacianAt(std::size_t i, const Vec* __restrict pos, const Vec* __restrict u, const NeighbourList& nl,
                       const Reference& ref, double re) {
    const Vec pi = pos[i], ui = u[i];
    const std::uint32_t* __restrict idx = nl.index.data();
    Vec lap = Vec::Zero();
    for (std::uint32_t s = nl.offset[i], e = nl.offset[i + 1]; s < e; ++s) {
        const std::uint32_t j = idx[s];
        lap += (u[j] - ui) * pairWeights((pos[j] - pi).squaredNorm(), re).w;
    }
    return (2.0 * kDim / (ref.lambda0 * ref.n0)) * lap;
}

}  // namespace emps

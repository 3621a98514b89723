#pragma once
// The kernel weights of a run of one row's pairs, two pairs at a time in
// SSE2 registers. Each lane does the operations of PairKernel in the same
// order (no FMA in the build), so the bits are those of one pair at a time.
// The density sum waits on its square roots and divisions, and a packed one
// takes the time of one. The Laplacian does not use them: they would be
// computed for the pairs with no fluid too, which its sum skips.
#include <cstdint>

#include "fluid/dim.hpp"
#include "fluid/kernels.hpp"

#if defined(__SSE2__)
#define EMPS_PACKED_WEIGHTS 1
#include <emmintrin.h>
#endif

namespace emps {

// In 2D the number-density pass stores w_grad / r^2 per pair for the passes
// after it. In 3D, where a particle has three times the pairs, they compute
// it again from the positions: 8 bytes a pair would be a third of a 3D
// particle's memory (docs/benchmarks.md), and the same operations give the
// same bits.
inline constexpr bool kStoredGradWeights = kDim == 2;

namespace detail {
#ifdef EMPS_PACKED_WEIGHTS
// Particle i's position: x and y in one register, z (3D) in both lanes of another.
struct Origin {
    __m128d xy, z;
};
inline Origin origin(const Vec& p) {
    if constexpr (kDim == 3)
        return {_mm_loadu_pd(p.data()), _mm_set1_pd(p[2])};
    else
        return {_mm_loadu_pd(p.data()), _mm_setzero_pd()};
}

// Squared distances from particle i to the partners of pairs s and s + 1,
// summed over the axes in the order of Eigen's squaredNorm.
inline __m128d squaredDistances(const Vec* pos, const std::uint32_t* idx, std::uint32_t s, const Origin& o) {
    const double* p0 = pos[idx[s]].data();
    const double* p1 = pos[idx[s + 1]].data();
    const __m128d d0 = _mm_sub_pd(_mm_loadu_pd(p0), o.xy);
    const __m128d d1 = _mm_sub_pd(_mm_loadu_pd(p1), o.xy);
    const __m128d x = _mm_unpacklo_pd(d0, d1), y = _mm_unpackhi_pd(d0, d1);
    __m128d r2 = _mm_add_pd(_mm_mul_pd(x, x), _mm_mul_pd(y, y));
    if constexpr (kDim == 3) {
        const __m128d z = _mm_sub_pd(_mm_set_pd(p1[2], p0[2]), o.z);
        r2 = _mm_add_pd(r2, _mm_mul_pd(z, z));
    }
    return r2;
}
#endif
}  // namespace detail

// w[s - s0] = w(r_ij) and, with kStoredGradWeights, gradOverR2[s] =
// w_grad(r_ij) / r_ij^2 for s in [s0, s1) (PairKernel::both).
inline void bothWeights(const Vec* pos, const std::uint32_t* idx, std::uint32_t i, std::uint32_t s0,
                        std::uint32_t s1, const PairKernel& k, double* w, double* gradOverR2) {
    std::uint32_t s = s0;
#ifdef EMPS_PACKED_WEIGHTS
    {
        const __m128d one = _mm_set1_pd(1.0), two = _mm_set1_pd(2.0), re = _mm_set1_pd(k.re);
        const __m128d invRe = _mm_set1_pd(k.invRe), re2 = _mm_set1_pd(k.re2);
        const detail::Origin pi = detail::origin(pos[i]);
        for (; s + 2 <= s1; s += 2) {
            const __m128d r2 = detail::squaredDistances(pos, idx, s, pi);
            const __m128d inside = _mm_and_pd(_mm_cmplt_pd(r2, re2), one);
            const __m128d r = _mm_sqrt_pd(r2), q = _mm_div_pd(one, r), a = _mm_mul_pd(re, q), b = _mm_mul_pd(r, invRe);
            _mm_storeu_pd(w + (s - s0), _mm_mul_pd(inside, _mm_sub_pd(_mm_add_pd(a, b), two)));
            if constexpr (kStoredGradWeights) {
                if (k.wendland) {
                    const __m128d u = _mm_sub_pd(one, b);
                    _mm_storeu_pd(gradOverR2 + s, _mm_mul_pd(inside, _mm_mul_pd(_mm_mul_pd(u, u), u)));
                } else {
                    _mm_storeu_pd(gradOverR2 + s, _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(inside, _mm_sub_pd(a, b)), q), q));
                }
            }
        }
    }
#endif
    for (; s < s1; ++s) {
        const PairWeights pw = k.both((pos[idx[s]] - pos[i]).squaredNorm());
        w[s - s0] = pw.w;
        if constexpr (kStoredGradWeights) gradOverR2[s] = pw.gradOverR2;
    }
}

// w_grad(r_ij) / r_ij^2 of pair s at r*, for the passes after the number
// density's (kStoredGradWeights).
struct GradWeights {
    const double* stored;  // by pair, with kStoredGradWeights
    const Vec* pos;
    PairKernel k;
    double operator()(std::uint32_t i, std::uint32_t j, std::uint32_t s) const {
        if constexpr (kStoredGradWeights)
            return stored[s];
        else
            return k.gradOverR2((pos[j] - pos[i]).squaredNorm());
    }
};

}  // namespace emps

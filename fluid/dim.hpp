#pragma once
// The number of space dimensions lives here and nowhere else: a 3D build is a
// second target that changes kDim (and the case files' vector lengths).
#include <Eigen/Core>

namespace emps {

inline constexpr int kDim = EMPS_DIM;
using Vec = Eigen::Matrix<double, kDim, 1>;
using IVec = Eigen::Matrix<int, kDim, 1>;

// Index of the vertical axis (gravity acts along it): z in 2D (x-z plane) and 3D.
inline constexpr int kUp = kDim - 1;

// A vector in the vertical x-z plane (the other axis zero in 3D).
inline Vec planar(double x, double z) {
    Vec v = Vec::Zero();
    v[0] = x;
    v[kUp] = z;
    return v;
}

// Calls f(k) for every integer point k with lo <= k <= hi (inclusive), first axis fastest.
template <class F>
void forEachIndex(const IVec& lo, const IVec& hi, F&& f) {
    for (int a = 0; a < kDim; ++a)
        if (hi[a] < lo[a]) return;
    IVec k = lo;
    while (true) {
        f(k);
        int a = 0;
        while (a < kDim && k[a] == hi[a]) {
            k[a] = lo[a];
            ++a;
        }
        if (a == kDim) return;
        ++k[a];
    }
}

}  // namespace emps

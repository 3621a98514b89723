#include "fluid/kernels.hpp"

#include "fluid/dim.hpp"

namespace emps {

Reference referenceValues(double spacing, double re, GradientWeight g) {
    // Walk every lattice offset in [-K, K]^kDim; K covers the support.
    const int k = static_cast<int>(std::ceil(re / spacing)) + 1;
    double sumW = 0.0, sumWGrad = 0.0, sumR2W = 0.0;
    forEachIndex(IVec::Constant(-k), IVec::Constant(k), [&](const IVec& idx) {
        if (idx.isZero()) return;
        const double r = (idx.cast<double>() * spacing).norm();
        const double w = weight(r, re);
        sumW += w;
        sumWGrad += weightGrad(r, re, g);
        sumR2W += r * r * w;
    });
    return {sumW, sumWGrad, sumR2W / sumW};
}

}  // namespace emps

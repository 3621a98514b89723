// Stability aids beyond the paper's scheme, each a switch in the case file
// (FluidParams::aids) and measured against the plain scheme in docs/stability.md.
// Both run after the correction step on the step's neighbour rows (built at
// r^n with the skin: pairs closer than d now were well inside them).
#include <cmath>

#include "fluid/solver.hpp"

namespace emps {

namespace {
bool isFluid(Kind k) { return k == Kind::Fluid; }
}  // namespace

// Pairs closer than alpha d that still approach get the normal part of their
// relative velocity reversed with restitution e, as in a collision of equal
// masses (fluid-fluid: each takes half) or against a fixed or rigidly moved
// boundary (the fluid particle takes all). Jacobi form: every change is
// computed from the velocities before any is applied, so the result does not
// depend on the order or the thread count. The impulses on block particles
// are not passed to the blocks (they stay small: docs/stability.md).
void Solver::collide() {
    const std::size_t n = p_.size();
    const double lim = prm_.aids.collisionDistance * prm_.spacing, lim2 = lim * lim;
    const double e = prm_.aids.collisionRestitution, dt = prm_.dt;
    delta_.assign(n, Vec::Zero());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        if (!isFluid(p_.kind[i])) continue;
        const Vec pi = p_.pos[i], ui = p_.vel[i];
        Vec du = Vec::Zero();
        for (std::uint32_t s = nl_.offset[i]; s < nl_.offset[i + 1]; ++s) {
            const std::uint32_t j = nl_.index[s];
            if (p_.kind[j] == Kind::Inflow) continue;
            const Vec r = p_.pos[j] - pi;
            const double r2 = r.squaredNorm();
            if (r2 >= lim2 || r2 == 0.0) continue;
            const double dist = std::sqrt(r2);
            const double approach = (ui - p_.vel[j]).dot(r) / dist;  // > 0: closing in
            if (approach <= 0.0) continue;
            const double share = isFluid(p_.kind[j]) ? 0.5 : 1.0;
            du -= share * (1.0 + e) * approach * r / dist;
        }
        delta_[i] = du;
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (isFluid(p_.kind[i])) {
            p_.vel[i] += delta_[i];
            p_.pos[i] += dt * delta_[i];
        }
}

// Shifting after Xu et al. (2009): delta r_i = C U_max dt sum_j (rbar_i / r_ij)^2 (r_i - r_j) / r_ij
// over the pairs within r_e, rbar_i the mean pair distance of the row. It
// pushes particles from crowded towards sparse regions and so dissolves the
// clusters and voids that precede a blow-up. Particles at the free surface
// (n_i < threshold n0, from this step's density) are left where they are: there
// the imbalance is the surface itself.
void Solver::shift() {
    const std::size_t n = p_.size();
    double umax = 0.0;
#pragma omp parallel for schedule(static) reduction(max : umax)
    for (std::size_t i = 0; i < n; ++i)
        if (isFluid(p_.kind[i])) umax = std::max(umax, p_.vel[i].norm());
    const double scale = prm_.aids.shiftingCoefficient * umax * prm_.dt;
    const double re2 = re_ * re_, nSurface = prm_.aids.surfaceThreshold * ref_.n0;
    delta_.assign(n, Vec::Zero());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        if (!isFluid(p_.kind[i]) || p_.numberDensity[i] < nSurface) continue;
        const Vec pi = p_.pos[i];
        double sumR = 0.0;
        int m = 0;
        for (std::uint32_t s = nl_.offset[i]; s < nl_.offset[i + 1]; ++s) {
            const double r2 = (p_.pos[nl_.index[s]] - pi).squaredNorm();
            if (r2 < re2 && r2 > 0.0) sumR += std::sqrt(r2), ++m;
        }
        if (m == 0) continue;
        const double rbar2 = (sumR / m) * (sumR / m);
        Vec d = Vec::Zero();
        for (std::uint32_t s = nl_.offset[i]; s < nl_.offset[i + 1]; ++s) {
            const Vec r = pi - p_.pos[nl_.index[s]];
            const double r2 = r.squaredNorm();
            if (r2 < re2 && r2 > 0.0) d += (rbar2 / r2) * r / std::sqrt(r2);
        }
        delta_[i] = scale * d;
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (isFluid(p_.kind[i])) p_.pos[i] += delta_[i];
}

}  // namespace emps

// The load options of the scheme (docs/scheme.md, "Pressure on solids"):
// a density carried by the continuity equation with a diffusive term, and
// the solids' pressure extrapolated from the water next to them. Both run
// between steps 2 and 3, at r* with u*, in parallel regions of their own.
#include <algorithm>

#include "fluid/solver.hpp"

namespace emps {

// rho_i advances by d(rho)/dt = -rho_i <div u>_i + D_i with
//   <div u>_i = dim / n0_grad sum_j (u_j - u_i) . r_ij w_grad(r_ij) / r_ij^2
// (the gradient operator of eq. 3 in difference form, over water and solid
// partners: a solid's velocity is the wall's) and the diffusion
//   D_i = delta c r_e 2 dim / (lambda0 n0) sum_j psi_ij w(r_ij),
//   psi_ij = (rho_j - rho_i) - rho0 g . r_ij / c^2,
// over water pairs only: the Laplacian of eq. 4 applied to the departure of
// the density from hydrostatic, which diffuses the noise of a summed
// density and leaves a still column's hydrostatic density alone. Then
// P_i = c^2 (rho_i - rho0), clamped at 0 as eq. 9. Optionally, away from
// the free surface (n_i >= surfaceThreshold n0), rho_i relaxes over a time
// tau towards rho0 n_i / n0.
void Solver::continuityDensity() {
    const double dt = prm_.dt, rho0 = prm_.density, c2 = prm_.soundSpeed * prm_.soundSpeed;
    const double divScale = kDim / ref_.n0Grad;
    const double* norm = prm_.loads.renormalized ? gradNorm_.data() : nullptr;
    const double diffScale = prm_.loads.diffusion * prm_.soundSpeed * re_ * 2.0 * kDim / (ref_.lambda0 * ref_.n0);
    const Vec g = prm_.gravity;
    const PairKernel k(re_);
    const Vec* pos = p_.pos.data();
    const Vec* u = startVel_.data();
    const Kind* kind = p_.kind.data();
    double* dr = p_.densityChange.data();
    const GradWeights gw = gradWeights();
    const double relax = prm_.loads.relaxation > 0 ? dt / prm_.loads.relaxation : 0.0, n0 = ref_.n0;
    const double nSurface = prm_.aids.surfaceThreshold * n0;
    const double* n = p_.numberDensity.data();
    loadSums_.run(
        pl_, loadTotals_, TwoSums::Zero(),
        [=](std::uint32_t i, std::uint32_t j, std::uint32_t s, TwoSums& ti, TwoSums& tj) {
            const bool wi = isWater(kind[i]), wj = isWater(kind[j]);
            if (!(wi || wj)) return;
            const Vec r = pos[j] - pos[i];
            const double div = (u[j] - u[i]).dot(r) * gw(i, j, s);  // the same for j: both signs flip
            ti[0] += div;
            tj[0] += div;
            if (!(wi && wj)) return;
            const double psi = (dr[j] - dr[i]) - rho0 * g.dot(r) / c2, w = k.w(r.squaredNorm());
            ti[1] += w * psi;
            tj[1] -= w * psi;
        },
        [&](std::uint32_t i, const TwoSums& t) {
            if (!isWater(kind[i])) return;
            const double div = (norm ? kDim / norm[i] : divScale) * t[0];
            dr[i] += dt * (-(rho0 + dr[i]) * div + diffScale * t[1]);
            if (relax > 0 && n[i] >= nSurface) dr[i] += relax * (rho0 * (n[i] / n0 - 1.0) - dr[i]);
            p_.pressure[i] = std::max(0.0, c2 * dr[i]);
        });
}

// A wall or block particle takes the pressure of the water within r_e of it,
// each water particle's pressure carried to it hydrostatically:
//   P_w = sum_f w(r_wf) (P_f + rho0 g . (r_w - r_f)) / sum_f w(r_wf)
// (Adami, Hu & Adams 2012, without the wall's acceleration), clamped at 0.
// A solid with no water in reach keeps pressure 0.
void Solver::extrapolateWallPressure() {
    const double rho0 = prm_.density;
    const Vec g = prm_.gravity;
    const PairKernel k(re_);
    const Vec* pos = p_.pos.data();
    const Kind* kind = p_.kind.data();
    const double* P = p_.pressure.data();
    loadSums_.run(
        pl_, loadTotals_, TwoSums::Zero(),
        [=](std::uint32_t i, std::uint32_t j, std::uint32_t, TwoSums& ti, TwoSums& tj) {
            const bool si = isBoundary(kind[i]) && isWater(kind[j]), sj = isBoundary(kind[j]) && isWater(kind[i]);
            if (!(si || sj)) return;
            const Vec r = pos[i] - pos[j];
            const double w = k.w(r.squaredNorm());
            if (si) ti += TwoSums(w * (P[j] + rho0 * g.dot(r)), w);
            if (sj) tj += TwoSums(w * (P[i] - rho0 * g.dot(r)), w);
        },
        [&](std::uint32_t i, const TwoSums& t) {
            if (isBoundary(kind[i]) && needs_[i]) p_.pressure[i] = t[1] > 0 ? std::max(0.0, t[0] / t[1]) : 0.0;
        });
}

// N_i = sum_j w_grad(r_ij) over all partners within r_e, at r* (from the
// factors of the number-density pass), at least n0_grad: a particle with
// fewer partners than the lattice's (at a free surface, in a splash) keeps
// the paper's factor, which its deficient sum would inflate until a splash
// particle is thrown out of the scene (docs/validation.md).
void Solver::gradientNorms() {
    const Vec* pos = p_.pos.data();
    const GradWeights gw = gradWeights();
    scalarSums_.run(
        pl_, gradNorm_, 0.0,
        [=](std::uint32_t i, std::uint32_t j, std::uint32_t s, double& ni, double& nj) {
            const double w = gw(i, j, s) * (pos[j] - pos[i]).squaredNorm();
            ni += w;
            nj += w;
        },
        [&](std::uint32_t, double& n) {
            n = std::max(n, ref_.n0Grad);
        });
}

}  // namespace emps

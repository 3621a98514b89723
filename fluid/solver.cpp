#include "fluid/solver.hpp"

#include "fluid/operators.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "fluid/parallel.hpp"

namespace emps {

namespace {
bool integrates(Kind k) { return k == Kind::Fluid; }
// Fluid in the wide sense: particles that move through the fixed boundaries.
bool moves(Kind k) { return k == Kind::Fluid || k == Kind::Inflow; }
}  // namespace

Solver::Solver(const FluidParams& params, Particles particles, const Box& domain)
    : prm_(params), p_(std::move(particles)), domain_(domain) {
    if (!(prm_.spacing > 0.0) || !(prm_.dt > 0.0)) throw std::invalid_argument("spacing and dt must be > 0");
    re_ = prm_.influenceRatio * prm_.spacing;
    ref_ = referenceValues(prm_.spacing, re_);
    grid_.cell = re_ * (1.0 + prm_.skin);
    grid_.origin = domain_.lo - Vec::Constant(grid_.cell);
    for (int a = 0; a < kDim; ++a)
        grid_.cells[a] = static_cast<int>(std::ceil((domain_.hi[a] - domain_.lo[a]) / grid_.cell)) + 2;
}

void Solver::buildLists() {
    const std::size_t n = p_.size();
    // Sorted by cell every step: each particle's candidates are then a few
    // contiguous runs of memory (cache locality), and the sort costs a copy.
    cells_.build(grid_, p_.pos);
    p_.permute(cells_.sorted);
    cells_.adoptSortedOrder();
    // Wall and block particles with no moving fluid in the adjacent cells are
    // out of reach of every fluid particle this step: they get no row.
    const std::size_t nCells = cells_.cellStart.size() - 1;
    wet_.assign(nCells, 0);
    for (std::size_t i = 0; i < n; ++i)
        if (moves(p_.kind[i])) wet_[cells_.cellOf[i]] = 1;
    needs_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        const Kind k = p_.kind[i];
        bool need = moves(k) || (!prm_.skipDryWalls && k != Kind::Dummy);
        if (!need && (k == Kind::Wall || k == Kind::Block)) {
            const IVec c = cells_.cellCoord(p_.pos[i]);
            forEachIndex((c.array() - 1).max(0).matrix(), (c.array() + 1).min(grid_.cells.array() - 1).matrix(),
                         [&](const IVec& q) { need = need || wet_[cells_.cellIndex(q)]; });
            if (!need) p_.pressure[i] = p_.numberDensity[i] = 0.0;
        }
        needs_[i] = need ? 1 : 0;
    }
    buildNeighbours(cells_, p_.pos, needs_, grid_.cell, nl_);
    ++rebuilds_;
}

// Step 1a: a_i = nu <lap u>_i + g.
void Solver::viscosityAndGravity() {
    const std::size_t n = p_.size();
    acc_.resize(n);
    const bool viscous = prm_.viscosity > 0.0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        if (!integrates(p_.kind[i])) continue;
        acc_[i] = prm_.gravity;
        if (viscous) acc_[i] += prm_.viscosity * laplacianAt(i, p_.pos.data(), p_.vel.data(), nl_, ref_, re_);
    }
}

// Step 1b: u* = u^n + dt a, r* = r^n + dt u*. Returns the largest |dt u*|.
double Solver::predict() {
    const std::size_t n = p_.size();
    const double dt = prm_.dt;
    double maxMove = 0.0;
#pragma omp parallel for schedule(static) reduction(max : maxMove)
    for (std::size_t i = 0; i < n; ++i) {
        const Kind k = p_.kind[i];
        if (integrates(k)) p_.vel[i] += dt * acc_[i];
        if (integrates(k) || k == Kind::Inflow) {
            p_.pos[i] += dt * p_.vel[i];
            maxMove = std::max(maxMove, dt * p_.vel[i].norm());
        }
    }
    return maxMove;
}

// Step 2: number density and pressure at r* (paper eqs. 8-10).
void Solver::densityAndPressure() {
    const std::size_t n = p_.size();
    gradFactor_.resize(nl_.index.size());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        if (!needs_[i]) continue;
        const double ni = numberDensityAt(i, p_.pos.data(), nl_, re_, gradFactor_.data());
        p_.numberDensity[i] = ni;
        p_.pressure[i] = eosPressure(ni, ref_.n0, prm_.soundSpeed, prm_.density);
    }
}

// Step 3: u^{n+1} = u* - dt/rho0 <grad P>_i,  r^{n+1} = r* + dt (u^{n+1} - u*).
// Every gradient is taken at r* before any particle moves: the correction is
// applied in a second pass (in place it would race with the neighbours' reads).
void Solver::pressureGradientAndCorrect() {
    const std::size_t n = p_.size();
    const double dt = prm_.dt, rho0 = prm_.density;
#pragma omp parallel
    {
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if (integrates(p_.kind[i])) acc_[i] = -dt / rho0 * pressureGradientAt(i, p_.pos.data(), p_.pressure.data(), nl_, gradFactor_.data(), ref_);
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if (integrates(p_.kind[i])) {
                p_.vel[i] += acc_[i];
                p_.pos[i] += dt * acc_[i];
            }
    }
}

// Reaction of the fluid's pair forces on each non-fluid particle j, the exact
// opposite of the pair terms each fluid particle i feels from j (m = rho0 d^dim):
//   viscous, at r^n:  F_j += m nu 2 dim/(lambda0 n0) (u_i - u_j) w(|r_ij|)
//   pressure, at r*:  F_j += m/rho0 dim/n0_grad (P_i + P_j) (r_j - r_i)/|r_ij|^2 w_grad(|r_ij|)
// Scattered from the fluid rows into one buffer per thread, summed in thread
// order: every pair the fluid felt is counted (Dummy included), deterministically.
void Solver::forcesOnBoundary(bool viscousPart) {
    const std::size_t n = p_.size();
    if (viscousPart) force_.assign(n, Vec::Zero());
    if (viscousPart && !(prm_.viscosity > 0.0)) return;
    const double vol = std::pow(prm_.spacing, kDim);
    const double cP = vol * kDim / ref_.n0Grad;
    const double cV = prm_.density * vol * prm_.viscosity * 2.0 * kDim / (ref_.lambda0 * ref_.n0);
    const int nThreads = threadCount();
    forceScratch_.resize(static_cast<std::size_t>(nThreads));
#pragma omp parallel num_threads(nThreads)
    {
        const int t = threadIndex();
        auto& buf = forceScratch_[static_cast<std::size_t>(t)];
        buf.assign(n, Vec::Zero());
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            if (!integrates(p_.kind[i])) continue;
            const Vec pi = p_.pos[i], ui = p_.vel[i];
            const double Pi = p_.pressure[i];
            for (std::uint32_t s = nl_.offset[i]; s < nl_.offset[i + 1]; ++s) {
                const std::uint32_t j = nl_.index[s];
                if (integrates(p_.kind[j])) continue;
                const Vec rji = p_.pos[j] - pi;
                if (viscousPart)
                    buf[j] += cV * (ui - p_.vel[j]) * weight(rji.norm(), re_);
                else
                    buf[j] += cP * (Pi + p_.pressure[j]) * gradFactor_[s] * rji;
            }
        }
    }
    for (const auto& buf : forceScratch_)
#pragma omp parallel for schedule(static)
        for (std::size_t j = 0; j < n; ++j) force_[j] += buf[j];
}

void Solver::step() {
    buildLists();
    viscosityAndGravity();
    if (prm_.boundaryForces) forcesOnBoundary(true);
    const double maxMove = predict();
    lastMaxMove_ = maxMove;
    // Relative displacement of a pair is at most 2 maxMove; past the skin, search again at r*.
    if (2.0 * maxMove > prm_.skin * re_) {
        cells_.build(grid_, p_.pos);  // no permutation here: u* and a are indexed as now
        buildNeighbours(cells_, p_.pos, needs_, grid_.cell, nl_);
        ++rebuilds_;
    }
    densityAndPressure();
    if (prm_.boundaryForces) forcesOnBoundary(false);
    pressureGradientAndCorrect();
    if (prm_.aids.collision) collide();
    if (prm_.aids.shifting) shift();
    time_ += prm_.dt;
    ++steps_;
}

std::optional<Fault> Solver::check() const {
    // The lowest faulty index wins, so the message does not depend on threads.
    const std::size_t n = p_.size();
    std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad)
    for (std::size_t i = 0; i < n; ++i)
        if (!p_.pos[i].allFinite() || !p_.vel[i].allFinite() || !domain_.contains(p_.pos[i])) bad = std::min(bad, i);
    if (bad < n) {
        const Vec& x = p_.pos[bad];
        if (!x.allFinite() || !p_.vel[bad].allFinite())
            return Fault{fmt::format("non-finite position or velocity of particle {}", p_.id[bad]), bad};
        return Fault{fmt::format("particle {} left the domain at ({:.4g}, {:.4g})", p_.id[bad], x[0], x[kUp]), bad};
    }
    // Velocity CFL: a particle that crosses half a spacing in one step has
    // outrun the pressure that should stop it; the scheme is about to fail.
    if (lastMaxMove_ > kMaxMoveFraction * prm_.spacing)
        return Fault{fmt::format("velocity CFL exceeded: a particle moved {:.3g} d in one step (limit {})",
                                 lastMaxMove_ / prm_.spacing, kMaxMoveFraction),
                     0};
    return wallPenetration();
}

// A fluid particle within one spacing of a dummy particle has gone through the
// wall rows in front of it (in open space the nearest dummy is ~3 d away). The
// rows of the last step hold every such pair (radius 2.3 d), so this costs one
// pass over the pairs; check() makes it every kWallCheckEvery steps.
std::optional<Fault> Solver::wallPenetration() const {
    if (steps_ % kWallCheckEvery != 0 || nl_.rows() != p_.size()) return std::nullopt;
    const std::size_t n = p_.size();
    const double lim2 = prm_.spacing * prm_.spacing;
    std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad)
    for (std::size_t i = 0; i < n; ++i) {
        if (p_.kind[i] != Kind::Fluid) continue;
        for (std::uint32_t s = nl_.offset[i]; s < nl_.offset[i + 1]; ++s) {
            const std::uint32_t j = nl_.index[s];
            if (p_.kind[j] == Kind::Dummy && (p_.pos[j] - p_.pos[i]).squaredNorm() < lim2) bad = std::min(bad, i);
        }
    }
    if (bad == n) return std::nullopt;
    return Fault{fmt::format("particle {} went through a wall: at ({:.4g}, {:.4g}), within one spacing of the dummy "
                             "particles behind the wall rows", p_.id[bad], p_.pos[bad][0], p_.pos[bad][kUp]),
                 bad};
}

}  // namespace emps

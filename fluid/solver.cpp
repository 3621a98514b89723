#include "fluid/solver.hpp"

#include "fluid/operators.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <fmt/format.h>
#include <stdexcept>

#include "fluid/parallel.hpp"

namespace emps {

Solver::Solver(const FluidParams& params, Particles particles, const Box& domain)
    : prm_(params), p_(std::move(particles)), domain_(domain) {
    if (!(prm_.spacing > 0.0) || !(prm_.dt > 0.0)) throw std::invalid_argument("spacing and dt must be > 0");
    res_ = Resolution::of(prm_.spacing, prm_.influenceRatio);
    re_ = res_.re;
    ref_ = referenceValues(prm_.spacing, re_, prm_.loads.gradientWeight);
    grid_.cell = re_ * (1.0 + prm_.skin);
    grid_.origin = domain_.lo - Vec::Constant(grid_.cell);
    for (int a = 0; a < kDim; ++a)
        grid_.cells[a] = static_cast<int>(std::ceil((domain_.hi[a] - domain_.lo[a]) / grid_.cell)) + 2;
}

void Solver::buildLists(const SearchState* given) {
    const std::vector<std::uint8_t>* givenNeeds = given && given->needs.size() == p_.size() ? &given->needs : nullptr;
    const std::size_t n = p_.size();
    // Sorted by cell at every search: each particle's partners are then a few
    // contiguous runs of memory ahead of it (cache locality; a half-pair search).
    cells_.build(grid_, p_.pos);
    p_.permute(cells_.sorted, sortSpare_);
    // A search after the prediction: what the step holds per particle so far
    // (the viscous part of the boundary forces, the starting velocities)
    // follows the particles into their new order.
    auto follow = [&](std::vector<Vec>& v) {
        if (v.size() != n) return;
        forceOrder_.resize(n);
#pragma omp parallel for schedule(static)
        for (std::size_t k = 0; k < n; ++k) forceOrder_[k] = v[cells_.sorted[k]];
        v.swap(forceOrder_);
    };
    follow(force_);
    follow(startVel_);
    // Wall and block particles with no moving fluid in their cell or the
    // adjacent ones are out of reach of every fluid particle this step: they
    // get no pairs.
    const std::size_t nCells = cells_.cellStart.size() - 1;
    wet_.resize(nCells);
    wetSpare_.resize(nCells);
    needs_.resize(n);
    fluid_.resize(n);
    built_.pos.resize(n);
    built_.id.resize(n);
    built_.kind.resize(n);
#pragma omp parallel
    {
#pragma omp for schedule(static)
        for (std::size_t c = 0; c < nCells; ++c)
            wet_[c] = std::any_of(p_.kind.begin() + cells_.cellStart[c], p_.kind.begin() + cells_.cellStart[c + 1], isWater);
        dilateCells(cells_.grid.cells, wet_, wetSpare_);
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            const Kind k = p_.kind[i];
            const bool boundary = isBoundary(k);
            bool need;
            if (givenNeeds) {
                need = (*givenNeeds)[cells_.sorted[i]] != 0;
            } else {
                need = isWater(k) || (!prm_.skipDryWalls && k != Kind::Dummy);
                if (!need && boundary) need = wet_[cells_.cellIndex(cells_.coord[i])] != 0;
            }
            if (!need && boundary) p_.pressure[i] = p_.numberDensity[i] = 0.0;
            needs_[i] = need ? 1 : 0;
            fluid_[i] = isFluid(k) ? 1 : 0;
            built_.pos[i] = p_.pos[i];  // where, and which, the particles are at this search
            built_.id[i] = p_.id[i];
            built_.kind[i] = k;
        }
    }
    if (given && given->reach.size() == p_.size())
        reach_ = given->reach;
    else
        setReach();
    // One skin for all: the radius r_e (1 + skin) itself, not r_e + h + h,
    // which may differ from it in the last bit.
    if (prm_.minSkin < prm_.skin)
        buildPairs(cells_, p_.pos, needs_, re_, reach_, pl_);
    else
        buildPairs(cells_, p_.pos, needs_, grid_.cell, {}, pl_);
    ++rebuilds_;
}

// The pairs of the last search stay complete while no particle has moved more
// than its allowance h from where it was then (a pair closer than r_e now
// was closer than r_e + h_i + h_j then), and while the particles are the same ones
// with the same kinds (the open channel adds, removes and converts them).
bool Solver::sameParticlesAsSearch() const { return built_.id == p_.id && built_.kind == p_.kind; }

namespace {
// An inflow particle released into the flow keeps its pairs: both kinds move
// and need pairs, and only the integration (fluid_) differs.
bool sameRole(Kind a, Kind b) { return a == b || (isWater(a) && isWater(b)); }
}  // namespace

// At the start of every step: the conditions above in one parallel pass. Two
// changes of the open channel keep the pairs: released inflow particles, and
// removed particles (outflow), whose pairs are dropped from the list
// instead of searched again.
bool Solver::reusePairs() {
    // Unless someone else has had the particles, they are those of the search
    // in the same roles, and the correction has measured their distance
    // from it: no pass, and so no fork and join.
    if (!edited_ && endExcess_) return !pastAllowance(*endExcess_);
    const std::size_t n = p_.size();
    if (n < built_.id.size() && !dropRemoved()) return false;
    if (built_.id.size() != n) return false;
    bool same = true, sameKinds = true;
    double m2 = -kHuge;
#pragma omp parallel for schedule(static) reduction(&& : same, sameKinds) reduction(max : m2)
    for (std::size_t i = 0; i < n; ++i) {
        same = same && built_.id[i] == p_.id[i] && sameRole(built_.kind[i], p_.kind[i]);
        sameKinds = sameKinds && built_.kind[i] == p_.kind[i];
        m2 = std::max(m2, (p_.pos[i] - built_.pos[i]).squaredNorm() - reach_[i] * reach_[i]);
    }
    if (!same || pastAllowance(m2)) return false;
    if (!sameKinds) adoptKinds();
    return true;
}

void Solver::adoptKinds() {
    for (std::size_t i = 0; i < p_.size(); ++i) {
        built_.kind[i] = p_.kind[i];
        fluid_[i] = isFluid(p_.kind[i]) ? 1 : 0;
    }
}

// When the particles are those of the search less some, in the same order,
// the removed ones leave the search's record and their rows and pairs leave
// the list (compactPairs); the check that follows compares roles and
// displacements as after any step. The walk is serial, and as short as a pass.
bool Solver::dropRemoved() {
    const std::size_t n = p_.size(), old = built_.id.size();
    newIndex_.resize(old);
    // Up to the first removed particle nothing moves.
    std::size_t i = static_cast<std::size_t>(std::mismatch(p_.id.begin(), p_.id.end(), built_.id.begin()).first - p_.id.begin());
    std::iota(newIndex_.begin(), newIndex_.begin() + static_cast<std::ptrdiff_t>(i), 0u);
    const std::size_t first = i;
    for (std::size_t k = first; k < old; ++k) {
        if (i < n && p_.id[i] == built_.id[k]) {
            newIndex_[k] = static_cast<std::uint32_t>(i);
            ++i;
        } else {
            newIndex_[k] = kGone;
        }
    }
    if (i != n) return false;  // not a removal alone: the search rewrites the record
    // The record's fields side by side, each in place (new index <= old).
    sideBySide(
        [&](auto& field) {
            for (std::size_t k = first; k < old; ++k)
                if (newIndex_[k] != kGone) field[newIndex_[k]] = field[k];
        },
        built_.pos, built_.id, built_.kind, needs_, fluid_, reach_);
    reach_.resize(n);
    built_.pos.resize(n);
    built_.id.resize(n);
    built_.kind.resize(n);
    needs_.resize(n);
    fluid_.resize(n);
    compactPairs(pl_, newIndex_);
    ++compactions_;
    return true;
}

// Each particle's allowance (FluidParams::skin), from its speed at the
// search and the fastest one's in the last prediction.
void Solver::setReach() {
    const std::size_t n = p_.size();
    reach_.resize(n);
    const double hMax = 0.5 * prm_.skin * re_, hMin = 0.5 * prm_.minSkin * re_;
    const double fastest = lastMaxMove_ / prm_.dt;
    const double per = fastest > 0.0 ? prm_.skinLead * hMax / fastest : 0.0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        reach_[i] = prm_.minSkin < prm_.skin ? std::clamp(per * p_.vel[i].norm(), hMin, hMax) : hMax;
}

Solver::SearchState Solver::searchState() const {
    SearchState s;
    s.lastMove = lastMaxMove_;
    if (sameParticlesAsSearch()) s.positions = built_.pos, s.needs = needs_, s.reach = reach_;
    return s;
}

void Solver::resumePairs(const SearchState& search) {
    lastMaxMove_ = search.lastMove;
    if (search.positions.size() != p_.size()) return;  // none saved, or another particle set: the next step searches
    // The particles are still in the cell order of those positions, so the
    // search permutes nothing and finds the pairs that the run had. The needs
    // of dry walls and the allowances are those of the search: the fluid that
    // wetted them may have left since (a compaction keeps the needs), and
    // the particles' speeds have changed (older checkpoints hold neither).
    std::vector<Vec> now = search.positions;
    p_.pos.swap(now);
    const long rebuilds = rebuilds_;
    buildLists(&search);
    rebuilds_ = rebuilds;
    p_.pos.swap(now);
}

// Steps 1a and 1b: a_i = nu <lap u>_i + g, u* = u^n + dt a_i, r* = r^n + dt u*.
// With boundary forces, each non-fluid particle j takes the reaction of its
// fluid pairs' viscous terms, m nu <lap u>_j summed over those pairs
// (m = rho0 d^dim). The prediction of particle i runs as soon as its
// Laplacian is complete, in the viscous sum's parallel region: a pass of its
// own would cost a fork and a join per step.
// Outside a parallel region, or inside one by every thread (step()).
void Solver::viscosityAndPredict() {
    const std::size_t n = p_.size();
    const double nu = prm_.viscosity, dt = prm_.dt;
    // The largest |u*|^2 and squared displacement since the search go to the
    // calling thread's slot.
    auto advance = [&](std::uint32_t i, const Vec& acc, int thread) {
        MoveMax& m = moveMax_[static_cast<std::size_t>(thread)];
        const Kind k = p_.kind[i];
        if (isFluid(k)) p_.vel[i] += dt * acc;
        if (isWater(k)) {
            p_.pos[i] += dt * p_.vel[i];
            m.speed2 = std::max(m.speed2, p_.vel[i].squaredNorm());
        }
        m.shift2 = std::max(m.shift2, (p_.pos[i] - built_.pos[i]).squaredNorm() - reach_[i] * reach_[i]);
    };
    if (nu > 0.0) {
        const double mass = prm_.density * res_.volume;
        laplacians(pl_, p_.pos.data(), p_.vel.data(), fluid_.data(), ref_, re_, pairSum_, vecSums_,
                   [&](std::uint32_t i, const Vec& lap, int thread) {
                       if (!fluid_[i] && prm_.boundaryForces) force_[i] = mass * nu * lap;
                       advance(i, prm_.gravity + nu * lap, thread);
                   });
    } else {
        auto gravityOnly = [&] {
            const int thread = threadIndex();
#pragma omp for schedule(static)
            for (std::size_t i = 0; i < n; ++i) advance(static_cast<std::uint32_t>(i), prm_.gravity, thread);
        };
        if (inParallel()) {
            gravityOnly();  // the loop is shared by the enclosing region's threads
        } else {
#pragma omp parallel
            gravityOnly();
        }
    }
}

Solver::Moves Solver::predictedMoves() const {
    MoveMax all;
    for (const MoveMax& m : moveMax_) {
        all.speed2 = std::max(all.speed2, m.speed2);
        all.shift2 = std::max(all.shift2, m.shift2);
    }
    // A square root per step, not per particle: the same value.
    return {prm_.dt * std::sqrt(all.speed2), all.shift2};
}

// Step 2: number density and pressure at r* (paper eqs. 8-10), for the
// particles that need them (the others keep 0).
// With the load options (outside a parallel region only, step()), the
// water's pressure then comes from its continuity density and the solids'
// from the water next to them.
void Solver::densityAndPressure() {
    const bool continuity = prm_.loads.continuity;
    numberDensities(pl_, p_.pos.data(), kernel(), density_, gradFactor_, scalarSums_, [&](std::uint32_t i, double ni) {
        if (!needs_[i]) return;
        p_.numberDensity[i] = ni;
        if (!(continuity && isWater(p_.kind[i]))) p_.pressure[i] = eosPressure(ni, ref_.n0, prm_.soundSpeed, prm_.density);
    });
    if (prm_.loads.renormalized) gradientNorms();
    if (continuity) continuityDensity();
    if (prm_.loads.extrapolatedWalls) extrapolateWallPressure();
}

PairKernel Solver::kernel() const { return PairKernel(re_, prm_.loads.gradientWeight); }
GradWeights Solver::gradWeights() const { return {gradFactor_.data(), p_.pos.data(), kernel()}; }

// Step 3: u^{n+1} = u* - dt/rho0 <grad P>_i,  r^{n+1} = r* + dt (u^{n+1} - u*).
// Every gradient is taken at r* before any particle moves. With boundary
// forces, each non-fluid particle j takes the reaction of its fluid pairs'
// pressure terms, -d^dim <grad P>_j summed over those pairs. Each particle's
// distance from its position at the search is measured where it is final,
// for the next step's reusePairs.
void Solver::pressureGradientAndCorrect() {
    const double dt = prm_.dt, rho0 = prm_.density, vol = res_.volume;
    auto correct = [&](std::uint32_t i, const Vec& grad, int thread) {
        if (fluid_[i]) {
            const Vec du = -dt / rho0 * grad;
            p_.vel[i] += du;
            p_.pos[i] += dt * du;
        } else if (prm_.boundaryForces) {
            force_[i] -= vol * grad;
        }
        // Stored only when larger: a store every row would chain each row's
        // load to the last one's store.
        const double d2 = (p_.pos[i] - built_.pos[i]).squaredNorm() - reach_[i] * reach_[i];
        double& m = endMax_[static_cast<std::size_t>(thread)].shift2;
        if (d2 > m) m = d2;
    };
    if (prm_.loads.renormalized)
        renormalizedPressureGradients(pl_, p_.pos.data(), p_.pressure.data(), gradWeights(), fluid_.data(),
                                      gradNorm_.data(), pairSum_, vecSums_, correct);
    else
        pressureGradients(pl_, p_.pos.data(), p_.pressure.data(), gradWeights(), fluid_.data(), ref_, pairSum_,
                          vecSums_, correct);
}

// What the sums and the finishes of one step share, set before their
// parallel regions: the per-thread maxima, the boundary forces, the sums'
// sizes and claims.
void Solver::prepareSums() {
    if (prm_.boundaryForces) force_.assign(p_.size(), Vec::Zero());
    moveMax_.assign(static_cast<std::size_t>(threadCount()), MoveMax{});
    endMax_.assign(static_cast<std::size_t>(threadCount()), MoveMax{});
    vecSums_.prepare(pl_, pairSum_);
    scalarSums_.prepare(pl_, density_);
    if constexpr (kStoredGradWeights) gradFactor_.resize(pl_.index.size());  // numberDensities' own resize is then no write
}

// Steps 1-3 in one parallel region while the pairs hold at r*: two barriers
// instead of two forks and joins, which cost about twice as much
// (docs/benchmarks.md). The density needs every pair
// within r_e at r*: past a particle's allowance, every thread leaves the region, and
// the search and steps 2-3 run in regions of their own.
void Solver::step() {
    force_.clear();  // refilled below when asked, so a search after the prediction reorders only this step's viscous part
    startVel_.clear();
    if (!reusePairs()) buildLists();
    if (prm_.loads.continuity) startVel_ = p_.vel;
    prepareSums();
    bool searchDue = false;
    if (prm_.loads.any()) {
        // The load options add passes between steps 2 and 3: each step in a region of its own.
        viscosityAndPredict();
        searchDue = pastAllowance(predictedMoves().sinceSearch);
        if (!searchDue) {
            densityAndPressure();
            pressureGradientAndCorrect();
        }
    } else {
#pragma omp parallel
        {
            viscosityAndPredict();
#pragma omp barrier
            const bool due = pastAllowance(predictedMoves().sinceSearch);  // the same in every thread
            if (!due) {
                // The viscous sum's claims and halos serve the gradient (one
                // set of halos: in 3D they are as large as the totals), made
                // ready while the density is summed.
#pragma omp single nowait
                vecSums_.prepare(pl_, pairSum_, teamSize());
                densityAndPressure();
#pragma omp barrier
                pressureGradientAndCorrect();
            }
#pragma omp master
            searchDue = due;
        }
    }
    lastMaxMove_ = predictedMoves().step;
    if (searchDue) {
        buildLists();
        densityAndPressure();
        pressureGradientAndCorrect();
    }
    double m2 = -kHuge;
    for (const MoveMax& m : endMax_) m2 = std::max(m2, m.shift2);
    endExcess_ = m2;
    if (prm_.aids.collision) collide();
    if (prm_.aids.shifting) shift();
    if (prm_.aids.collision || prm_.aids.shifting) endExcess_.reset();
    edited_ = false;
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
// pairs of the last step hold every such pair (radius 2.3 d), so this costs one
// pass over the pairs; check() makes it every kWallCheckEvery steps.
std::optional<Fault> Solver::wallPenetration() const {
    // After the open channel has added, removed or converted particles, the
    // pairs' indices no longer name the same particles: the next step searches.
    if (steps_ % kWallCheckEvery != 0 || !sameParticlesAsSearch()) return std::nullopt;
    const std::size_t n = p_.size();
    const double lim2 = prm_.spacing * prm_.spacing;
    std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad)
    for (std::size_t i = 0; i < n; ++i) {
        const Kind ki = p_.kind[i];
        if (ki != Kind::Fluid && ki != Kind::Dummy) continue;
        for (std::uint32_t s = pl_.offset[i]; s < pl_.offset[i + 1]; ++s) {
            const std::uint32_t j = pl_.index[s];
            const Kind kj = p_.kind[j];
            const bool crossed = (ki == Kind::Fluid && kj == Kind::Dummy) || (ki == Kind::Dummy && kj == Kind::Fluid);
            if (crossed && (p_.pos[j] - p_.pos[i]).squaredNorm() < lim2) bad = std::min<std::size_t>(bad, ki == Kind::Fluid ? i : j);
        }
    }
    if (bad == n) return std::nullopt;
    return Fault{fmt::format("particle {} went through a wall: at ({:.4g}, {:.4g}), within one spacing of the dummy "
                             "particles behind the wall rows", p_.id[bad], p_.pos[bad][0], p_.pos[bad][kUp]),
                 bad};
}

}  // namespace emps

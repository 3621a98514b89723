#pragma once
// The E-MPS time step (docs/scheme.md). One place states the order of a
// fluid step; sim/simulation.cpp states the coupled step around it.
#include <optional>
#include <string>
#include <vector>

#include "fluid/kernels.hpp"
#include "fluid/neighbours.hpp"
#include "fluid/pair_sums.hpp"
#include "fluid/pair_weights.hpp"
#include "fluid/particles.hpp"
#include "fluid/resolution.hpp"

namespace emps {

struct Box {
    Vec lo;
    Vec hi;
    bool contains(const Vec& p) const { return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all(); }
};

struct StabilityAids {
    // Collision model: fluid pairs closer than collisionDistance d that
    // approach each other exchange momentum with restitution e (walls and
    // blocks as infinite masses).
    bool collision = false;
    double collisionDistance = 0.5;   // fraction of d
    double collisionRestitution = 0.2;
    // Particle shifting (Xu, Stansby & Laurence 2009): fluid particles away
    // from the free surface move by C U_max dt sum_j (rbar/r_ij)^2 e_ij.
    bool shifting = false;
    double shiftingCoefficient = 0.05;  // C
    double surfaceThreshold = 0.97;     // n_i / n0 below this: surface, not shifted
};

// Options beyond the paper's scheme for the pressure on solids (docs/scheme.md).
struct LoadOptions {
    // Density from the particles' number density (the paper's eq. 10), or
    // carried by each particle and advanced by the continuity equation (eq. 1)
    // with a diffusive term of strength delta (delta-SPH kind).
    bool continuity = false;
    double diffusion = 0.1;  // delta
    // Relaxation time (s; 0: off) of the carried density towards the one the
    // particles' number density gives, away from the free surface: without
    // it the carried density drifts from the particles' spacing in flowing
    // water (docs/validation.md, "The carried density drifts").
    double relaxation = 0;
    // Wall and block particles' pressure: their own equation of state (the
    // paper), or extrapolated from the fluid next to them.
    bool extrapolatedWalls = false;
    // The gradient's (and the continuity divergence's) normalization: the
    // paper's fixed D / n0_grad, or D / N_i with N_i = sum_j w_grad(r_ij) of the
    // particle's own neighbourhood (a pair of water particles takes
    // 2D / (N_i + N_j), a water-solid pair the water's), so that a
    // compressed lattice does not make the gradient too large.
    bool renormalized = false;
    // The gradient's (and the divergence's) weight, GradientWeight::wendland
    // instead of the paper's singular one: with it, water under pressure
    // resists a block moving through it far less in proportion to that
    // pressure (docs/validation.md, "A smooth gradient weight").
    GradientWeight gradientWeight = GradientWeight::paper;
    // The options that add passes (the weight only changes a formula).
    bool any() const { return continuity || extrapolatedWalls || renormalized; }
};

struct FluidParams {
    double spacing = 0.0;         // d, m
    double influenceRatio = 2.1;  // r_e / d
    double dt = 0.0;              // s
    double density = 1000.0;      // rho0, kg/m^3
    double viscosity = 0.0;       // nu, m^2/s
    double soundSpeed = 0.0;      // c, m/s
    Vec gravity = Vec::Zero();    // m/s^2
    // The pair {i, j} is listed when closer than r_e + h_i + h_j, h_i the
    // particle's allowance: skin r_e / 2 for the fastest particle, less for
    // the slower in proportion to their speed (so that each would cross its
    // own in skinLead times the time the fastest takes), never below
    // minSkin r_e / 2. The pairs are searched again only when a particle has
    // moved farther than its allowance since the last search (or particles
    // were added, removed or changed kind), so none within r_e is ever
    // missed. minSkin = skin (the default): one skin for all. Below it,
    // still water lists few pairs beyond r_e, while the fastest particles
    // keep a search interval of a few steps (docs/benchmarks.md, "Session 26").
    double skin = 0.2;
    double minSkin = 0.2;
    double skinLead = 1.2;
    // Wall and block particles with no fluid in the adjacent cells get no row
    // (their pressure is 0 either way); false gives every one a row (the plain scheme).
    bool skipDryWalls = true;
    bool boundaryForces = false;  // sum fluid forces on non-fluid particles
    // Stability aids beyond the paper (docs/stability.md), off unless the case turns them on.
    StabilityAids aids;
    LoadOptions loads;
};

// Why a run must stop, found by Solver::check().
struct Fault {
    std::string cause;
    std::size_t particle = 0;
};

class Solver {
public:
    Solver(const FluidParams& params, Particles particles, const Box& domain);

    void step();
    std::optional<Fault> check() const;

    const Particles& particles() const { return p_; }
    // For changes between steps (open channel, blocks, tests): the next step
    // then checks the particles against its pairs in full. Ask for it each
    // time: a reference kept over a step does not mark later changes.
    Particles& editParticles() {
        edited_ = true;
        return p_;
    }
    const FluidParams& params() const { return prm_; }
    const Reference& reference() const { return ref_; }
    const Resolution& resolution() const { return res_; }
    double re() const { return re_; }
    double time() const { return time_; }
    long steps() const { return steps_; }
    // A restart sets the counters that the particles do not carry.
    void setClock(double time, long steps, long rebuilds = 0, long compactions = 0) {
        time_ = time, steps_ = steps, rebuilds_ = rebuilds, compactions_ = compactions;
    }
    // Fluid forces on the boundary particles are summed only in the steps that
    // ask for them (metrics sample a few steps; coupling asks every step).
    void setBoundaryForces(bool on) { prm_.boundaryForces = on; }
    // Force (N per unit width in 2D) exerted by the fluid on each non-fluid
    // particle during the last step; filled only with params.boundaryForces.
    const std::vector<Vec>& boundaryForce() const { return force_; }
    long neighbourRebuilds() const { return rebuilds_; }
    // Steps that dropped removed particles from the pairs instead of searching.
    long pairCompactions() const { return compactions_; }
    // The pairs are reused over steps (Verlet skin). A restart that wants the
    // same pairs as the run it continues saves where the particles were at
    // the last search and which of them needed pairs, and hands that back
    // before the first step (empty when the particles are no longer those of
    // that search).
    struct SearchState {
        std::vector<Vec> positions;
        std::vector<std::uint8_t> needs;  // which particles got rows
        std::vector<double> reach;        // their allowances (m)
        double lastMove = 0.0;            // the last step's largest |dt u*|: the next search's allowances follow it
    };
    SearchState searchState() const;
    void resumePairs(const SearchState& search);

private:
    void buildLists(const SearchState* given = nullptr);
    bool sameParticlesAsSearch() const;
    // A particle has moved farther than its allowance since the search (it
    // may have a partner within r_e that the list lacks): excess is the
    // largest |r - r_search|^2 - h^2 over the particles.
    static bool pastAllowance(double excess) { return excess > 0.0; }
    void setReach();
    bool reusePairs();
    bool dropRemoved();
    void adoptKinds();
    struct Moves {
        double step;         // largest |dt u*| of this prediction
        double sinceSearch;  // largest |r - r_search|^2 - h^2 (pastAllowance)
    };
    void prepareSums();
    void viscosityAndPredict();
    Moves predictedMoves() const;
    void densityAndPressure();
    void pressureGradientAndCorrect();
    PairKernel kernel() const;
    GradWeights gradWeights() const;  // at r*, after densityAndPressure
    std::optional<Fault> wallPenetration() const;
    static constexpr long kWallCheckEvery = 10;
    void collide();  // fluid/stability.cpp
    void shift();
    void continuityDensity();  // fluid/loads.cpp
    void extrapolateWallPressure();
    void gradientNorms();

    FluidParams prm_;
    Particles p_;
    Box domain_;
    Reference ref_;
    Resolution res_;
    double re_ = 0.0;
    double time_ = 0.0;
    long steps_ = 0;
    long rebuilds_ = 0;
    long compactions_ = 0;
    double lastMaxMove_ = 0;  // largest |dt u*| of the last step
    static constexpr double kMaxMoveFraction = 0.5;
    Grid grid_;
    CellList cells_;
    Particles sortSpare_;  // the fields' other buffers for the sort by cell
    PairList pl_;  // radius r_e + h_i + h_j, built where built_ says
    struct Built {
        std::vector<Vec> pos;
        std::vector<std::int64_t> id;
        std::vector<Kind> kind;
    } built_;
    std::vector<std::uint8_t> needs_;
    std::vector<std::uint32_t> newIndex_;  // of each particle of the search after a removal
    std::vector<std::uint8_t> fluid_;  // 1 for the particles that the scheme integrates
    std::vector<std::uint8_t> wet_, wetSpare_;  // per cell: moving fluid in it or around it
    std::vector<double> density_;
    std::vector<double> gradFactor_;  // by pair, with kStoredGradWeights (2D)
    std::vector<double> gradNorm_;  // N_i, with loads.renormalized
    static constexpr double kHuge = 1e300;
    struct alignas(64) MoveMax {  // one per thread, a cache line each
        double speed2 = 0.0, shift2 = -kHuge;
    };
    std::vector<MoveMax> moveMax_;
    std::vector<MoveMax> endMax_;  // the correction's: only shift2
    // Whether the particles were handed out for changes since the last
    // step, and how far, at its end, they were past their allowances
    // (pastAllowance; none: not known, the stability aids moved them after).
    bool edited_ = true;
    std::optional<double> endExcess_;
    std::vector<double> reach_;           // per particle: its allowance h (m)
    std::vector<Vec> pairSum_;  // per-particle sums of the pair terms of the current operator
    std::vector<Vec> delta_;    // stability aids' velocity or position changes
    std::vector<Vec> force_;
    std::vector<Vec> forceOrder_;  // the spare for reordering them (and startVel_) after a search
    std::vector<Vec> startVel_;  // u^n, for the continuity density
    PairSums<double> scalarSums_;
    PairSums<Vec> vecSums_;
    using ShiftSums = Eigen::Matrix<double, kDim + 2, 1>;
    std::vector<ShiftSums> shiftTotals_;
    PairSums<ShiftSums> shiftSums_;
    using TwoSums = Eigen::Matrix<double, 2, 1>;
    std::vector<TwoSums> loadTotals_;
    PairSums<TwoSums> loadSums_;
};

}  // namespace emps

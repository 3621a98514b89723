#pragma once
// Two-way coupling of rigid blocks (rigid/, Bullet) with the E-MPS fluid.
// Each block is a set of Kind::Block particles that move rigidly with it; the
// fluid's pair forces on them, summed per block about its centre of mass, are
// the load Bullet integrates, and Bullet's new pose moves the particles.
// In 2D the blocks move in the x-z plane (rigid::World); in 3D with six
// degrees of freedom (rigid::World3).
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

#include "fluid/particles.hpp"
#include "fluid/solver.hpp"
#include "rigid/world.hpp"

namespace emps {

using RigidWorld = std::conditional_t<kDim == 3, rigid::World3, rigid::World>;
using RigidState = std::conditional_t<kDim == 3, rigid::State3, rigid::State>;
// A block's orientation: its angle in the x-z plane, rad, counter-clockwise
// (2D), or the unit quaternion that turns its own frame into the world's (3D).
using Orientation = std::conditional_t<kDim == 3, rigid::Quat, double>;
// An angular velocity (rad/s) or a torque: about the out-of-plane axis,
// counter-clockwise in the x-z plane (2D, per metre of width), or a vector (3D).
using Spin = std::conditional_t<kDim == 3, rigid::Vec3, double>;
#if EMPS_DIM == 3
inline Orientation upright() { return rigid::Quat::Identity(); }
inline Spin noSpin() { return rigid::Vec3::Zero(); }
#else
inline Orientation upright() { return 0.0; }
inline Spin noSpin() { return 0.0; }
#endif

struct BlockSpec {
    Vec center;             // m
    Vec size;               // along the block's own axes (width, height in 2D), m
    Orientation angle = upright();
    double density = 2300;  // kg/m^3
    double friction = 0.6;
    // While held (before the release time), a towed block moves at this
    // velocity instead of standing still: water flowing past it at -tow,
    // with no channel to settle (docs/validation.md, "A towed block").
    Vec tow = Vec::Zero();  // m/s
};

// Whether p lies inside the block (its rotated rectangle).
bool insideBlock(const BlockSpec& b, const Vec& p);

struct BlockSample {
    double t;
    Vec center;
    Orientation angle;
    Vec velocity;
    Spin angularVelocity;
    Vec force;    // fluid force, N/m (3D: N)
    Spin torque;  // fluid torque about the centre of mass, N m/m (3D: N m)
    bool contact;
    // The water's mean streamwise velocity (m/s) over the block's height in a
    // column 2 d wide one block length upstream of its upstream face, and
    // within r_e above its top over its width; NaN where no water is.
    double approach = kNoWater, top = kNoWater;
    static constexpr double kNoWater = std::numeric_limits<double>::quiet_NaN();
};

class BlockCoupling {
public:
    // fixed: the scene's solid shapes, which Bullet sees as static boxes.
    BlockCoupling(const std::vector<BlockSpec>& blocks, const std::vector<Box>& fixed, double spacing,
                  const Vec& gravity, int substeps, double margin, int solverIterations = 50);
    ~BlockCoupling();
    // Appends every block's particles (a lattice of spacing d filling the block).
    void addParticles(Particles& p);
    // True where p lies inside a block (the initial water leaves them out).
    bool inside(const Vec& p) const;
    // After a fluid step: load from the boundary forces, Bullet step, rigid
    // move. time: the fluid's clock after the step (blocks are held until the
    // release time).
    void afterStep(Particles& p, const std::vector<Vec>& boundaryForce, double dt,
                   double time = std::numeric_limits<double>::infinity());
    // Appends a sample per block (at output times), with the water's velocity next to it.
    void record(double time, const Particles& p);
    // Permeable bed: a block resting on it feels the pore-water pressure under
    // its base (off: the bed is impermeable and no water reaches the base).
    // The depth beside the block is read r_e away from it (re: influence
    // radius, also the reach of the recorded velocity above a block's top).
    void setUplift(bool on, double fluidDensity, double re) { uplift_ = on, fluidDensity_ = fluidDensity, re_ = re; }
    // Blocks stay where they are (loads still summed and recorded) until the
    // fluid's clock passes t: the weakly compressible water starts from zero
    // pressure and needs ~0.2 s of acoustic settling, which is no load a real
    // block ever sees.
    void setReleaseTime(double t) { release_ = t; }
    // Bullet integrates the load low-passed over tau (s; 0: the raw load of
    // each step): an exponential mean of time constant tau, which keeps the
    // impulse the water gives. Why: most of a block's load fluctuation is
    // the weakly compressible water's sound, at frequencies that double with
    // c (docs/validation.md, "A block held under the plunging jet"); its
    // peaks, not the flow, set a resting block creeping. The recorded load
    // stays the raw one.
    void setLoadFilter(double tau) { filter_ = tau; }
    // The load from the pressure on the block's faces instead of the pair
    // forces' reactions: each outer particle's pressure (the solver's,
    // extrapolated from the water; numerics.wall_pressure) carried
    // hydrostatically (with the water's density given to setUplift) to the
    // face d/2 out, times d, along the face's normal.
    // Why: across a receding face the water stands off farther than a
    // spacing, where the pair weight is lower, so the pair forces pass on
    // less than the water's pressure there (docs/validation.md, "The load
    // from the faces' pressure"). The water still feels the pair forces, so
    // the block's load is then no longer their exact reaction.
    void setSurfaceLoad(bool on) { surface_ = on; }

    std::size_t count() const { return specs_.size(); }
    const std::vector<BlockSpec>& specs() const { return specs_; }
    const std::vector<std::vector<BlockSample>>& history() const { return history_; }
    // Per block: the load of the last step (raw, before any filter).
    const std::vector<Vec>& lastForce() const { return force_; }

    // What a checkpoint holds beyond the particles (whose positions follow the bodies).
    struct State {
        std::vector<RigidState> bodies;
        std::vector<Vec> force;
        std::vector<Spin> torque;
        std::vector<std::vector<BlockSample>> history;
        std::vector<Vec> appliedForce;  // the filtered load (equal to force without a filter)
        std::vector<Spin> appliedTorque;
    };
    State state() const;
    void restore(const State& s);

private:
    void place(Particles& p) const;
    void tow(Particles& p, double dt);
    // Per block: the top of the solid under its centre, its extent in x
    // (and in y, 3D), and whether it rests flat on that solid (its base
    // within d/2, tilted < 0.1 rad).
    struct Resting {
        std::vector<double> bed, left, right, front, back;
        std::vector<std::uint8_t> sealed;
    };
    std::vector<RigidState> states() const;
    Resting resting(const std::vector<RigidState>& st) const;
    void addUplift(const Particles& p, const std::vector<RigidState>& st, const Resting& r);
    void addSurfaceLoad(const Particles& p, const std::vector<RigidState>& st, const std::vector<std::uint8_t>& sealed);

    std::vector<BlockSpec> specs_;
    double d_;
    int substeps_;
    std::unique_ptr<RigidWorld> world_;
    std::vector<int> bodies_;
    std::vector<std::vector<Vec>> local_;  // particle offsets in each block's frame
    // Per particle: the faces it lies on, bits 2a and 2a + 1 for the low and
    // high face along the block's axis a (2D: -x, +x, -z, +z).
    std::vector<std::vector<std::uint8_t>> faces_;
    std::vector<std::int64_t> firstId_;
    std::vector<Vec> force_;
    std::vector<Spin> torque_;
    std::vector<Vec> applied_;
    std::vector<Spin> appliedTorque_;
    std::vector<std::vector<BlockSample>> history_;
    std::vector<Box> fixed_;
    bool uplift_ = false, surface_ = false;
    double release_ = 0, filter_ = 0;
    double gravity_, fluidDensity_ = 1000, re_ = 0;
};

}  // namespace emps

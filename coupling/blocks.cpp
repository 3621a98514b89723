#include "coupling/blocks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace emps {

namespace {
// What differs between the planar blocks (2D) and the free ones (3D): the
// rigid world's vectors ((x, z) is the planar world's (x, y); the 3D world
// uses ours), the orientation's action on a vector, the torque and the
// rigid velocity.
#if EMPS_DIM == 3
rigid::Vec3 toRigid(const Vec& v) { return v; }
Vec fromRigid(const rigid::Vec3& v) { return v; }
Orientation orientationOf(const RigidState& s) { return s.orientation; }
Vec rotate(const Vec& v, const Orientation& q) { return q * v; }
Vec unrotate(const Vec& v, const Orientation& q) { return q.conjugate() * v; }
Spin cross(const Vec& r, const Vec& f) { return r.cross(f); }
Vec spinVelocity(const Spin& w, const Vec& r) { return w.cross(r); }
// How far the block's own up axis is tilted from the vertical, rad.
double tilt(const Orientation& q) { return std::acos(std::clamp((q * Vec::UnitZ()).z(), -1.0, 1.0)); }
// The block's half extents in the world along x, y and z: sum_j |R_aj| s_j / 2.
Vec halfExtents(const Vec& size, const Orientation& q) { return 0.5 * (q.toRotationMatrix().cwiseAbs() * size); }
// The pore pressure under a base of size w x l, linear from pl to pr across
// x: its resultant along the base normal and its torque about the centre
// (about y; counter-clockwise in the x-z plane is -y).
void addPorePressure(double pl, double pr, const Vec& size, const Orientation& q, Vec& force, Spin& torque) {
    const double w = size[0], l = size[1];
    force += 0.5 * (pl + pr) * w * l * (q * Vec::UnitZ());
    torque += Spin(0.0, -(pr - pl) * w * w * l / 12.0, 0.0);
}
#else
rigid::Vec2 toRigid(const Vec& v) { return {v[0], v[kUp]}; }
Vec fromRigid(const rigid::Vec2& v) { return planar(v.x(), v.y()); }
Orientation orientationOf(const RigidState& s) { return s.angle; }
// Rotation in the x-z plane, counter-clockwise by a.
Vec rotate(const Vec& v, double a) {
    return planar(std::cos(a) * v[0] - std::sin(a) * v[kUp], std::sin(a) * v[0] + std::cos(a) * v[kUp]);
}
Vec unrotate(const Vec& v, double a) { return rotate(v, -a); }
Spin cross(const Vec& r, const Vec& f) { return r[0] * f[kUp] - r[kUp] * f[0]; }
Vec spinVelocity(double w, const Vec& r) { return planar(-w * r[kUp], w * r[0]); }
double tilt(double a) { return std::abs(a); }
Vec halfExtents(const Vec& size, double a) {
    const double w = size[0], h = size[kUp];
    return planar(0.5 * (std::abs(std::cos(a)) * w + std::abs(std::sin(a)) * h),
                  0.5 * (std::abs(std::cos(a)) * h + std::abs(std::sin(a)) * w));
}
void addPorePressure(double pl, double pr, const Vec& size, double a, Vec& force, Spin& torque) {
    const double w = size[0];
    force += 0.5 * (pl + pr) * w * planar(-std::sin(a), std::cos(a));
    torque += (pr - pl) * w * w / 12.0;
}
#endif
// The uplift model's windows, in spacings d (addUplift says why each).
constexpr double kUpliftWindowWidth = 3;   // columns of fluid averaged beside each side: one column is noisy
constexpr double kUpliftWindowHeight = 2;  // layers above the bed: the pressure nearest the pore water
constexpr double kRestingGap = 0.5;        // a base this close to the bed rests on it (half a lattice step)
constexpr double kRestingTilt = 0.1;       // rad: tilted more, the base no longer seals on the bed
constexpr int kFaces = 2 * kDim;           // of a block, in its own frame: -x, +x (, -y, +y), -z, +z
constexpr int kBaseFace = 2 * kUp;         // -z: the base that rests on a bed
Vec faceNormal(int f) {
    Vec n = Vec::Zero();
    n[f / 2] = f % 2 ? 1.0 : -1.0;
    return n;
}
// The area a face particle stands for: d in 2D (per metre of width), d^2 in 3D.
double faceArea(double d) { return kDim == 3 ? d * d : d; }
}  // namespace

bool insideBlock(const BlockSpec& b, const Vec& p) {
    const Vec q = unrotate(p - b.center, b.angle);
    return (q.array().abs() < 0.5 * b.size.array()).all();
}

BlockCoupling::BlockCoupling(const std::vector<BlockSpec>& blocks, const std::vector<Box>& fixed, double spacing,
                             const Vec& gravity, int substeps, double margin, int solverIterations)
    : specs_(blocks), d_(spacing), substeps_(substeps), fixed_(fixed), gravity_(gravity.norm()) {
    if (substeps < 1) throw std::invalid_argument("rigid substeps must be >= 1");
    world_ = std::make_unique<RigidWorld>(toRigid(gravity), margin, solverIterations);
    for (const auto& b : fixed)
        world_->addBox({toRigid(0.5 * (b.lo + b.hi)), toRigid(b.hi - b.lo), upright(), 0.0, 1.0});
    for (const auto& s : specs_) {
        bodies_.push_back(world_->addBox({toRigid(s.center), toRigid(s.size), s.angle, s.density, s.friction}));
        // Lattice (k + 1/2) d in the block's own frame, centred on its centre.
        std::vector<Vec> pts;
        std::vector<std::uint8_t> faces;
        IVec n;
        for (int a = 0; a < kDim; ++a) n[a] = static_cast<int>(std::lround(s.size[a] / d_));
        forEachIndex(IVec::Zero(), n - IVec::Ones(), [&](const IVec& k) {
            Vec q = Vec::Zero();
            std::uint8_t on = 0;
            for (int a = 0; a < kDim; ++a) {
                q[a] = (k[a] + 0.5) * d_ - 0.5 * s.size[a];
                on |= static_cast<std::uint8_t>((k[a] == 0) << (2 * a) | (k[a] == n[a] - 1) << (2 * a + 1));
            }
            pts.push_back(q);
            faces.push_back(on);
        });
        local_.push_back(std::move(pts));
        faces_.push_back(std::move(faces));
    }
    force_.assign(specs_.size(), Vec::Zero());
    torque_.assign(specs_.size(), noSpin());
    applied_ = force_;
    appliedTorque_ = torque_;
    history_.resize(specs_.size());
}

BlockCoupling::~BlockCoupling() = default;

bool BlockCoupling::inside(const Vec& p) const {
    return std::any_of(specs_.begin(), specs_.end(), [&](const BlockSpec& s) { return insideBlock(s, p); });
}

void BlockCoupling::addParticles(Particles& p) {
    for (std::size_t b = 0; b < specs_.size(); ++b) {
        firstId_.push_back(p.nextId);
        for (const auto& q : local_[b])
            p.add(specs_[b].center + rotate(q, specs_[b].angle), specs_[b].tow, Kind::Block, static_cast<std::int32_t>(b));
    }
}

std::vector<RigidState> BlockCoupling::states() const {
    std::vector<RigidState> st;
    for (int body : bodies_) st.push_back(world_->state(body));
    return st;
}

void BlockCoupling::place(Particles& p) const {
    const std::vector<RigidState> st = states();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::Block) continue;
        const auto b = static_cast<std::size_t>(p.body[i]);
        const Vec r = rotate(local_[b][static_cast<std::size_t>(p.id[i] - firstId_[b])], orientationOf(st[b]));
        p.pos[i] = fromRigid(st[b].center) + r;
        p.vel[i] = fromRigid(st[b].velocity) + spinVelocity(st[b].angularVelocity, r);  // v + omega x r
    }
}

// Held blocks: the towed ones advance by tow dt, at velocity tow.
void BlockCoupling::tow(Particles& p, double dt) {
    bool any = false;
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        if (specs_[b].tow.isZero()) continue;
        RigidState s = world_->state(bodies_[b]);
        s.center += dt * toRigid(specs_[b].tow);
        s.velocity = toRigid(specs_[b].tow);
        world_->setState(bodies_[b], s);
        any = true;
    }
    if (any) place(p);
}

void BlockCoupling::afterStep(Particles& p, const std::vector<Vec>& f, double dt, double time) {
    std::fill(force_.begin(), force_.end(), Vec::Zero());
    std::fill(torque_.begin(), torque_.end(), noSpin());
    const std::vector<RigidState> st = states();
    // Serial sum in particle order: deterministic for any thread count.
    if (!surface_)
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.kind[i] != Kind::Block) continue;
            const auto b = static_cast<std::size_t>(p.body[i]);
            force_[b] += f[i];
            torque_[b] += cross(p.pos[i] - fromRigid(st[b].center), f[i]);
        }
    if (uplift_ || surface_) {
        const Resting r = resting(st);
        if (uplift_) addUplift(p, st, r);
        if (surface_) addSurfaceLoad(p, st, r.sealed);
    }
    // The filter runs while a block is held, so that it is settled at release.
    const double a = filter_ > 0 ? 1.0 - std::exp(-dt / filter_) : 1.0;
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        applied_[b] = a < 1.0 ? Vec(applied_[b] + a * (force_[b] - applied_[b])) : force_[b];
        appliedTorque_[b] = a < 1.0 ? Spin(appliedTorque_[b] + a * (torque_[b] - appliedTorque_[b])) : torque_[b];
    }
    if (time <= release_) {
        tow(p, dt);
        return;
    }
    for (std::size_t b = 0; b < bodies_.size(); ++b) world_->setLoad(bodies_[b], toRigid(applied_[b]), appliedTorque_[b]);
    world_->step(dt, substeps_);
    place(p);
}

BlockCoupling::Resting BlockCoupling::resting(const std::vector<RigidState>& st) const {
    const std::size_t nb = specs_.size();
    Resting r{std::vector<double>(nb, -1e30), std::vector<double>(nb), std::vector<double>(nb),
              std::vector<double>(nb, -1e30), std::vector<double>(nb, 1e30), std::vector<std::uint8_t>(nb, 0)};
    for (std::size_t b = 0; b < nb; ++b) {
        const Vec c = fromRigid(st[b].center);
        const Orientation o = orientationOf(st[b]);
        for (const auto& box : fixed_) {
            bool under = box.lo[0] < c[0] && c[0] < box.hi[0] && box.hi[kUp] <= c[kUp];
            if (kDim == 3) under = under && box.lo[1] < c[1] && c[1] < box.hi[1];
            if (under) r.bed[b] = std::max(r.bed[b], box.hi[kUp]);
        }
        const Vec half = halfExtents(specs_[b].size, o);
        const double base = c[kUp] - half[kUp];
        if (kDim == 3) r.front[b] = c[1] - half[1], r.back[b] = c[1] + half[1];
        r.sealed[b] = tilt(o) < kRestingTilt && base - r.bed[b] < kRestingGap * d_;
        r.left[b] = c[0] - half[0];
        r.right[b] = c[0] + half[0];
    }
    return r;
}

// Uplift on a permeable bed: a block that rests flat on a solid (its base
// within d/2 of the solid's top, tilted less than 0.1 rad) covers pore water
// at the pressure of the water at the bed beside it. That pressure is the mean
// over the fluid particles in a window 3 d wide, r_e away from each side
// (outside the block's kernel support, where the fluid thins) and in the
// lowest 2 d, each particle's pressure carried down to the bed hydrostatically.
// Under the base it is taken linear between the two sides; its resultant
// p_mean w acts along the base normal, with torque (p_R - p_L) w^2 / 12 about
// the centre (in 3D over the base's area, the windows along its extent in
// y, the torque about y). The flow's pressure on the top and sides comes from the
// particles, so fast flow over the block (low pressure on top) lifts it.
// Why the particles' pressure and not a hydrostatic one from the depth: the
// uplift must build up with the fluid's own pressure (a weakly compressible
// column starts at zero pressure; a depth-based uplift threw every block off
// in the first 0.5 s of a run). Once a block lifts or tips, water reaches the
// base as particles instead.
void BlockCoupling::addUplift(const Particles& p, const std::vector<RigidState>& st, const Resting& r) {
    const std::size_t nb = specs_.size();
    const double window = kUpliftWindowWidth * d_, gap = re_;
    const auto &bed = r.bed, &left = r.left, &right = r.right;
    const auto& sealed = r.sealed;
    std::vector<double> count(2 * nb, 0.0), sum(2 * nb, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::Fluid) continue;
        const Vec& x = p.pos[i];
        for (std::size_t b = 0; b < nb; ++b) {
            if (!sealed[b] || x[kUp] < bed[b] || x[kUp] > bed[b] + kUpliftWindowHeight * d_) continue;
            if (kDim == 3 && (x[1] < r.front[b] || x[1] > r.back[b])) continue;
            const double atBed = p.pressure[i] + fluidDensity_ * gravity_ * (x[kUp] - bed[b]);
            if (x[0] > left[b] - gap - window && x[0] < left[b] - gap) count[2 * b] += 1, sum[2 * b] += atBed;
            if (x[0] > right[b] + gap && x[0] < right[b] + gap + window) count[2 * b + 1] += 1, sum[2 * b + 1] += atBed;
        }
    }
    for (std::size_t b = 0; b < nb; ++b) {
        if (!sealed[b]) continue;
        const double pl = count[2 * b] > 0 ? sum[2 * b] / count[2 * b] : 0.0;
        const double pr = count[2 * b + 1] > 0 ? sum[2 * b + 1] / count[2 * b + 1] : 0.0;
        addPorePressure(pl, pr, specs_[b].size, orientationOf(st[b]), force_[b], torque_[b]);
    }
}

// The surface load: -P_face n d per face an outer particle lies on (a corner
// two; 3D: d^2, an edge two, a corner three), P_face = P_i - rho0 g n_z d/2
// from the particle's centre to its face
// (clamped at 0), about the centre of mass. The base of a block resting on a
// bed (Resting::sealed) takes none: no water reaches it as particles, and on
// a permeable bed the uplift gives its pore pressure instead.
void BlockCoupling::addSurfaceLoad(const Particles& p, const std::vector<RigidState>& st,
                                   const std::vector<std::uint8_t>& sealed) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::Block) continue;
        const auto b = static_cast<std::size_t>(p.body[i]);
        const std::uint8_t faces = faces_[b][static_cast<std::size_t>(p.id[i] - firstId_[b])];
        for (int face = 0; face < kFaces; ++face) {
            if (!(faces >> face & 1) || (face == kBaseFace && sealed[b])) continue;
            const Vec n = rotate(faceNormal(face), orientationOf(st[b]));
            const double pf = std::max(0.0, p.pressure[i] - fluidDensity_ * gravity_ * n[kUp] * 0.5 * d_);
            const Vec load = -pf * faceArea(d_) * n;
            force_[b] += load;
            torque_[b] += cross(p.pos[i] + 0.5 * d_ * n - fromRigid(st[b].center), load);
        }
    }
}

BlockCoupling::State BlockCoupling::state() const {
    State s{{}, force_, torque_, history_, applied_, appliedTorque_};
    for (int body : bodies_) s.bodies.push_back(world_->state(body));
    return s;
}

void BlockCoupling::restore(const State& s) {
    if (s.bodies.size() != bodies_.size()) throw std::invalid_argument("checkpoint holds a different number of blocks");
    for (std::size_t b = 0; b < bodies_.size(); ++b) world_->setState(bodies_[b], s.bodies[b]);
    force_ = s.force;
    torque_ = s.torque;
    history_ = s.history;
    // A checkpoint from before the filter: what was applied was the raw load.
    applied_ = s.appliedForce.empty() ? s.force : s.appliedForce;
    appliedTorque_ = s.appliedTorque.empty() ? s.torque : s.appliedTorque;
}

void BlockCoupling::record(double time, const Particles& p) {
    const std::size_t nb = bodies_.size();
    std::vector<double> au(nb, 0), an(nb, 0), tu(nb, 0), tn(nb, 0);
    const std::vector<RigidState> st = states();
    const double reach = re_ > 0 ? re_ : 2 * d_;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!isWater(p.kind[i])) continue;
        const Vec& x = p.pos[i];
        for (std::size_t b = 0; b < nb; ++b) {
            const Vec c = fromRigid(st[b].center);
            // 3D: the water in line with the block across the flow.
            if (kDim == 3 && std::abs(x[1] - c[1]) > 0.5 * specs_[b].size[1]) continue;
            const double w = specs_[b].size[0], h = specs_[b].size[kUp];
            const double left = c[0] - 0.5 * w, base = c[kUp] - 0.5 * h, top = c[kUp] + 0.5 * h;
            if (std::abs(x[0] - (left - w)) < d_ && x[kUp] > base && x[kUp] < top) au[b] += p.vel[i][0], an[b] += 1;
            if (x[0] > left && x[0] < left + w && x[kUp] > top && x[kUp] < top + reach) tu[b] += p.vel[i][0], tn[b] += 1;
        }
    }
    for (std::size_t b = 0; b < nb; ++b) {
        const RigidState& s = st[b];
        BlockSample r{time, fromRigid(s.center), orientationOf(s), fromRigid(s.velocity), s.angularVelocity, force_[b],
                      torque_[b], world_->inContact(bodies_[b])};
        if (an[b] > 0) r.approach = au[b] / an[b];
        if (tn[b] > 0) r.top = tu[b] / tn[b];
        history_[b].push_back(r);
    }
}

}  // namespace emps

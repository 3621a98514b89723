#include "coupling/blocks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace emps {

namespace {
rigid::Vec2 toRigid(const Vec& v) { return {v[0], v[kUp]}; }
Vec fromRigid(const rigid::Vec2& v) { return planar(v.x(), v.y()); }
// Rotation in the x-z plane, counter-clockwise by a.
Vec rotate(const Vec& v, double a) {
    return planar(std::cos(a) * v[0] - std::sin(a) * v[kUp], std::sin(a) * v[0] + std::cos(a) * v[kUp]);
}
double cross(const Vec& r, const Vec& f) { return r[0] * f[kUp] - r[kUp] * f[0]; }
// The uplift model's windows, in spacings d (addUplift says why each).
constexpr double kUpliftWindowWidth = 3;   // columns of fluid averaged beside each side: one column is noisy
constexpr double kUpliftWindowHeight = 2;  // layers above the bed: the pressure nearest the pore water
constexpr double kRestingGap = 0.5;        // a base this close to the bed rests on it (half a lattice step)
constexpr double kRestingTilt = 0.1;       // rad: tilted more, the base no longer seals on the bed
constexpr int kFaces = 4;                  // of a block, in its own frame: -x, +x, -z, +z
constexpr int kBaseFace = 2;               // -z: the base that rests on a bed
Vec faceNormal(int f) { return planar(f == 0 ? -1.0 : f == 1 ? 1.0 : 0.0, f == 2 ? -1.0 : f == 3 ? 1.0 : 0.0); }
}  // namespace

bool insideBlock(const BlockSpec& b, const Vec& p) {
    const Vec q = rotate(p - b.center, -b.angle);
    return std::abs(q[0]) < 0.5 * b.size[0] && std::abs(q[kUp]) < 0.5 * b.size[kUp];
}

BlockCoupling::BlockCoupling(const std::vector<BlockSpec>& blocks, const std::vector<Box>& fixed, double spacing,
                             const Vec& gravity, int substeps, double margin, int solverIterations)
    : specs_(blocks), d_(spacing), substeps_(substeps), fixed_(fixed), gravity_(gravity.norm()) {
    if (substeps < 1) throw std::invalid_argument("rigid substeps must be >= 1");
    world_ = std::make_unique<rigid::World>(toRigid(gravity), margin, solverIterations);
    for (const auto& b : fixed)
        world_->addBox({toRigid(0.5 * (b.lo + b.hi)), toRigid(b.hi - b.lo), 0.0, 0.0, 1.0});
    for (const auto& s : specs_) {
        bodies_.push_back(world_->addBox({toRigid(s.center), toRigid(s.size), s.angle, s.density, s.friction}));
        // Lattice (k + 1/2) d in the block's own frame, centred on its centre.
        std::vector<Vec> pts;
        std::vector<std::uint8_t> faces;
        const int nx = static_cast<int>(std::lround(s.size[0] / d_)), nz = static_cast<int>(std::lround(s.size[kUp] / d_));
        for (int k = 0; k < nz; ++k)
            for (int i = 0; i < nx; ++i) {
                Vec q = Vec::Zero();
                q[0] = (i + 0.5) * d_ - 0.5 * s.size[0];
                q[kUp] = (k + 0.5) * d_ - 0.5 * s.size[kUp];
                pts.push_back(q);
                faces.push_back(static_cast<std::uint8_t>((i == 0) | (i == nx - 1) << 1 | (k == 0) << 2 | (k == nz - 1) << 3));
            }
        local_.push_back(std::move(pts));
        faces_.push_back(std::move(faces));
    }
    force_.assign(specs_.size(), Vec::Zero());
    torque_.assign(specs_.size(), 0.0);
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

void BlockCoupling::place(Particles& p) const {
    std::vector<rigid::State> st;
    for (int body : bodies_) st.push_back(world_->state(body));
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::Block) continue;
        const auto b = static_cast<std::size_t>(p.body[i]);
        const Vec r = rotate(local_[b][static_cast<std::size_t>(p.id[i] - firstId_[b])], st[b].angle);
        p.pos[i] = fromRigid(st[b].center) + r;
        // Rigid velocity v + omega x r, in the plane.
        Vec w = Vec::Zero();
        w[0] = -st[b].angularVelocity * r[kUp];
        w[kUp] = st[b].angularVelocity * r[0];
        p.vel[i] = fromRigid(st[b].velocity) + w;
    }
}

// Held blocks: the towed ones advance by tow dt, at velocity tow.
void BlockCoupling::tow(Particles& p, double dt) {
    bool any = false;
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        if (specs_[b].tow.isZero()) continue;
        rigid::State s = world_->state(bodies_[b]);
        s.center += dt * toRigid(specs_[b].tow);
        s.velocity = toRigid(specs_[b].tow);
        world_->setState(bodies_[b], s);
        any = true;
    }
    if (any) place(p);
}

void BlockCoupling::afterStep(Particles& p, const std::vector<Vec>& f, double dt, double time) {
    std::fill(force_.begin(), force_.end(), Vec::Zero());
    std::fill(torque_.begin(), torque_.end(), 0.0);
    std::vector<rigid::State> st;
    for (int body : bodies_) st.push_back(world_->state(body));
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
        appliedTorque_[b] = a < 1.0 ? appliedTorque_[b] + a * (torque_[b] - appliedTorque_[b]) : torque_[b];
    }
    if (time <= release_) {
        tow(p, dt);
        return;
    }
    for (std::size_t b = 0; b < bodies_.size(); ++b) world_->setLoad(bodies_[b], toRigid(applied_[b]), appliedTorque_[b]);
    world_->step(dt, substeps_);
    place(p);
}

BlockCoupling::Resting BlockCoupling::resting(const std::vector<rigid::State>& st) const {
    const std::size_t nb = specs_.size();
    Resting r{std::vector<double>(nb, -1e30), std::vector<double>(nb), std::vector<double>(nb),
              std::vector<std::uint8_t>(nb, 0)};
    for (std::size_t b = 0; b < nb; ++b) {
        const Vec c = fromRigid(st[b].center);
        const double a = st[b].angle, w = specs_[b].size[0], h = specs_[b].size[kUp];
        for (const auto& box : fixed_)
            if (box.lo[0] < c[0] && c[0] < box.hi[0] && box.hi[kUp] <= c[kUp]) r.bed[b] = std::max(r.bed[b], box.hi[kUp]);
        const double halfW = 0.5 * (std::abs(std::cos(a)) * w + std::abs(std::sin(a)) * h);
        const double base = c[kUp] - 0.5 * (std::abs(std::cos(a)) * h + std::abs(std::sin(a)) * w);
        r.sealed[b] = std::abs(a) < kRestingTilt && base - r.bed[b] < kRestingGap * d_;
        r.left[b] = c[0] - halfW;
        r.right[b] = c[0] + halfW;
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
// the centre. The flow's pressure on the top and sides comes from the
// particles, so fast flow over the block (low pressure on top) lifts it.
// Why the particles' pressure and not a hydrostatic one from the depth: the
// uplift must build up with the fluid's own pressure (a weakly compressible
// column starts at zero pressure; a depth-based uplift threw every block off
// in the first 0.5 s of a run). Once a block lifts or tips, water reaches the
// base as particles instead.
void BlockCoupling::addUplift(const Particles& p, const std::vector<rigid::State>& st, const Resting& r) {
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
            const double atBed = p.pressure[i] + fluidDensity_ * gravity_ * (x[kUp] - bed[b]);
            if (x[0] > left[b] - gap - window && x[0] < left[b] - gap) count[2 * b] += 1, sum[2 * b] += atBed;
            if (x[0] > right[b] + gap && x[0] < right[b] + gap + window) count[2 * b + 1] += 1, sum[2 * b + 1] += atBed;
        }
    }
    for (std::size_t b = 0; b < nb; ++b) {
        if (!sealed[b]) continue;
        const double pl = count[2 * b] > 0 ? sum[2 * b] / count[2 * b] : 0.0;
        const double pr = count[2 * b + 1] > 0 ? sum[2 * b + 1] / count[2 * b + 1] : 0.0;
        const double w = specs_[b].size[0], a = st[b].angle;
        force_[b] += 0.5 * (pl + pr) * w * planar(-std::sin(a), std::cos(a));
        torque_[b] += (pr - pl) * w * w / 12.0;
    }
}

// The surface load: -P_face n d per face an outer particle lies on (a corner
// two), P_face = P_i - rho0 g n_z d/2 from the particle's centre to its face
// (clamped at 0), about the centre of mass. The base of a block resting on a
// bed (Resting::sealed) takes none: no water reaches it as particles, and on
// a permeable bed the uplift gives its pore pressure instead.
void BlockCoupling::addSurfaceLoad(const Particles& p, const std::vector<rigid::State>& st,
                                   const std::vector<std::uint8_t>& sealed) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::Block) continue;
        const auto b = static_cast<std::size_t>(p.body[i]);
        const std::uint8_t faces = faces_[b][static_cast<std::size_t>(p.id[i] - firstId_[b])];
        for (int face = 0; face < kFaces; ++face) {
            if (!(faces >> face & 1) || (face == kBaseFace && sealed[b])) continue;
            const Vec n = rotate(faceNormal(face), st[b].angle);
            const double pf = std::max(0.0, p.pressure[i] - fluidDensity_ * gravity_ * n[kUp] * 0.5 * d_);
            const Vec load = -pf * d_ * n;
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
    std::vector<rigid::State> st;
    for (int body : bodies_) st.push_back(world_->state(body));
    const double reach = re_ > 0 ? re_ : 2 * d_;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!isWater(p.kind[i])) continue;
        const Vec& x = p.pos[i];
        for (std::size_t b = 0; b < nb; ++b) {
            const Vec c = fromRigid(st[b].center);
            const double w = specs_[b].size[0], h = specs_[b].size[kUp];
            const double left = c[0] - 0.5 * w, base = c[kUp] - 0.5 * h, top = c[kUp] + 0.5 * h;
            if (std::abs(x[0] - (left - w)) < d_ && x[kUp] > base && x[kUp] < top) au[b] += p.vel[i][0], an[b] += 1;
            if (x[0] > left && x[0] < left + w && x[kUp] > top && x[kUp] < top + reach) tu[b] += p.vel[i][0], tn[b] += 1;
        }
    }
    for (std::size_t b = 0; b < nb; ++b) {
        const rigid::State& s = st[b];
        BlockSample r{time, fromRigid(s.center), s.angle, fromRigid(s.velocity), s.angularVelocity, force_[b],
                      torque_[b], world_->inContact(bodies_[b])};
        if (an[b] > 0) r.approach = au[b] / an[b];
        if (tn[b] > 0) r.top = tu[b] / tn[b];
        history_[b].push_back(r);
    }
}

}  // namespace emps

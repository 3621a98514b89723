#include "coupling/blocks.hpp"

#include <cmath>
#include <stdexcept>

namespace emps {

namespace {
rigid::Vec2 toRigid(const Vec& v) { return {v[0], v[kUp]}; }
Vec fromRigid(const rigid::Vec2& v) {
    Vec o = Vec::Zero();
    o[0] = v.x();
    o[kUp] = v.y();
    return o;
}
// Rotation in the x-z plane, counter-clockwise by a.
Vec rotate(const Vec& v, double a) {
    Vec o = Vec::Zero();
    o[0] = std::cos(a) * v[0] - std::sin(a) * v[kUp];
    o[kUp] = std::sin(a) * v[0] + std::cos(a) * v[kUp];
    return o;
}
double cross(const Vec& r, const Vec& f) { return r[0] * f[kUp] - r[kUp] * f[0]; }
}  // namespace

BlockCoupling::BlockCoupling(const std::vector<BlockSpec>& blocks, const std::vector<Box>& fixed, double spacing,
                             const Vec& gravity, int substeps, double margin)
    : specs_(blocks), d_(spacing), substeps_(substeps) {
    if (substeps < 1) throw std::invalid_argument("rigid substeps must be >= 1");
    world_ = std::make_unique<rigid::World>(toRigid(gravity), margin);
    for (const auto& b : fixed)
        world_->addBox({toRigid(0.5 * (b.lo + b.hi)), toRigid(b.hi - b.lo), 0.0, 0.0, 1.0});
    for (const auto& s : specs_) {
        bodies_.push_back(world_->addBox({toRigid(s.center), toRigid(s.size), s.angle, s.density, s.friction}));
        // Lattice (k + 1/2) d in the block's own frame, centred on its centre.
        std::vector<Vec> pts;
        const int nx = static_cast<int>(std::lround(s.size[0] / d_)), nz = static_cast<int>(std::lround(s.size[kUp] / d_));
        for (int k = 0; k < nz; ++k)
            for (int i = 0; i < nx; ++i) {
                Vec q = Vec::Zero();
                q[0] = (i + 0.5) * d_ - 0.5 * s.size[0];
                q[kUp] = (k + 0.5) * d_ - 0.5 * s.size[kUp];
                pts.push_back(q);
            }
        local_.push_back(std::move(pts));
    }
    force_.assign(specs_.size(), Vec::Zero());
    torque_.assign(specs_.size(), 0.0);
    history_.resize(specs_.size());
}

BlockCoupling::~BlockCoupling() = default;

bool BlockCoupling::inside(const Vec& p) const {
    for (const auto& s : specs_) {
        const Vec q = rotate(p - s.center, -s.angle);
        if (std::abs(q[0]) < 0.5 * s.size[0] && std::abs(q[kUp]) < 0.5 * s.size[kUp]) return true;
    }
    return false;
}

void BlockCoupling::addParticles(Particles& p) {
    for (std::size_t b = 0; b < specs_.size(); ++b) {
        firstId_.push_back(p.nextId);
        for (const auto& q : local_[b]) p.add(specs_[b].center + rotate(q, specs_[b].angle), Vec::Zero(), Kind::Block, static_cast<std::int32_t>(b));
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

void BlockCoupling::afterStep(Particles& p, const std::vector<Vec>& f, double dt) {
    std::fill(force_.begin(), force_.end(), Vec::Zero());
    std::fill(torque_.begin(), torque_.end(), 0.0);
    std::vector<Vec> centre;
    for (int body : bodies_) centre.push_back(fromRigid(world_->state(body).center));
    // Serial sum in particle order: deterministic for any thread count.
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::Block) continue;
        const auto b = static_cast<std::size_t>(p.body[i]);
        force_[b] += f[i];
        torque_[b] += cross(p.pos[i] - centre[b], f[i]);
    }
    for (std::size_t b = 0; b < bodies_.size(); ++b) world_->setLoad(bodies_[b], toRigid(force_[b]), torque_[b]);
    world_->step(dt, substeps_);
    place(p);
}

BlockCoupling::State BlockCoupling::state() const {
    State s{{}, force_, torque_, history_};
    for (int body : bodies_) s.bodies.push_back(world_->state(body));
    return s;
}

void BlockCoupling::restore(const State& s) {
    if (s.bodies.size() != bodies_.size()) throw std::invalid_argument("checkpoint holds a different number of blocks");
    for (std::size_t b = 0; b < bodies_.size(); ++b) world_->setState(bodies_[b], s.bodies[b]);
    force_ = s.force;
    torque_ = s.torque;
    history_ = s.history;
}

void BlockCoupling::record(double time) {
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        const rigid::State s = world_->state(bodies_[b]);
        history_[b].push_back({time, fromRigid(s.center), s.angle, fromRigid(s.velocity), s.angularVelocity, force_[b],
                               torque_[b], world_->inContact(bodies_[b])});
    }
}

}  // namespace emps

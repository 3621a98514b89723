#include "rigid/world.hpp"

#include <btBulletDynamicsCommon.h>
#include <cmath>
#include <stdexcept>

namespace emps::rigid {

struct World::Impl {
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
    std::vector<std::unique_ptr<btBoxShape>> shapes;
    std::vector<std::unique_ptr<btDefaultMotionState>> motions;
    std::vector<std::unique_ptr<btRigidBody>> bodies;
    std::vector<btVector3> force, torque;
    double margin;
};

World::World(const Vec2& gravity, double margin, int solverIterations) : impl_(std::make_unique<Impl>()) {
    impl_->margin = margin;
    impl_->world.setGravity(btVector3(gravity.x(), gravity.y(), 0));
    impl_->world.getSolverInfo().m_numIterations = solverIterations;
    // Blocks of a few centimetres: Bullet's split impulse keeps penetration
    // recovery from adding energy to resting contacts.
    impl_->world.getSolverInfo().m_splitImpulse = 1;
}

World::~World() {
    for (auto& b : impl_->bodies) impl_->world.removeRigidBody(b.get());
}

int World::addBox(const BoxSpec& s) {
    if (!(s.size.minCoeff() > 0)) throw std::invalid_argument("block size must be > 0");
    // 1 m deep; btBoxShape keeps its margin inside the half extents, so the
    // contact surface is the box itself.
    auto shape = std::make_unique<btBoxShape>(btVector3(0.5 * s.size.x(), 0.5 * s.size.y(), 0.5));
    shape->setMargin(impl_->margin);
    const btScalar mass = s.density * s.size.x() * s.size.y() * 1.0;
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(s.center.x(), s.center.y(), 0));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), s.angle));
    auto motion = std::make_unique<btDefaultMotionState>(t);
    btRigidBody::btRigidBodyConstructionInfo info(mass, motion.get(), shape.get(), inertia);
    info.m_friction = s.friction;
    info.m_restitution = 0;
    auto body = std::make_unique<btRigidBody>(info);
    if (mass > 0) {
        body->setLinearFactor(btVector3(1, 1, 0));
        body->setAngularFactor(btVector3(0, 0, 1));
        // Never put to sleep: the fluid load changes every step, and Bullet's
        // sleeping thresholds (0.8 m/s, 1 rad/s) exceed the motions of interest.
        body->setActivationState(DISABLE_DEACTIVATION);
    }
    impl_->world.addRigidBody(body.get());
    impl_->shapes.push_back(std::move(shape));
    impl_->motions.push_back(std::move(motion));
    impl_->bodies.push_back(std::move(body));
    impl_->force.emplace_back(0, 0, 0);
    impl_->torque.emplace_back(0, 0, 0);
    return static_cast<int>(impl_->bodies.size()) - 1;
}

void World::setLoad(int b, const Vec2& f, double tq) {
    impl_->force.at(static_cast<std::size_t>(b)) = btVector3(f.x(), f.y(), 0);
    impl_->torque.at(static_cast<std::size_t>(b)) = btVector3(0, 0, tq);
}

void World::step(double dt, int substeps) {
    const double h = dt / substeps;
    for (int k = 0; k < substeps; ++k) {
        // Bullet clears applied forces after each internal step: apply per substep.
        for (std::size_t b = 0; b < impl_->bodies.size(); ++b) {
            auto& body = *impl_->bodies[b];
            if (body.getInvMass() == 0) continue;
            body.applyCentralForce(impl_->force[b]);
            body.applyTorque(impl_->torque[b]);
        }
        impl_->world.stepSimulation(h, 0, h);
    }
}

State World::state(int b) const {
    const auto& body = *impl_->bodies.at(static_cast<std::size_t>(b));
    const btTransform& t = body.getCenterOfMassTransform();
    btScalar yaw, pitch, roll;
    t.getRotation().getEulerZYX(yaw, pitch, roll);
    return {Vec2(t.getOrigin().x(), t.getOrigin().y()), static_cast<double>(yaw),
            Vec2(body.getLinearVelocity().x(), body.getLinearVelocity().y()),
            static_cast<double>(body.getAngularVelocity().z())};
}

void World::setState(int b, const State& s) {
    auto& body = *impl_->bodies.at(static_cast<std::size_t>(b));
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(s.center.x(), s.center.y(), 0));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), s.angle));
    body.setCenterOfMassTransform(t);
    body.getMotionState()->setWorldTransform(t);
    body.setInterpolationWorldTransform(t);
    body.setLinearVelocity(btVector3(s.velocity.x(), s.velocity.y(), 0));
    body.setAngularVelocity(btVector3(0, 0, s.angularVelocity));
    body.setInterpolationLinearVelocity(body.getLinearVelocity());
    body.setInterpolationAngularVelocity(body.getAngularVelocity());
    body.clearForces();
}

double World::mass(int b) const {
    const double inv = impl_->bodies.at(static_cast<std::size_t>(b))->getInvMass();
    return inv > 0 ? 1.0 / inv : 0.0;
}

bool World::inContact(int b) const {
    const btCollisionObject* me = impl_->bodies.at(static_cast<std::size_t>(b)).get();
    auto& d = impl_->dispatcher;
    for (int m = 0; m < d.getNumManifolds(); ++m) {
        const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
        if ((pm->getBody0() == me || pm->getBody1() == me) && pm->getNumContacts() > 0) return true;
    }
    return false;
}

int World::size() const { return static_cast<int>(impl_->bodies.size()); }

}  // namespace emps::rigid

#include "rigid/world.hpp"

#include <btBulletDynamicsCommon.h>
#include <cmath>
#include <stdexcept>

namespace emps::rigid {

// What World and World3 share: Bullet's world, its boxes, and the loads that
// each Bullet step applies.
struct Engine {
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

    Engine(const btVector3& gravity, double m, int solverIterations) : margin(m) {
        world.setGravity(gravity);
        world.getSolverInfo().m_numIterations = solverIterations;
        // Blocks of a few centimetres: Bullet's split impulse keeps penetration
        // recovery from adding energy to resting contacts.
        world.getSolverInfo().m_splitImpulse = 1;
    }
    ~Engine() {
        for (auto& b : bodies) world.removeRigidBody(b.get());
    }

    // A box of the given half extents at t; planar: held in Bullet's x-y plane.
    int add(const btVector3& half, const btTransform& t, double mass, double friction, bool planar) {
        // btBoxShape keeps its margin inside the half extents, so the contact
        // surface is the box itself.
        auto shape = std::make_unique<btBoxShape>(half);
        shape->setMargin(margin);
        btVector3 inertia(0, 0, 0);
        if (mass > 0) shape->calculateLocalInertia(mass, inertia);
        auto motion = std::make_unique<btDefaultMotionState>(t);
        btRigidBody::btRigidBodyConstructionInfo info(mass, motion.get(), shape.get(), inertia);
        info.m_friction = friction;
        info.m_restitution = 0;
        auto body = std::make_unique<btRigidBody>(info);
        if (mass > 0) {
            if (planar) {
                body->setLinearFactor(btVector3(1, 1, 0));
                body->setAngularFactor(btVector3(0, 0, 1));
            }
            // Never put to sleep: the fluid load changes every step, and Bullet's
            // sleeping thresholds (0.8 m/s, 1 rad/s) exceed the motions of interest.
            body->setActivationState(DISABLE_DEACTIVATION);
        }
        world.addRigidBody(body.get());
        shapes.push_back(std::move(shape));
        motions.push_back(std::move(motion));
        bodies.push_back(std::move(body));
        force.emplace_back(0, 0, 0);
        torque.emplace_back(0, 0, 0);
        return static_cast<int>(bodies.size()) - 1;
    }

    void step(double dt, int substeps) {
        const double h = dt / substeps;
        for (int k = 0; k < substeps; ++k) {
            // Bullet clears applied forces after each internal step: apply per substep.
            for (std::size_t b = 0; b < bodies.size(); ++b) {
                auto& body = *bodies[b];
                if (body.getInvMass() == 0) continue;
                body.applyCentralForce(force[b]);
                body.applyTorque(torque[b]);
            }
            world.stepSimulation(h, 0, h);
        }
    }

    btRigidBody& body(int b) const { return *bodies.at(static_cast<std::size_t>(b)); }

    void put(int b, const btTransform& t, const btVector3& v, const btVector3& w) {
        auto& bd = body(b);
        bd.setCenterOfMassTransform(t);
        bd.getMotionState()->setWorldTransform(t);
        bd.setInterpolationWorldTransform(t);
        bd.setLinearVelocity(v);
        bd.setAngularVelocity(w);
        bd.setInterpolationLinearVelocity(v);
        bd.setInterpolationAngularVelocity(w);
        bd.clearForces();
    }

    double mass(int b) const {
        const double inv = body(b).getInvMass();
        return inv > 0 ? 1.0 / inv : 0.0;
    }

    bool inContact(int b) const {
        const btCollisionObject* me = &body(b);
        for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
            const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(m);
            if ((pm->getBody0() == me || pm->getBody1() == me) && pm->getNumContacts() > 0) return true;
        }
        return false;
    }
};

namespace {
btTransform planarPose(const Vec2& c, double angle) {
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(c.x(), c.y(), 0));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), angle));
    return t;
}
btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btTransform pose(const Vec3& c, const Quat& q) {
    btTransform t;
    t.setIdentity();
    t.setOrigin(bt(c));
    t.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
    return t;
}
}  // namespace

World::World(const Vec2& gravity, double margin, int solverIterations)
    : engine_(std::make_unique<Engine>(btVector3(gravity.x(), gravity.y(), 0), margin, solverIterations)) {}

World::~World() = default;

int World::addBox(const BoxSpec& s) {
    if (!(s.size.minCoeff() > 0)) throw std::invalid_argument("block size must be > 0");
    // 1 m deep.
    return engine_->add(btVector3(0.5 * s.size.x(), 0.5 * s.size.y(), 0.5), planarPose(s.center, s.angle),
                        s.density * s.size.x() * s.size.y() * 1.0, s.friction, true);
}

void World::setLoad(int b, const Vec2& f, double tq) {
    engine_->force.at(static_cast<std::size_t>(b)) = btVector3(f.x(), f.y(), 0);
    engine_->torque.at(static_cast<std::size_t>(b)) = btVector3(0, 0, tq);
}

void World::step(double dt, int substeps) { engine_->step(dt, substeps); }

State World::state(int b) const {
    const auto& body = engine_->body(b);
    const btTransform& t = body.getCenterOfMassTransform();
    btScalar yaw, pitch, roll;
    t.getRotation().getEulerZYX(yaw, pitch, roll);
    return {Vec2(t.getOrigin().x(), t.getOrigin().y()), static_cast<double>(yaw),
            Vec2(body.getLinearVelocity().x(), body.getLinearVelocity().y()),
            static_cast<double>(body.getAngularVelocity().z())};
}

void World::setState(int b, const State& s) {
    engine_->put(b, planarPose(s.center, s.angle), btVector3(s.velocity.x(), s.velocity.y(), 0),
                 btVector3(0, 0, s.angularVelocity));
}

double World::mass(int b) const { return engine_->mass(b); }
bool World::inContact(int b) const { return engine_->inContact(b); }
int World::size() const { return static_cast<int>(engine_->bodies.size()); }

World3::World3(const Vec3& gravity, double margin, int solverIterations)
    : engine_(std::make_unique<Engine>(bt(gravity), margin, solverIterations)) {}

World3::~World3() = default;

int World3::addBox(const BoxSpec3& s) {
    if (!(s.size.minCoeff() > 0)) throw std::invalid_argument("block size must be > 0");
    if (!(std::abs(s.orientation.norm() - 1.0) < 1e-9)) throw std::invalid_argument("block orientation must be a unit quaternion");
    return engine_->add(bt(0.5 * s.size), pose(s.center, s.orientation), s.density * s.size.prod(), s.friction, false);
}

void World3::setLoad(int b, const Vec3& f, const Vec3& tq) {
    engine_->force.at(static_cast<std::size_t>(b)) = bt(f);
    engine_->torque.at(static_cast<std::size_t>(b)) = bt(tq);
}

void World3::step(double dt, int substeps) { engine_->step(dt, substeps); }

State3 World3::state(int b) const {
    const auto& body = engine_->body(b);
    const btTransform& t = body.getCenterOfMassTransform();
    const btQuaternion q = t.getRotation();
    return {eigen(t.getOrigin()), Quat(q.w(), q.x(), q.y(), q.z()), eigen(body.getLinearVelocity()),
            eigen(body.getAngularVelocity())};
}

void World3::setState(int b, const State3& s) {
    engine_->put(b, pose(s.center, s.orientation), bt(s.velocity), bt(s.angularVelocity));
}

double World3::mass(int b) const { return engine_->mass(b); }
bool World3::inContact(int b) const { return engine_->inContact(b); }
int World3::size() const { return static_cast<int>(engine_->bodies.size()); }

}  // namespace emps::rigid

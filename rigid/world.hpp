#pragma once
// Rigid bed-protection blocks as Bullet bodies moving in the vertical x-z
// plane. The only module that sees Bullet: its API speaks Eigen.
//
// Mapping: our (x, z) is Bullet's (x, y); Bullet's z is the out-of-plane
// axis. Bodies have linear factor (1, 1, 0) and angular factor (0, 0, 1), and
// are 1 m deep, so that masses, forces and torques are per metre of width,
// like the 2D fluid's.
#include <Eigen/Core>
#include <memory>
#include <vector>

namespace emps::rigid {

using Vec2 = Eigen::Vector2d;

struct BoxSpec {
    Vec2 center;             // m
    Vec2 size;               // width, height, m
    double angle = 0;        // rad, counter-clockwise
    double density = 2300;   // kg/m^3; 0 makes a fixed body
    double friction = 0.6;   // Coulomb coefficient (Bullet combines by product)
};

struct State {
    Vec2 center;
    double angle;
    Vec2 velocity;
    double angularVelocity;
};

class World {
public:
    // margin: Bullet's collision margin, m. Bullet's default (0.04 m) is
    // larger than the blocks; it must be small against the block size.
    World(const Vec2& gravity, double margin = 1e-3, int solverIterations = 50);
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    int addBox(const BoxSpec& spec);  // returns the body index
    // External force (N per m width) and torque (N m per m) for the next step.
    void setLoad(int body, const Vec2& force, double torque);
    // Advances dt in `substeps` equal Bullet steps; the load stays constant.
    void step(double dt, int substeps);
    State state(int body) const;
    // Puts a body at a pose and velocity (a restart). Bullet's contact cache
    // (warm-start impulses) is not part of it: see docs/stability.md.
    void setState(int body, const State& s);
    double mass(int body) const;
    bool inContact(int body) const;
    int size() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace emps::rigid

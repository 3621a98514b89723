#pragma once
// Rigid bed-protection blocks as Bullet bodies: World moves them in the
// vertical x-z plane (2D), World3 in space with all six degrees of freedom
// (3D). The only module that sees Bullet: its API speaks Eigen.
//
// World's mapping: our (x, z) is Bullet's (x, y); Bullet's z is the
// out-of-plane axis. Bodies have linear factor (1, 1, 0) and angular factor
// (0, 0, 1), and are 1 m deep, so that masses, forces and torques are per
// metre of width, like the 2D fluid's. World3 uses Bullet's axes as ours.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace emps::rigid {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
struct Engine;  // Bullet's world and bodies (world.cpp)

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
    std::unique_ptr<Engine> engine_;
};

struct BoxSpec3 {
    Vec3 center;                           // m
    Vec3 size;                             // along the box's own x, y, z, m
    Quat orientation = Quat::Identity();   // from the box's frame to the world's
    double density = 2300;                 // kg/m^3; 0 makes a fixed body
    double friction = 0.6;
};

struct State3 {
    Vec3 center;
    Quat orientation;
    Vec3 velocity;
    Vec3 angularVelocity;  // rad/s, world frame
};

// The same in space: masses in kg, forces in N, torques in N m.
class World3 {
public:
    World3(const Vec3& gravity, double margin = 1e-3, int solverIterations = 50);
    ~World3();
    World3(const World3&) = delete;
    World3& operator=(const World3&) = delete;

    int addBox(const BoxSpec3& spec);
    void setLoad(int body, const Vec3& force, const Vec3& torque);
    void step(double dt, int substeps);
    State3 state(int body) const;
    void setState(int body, const State3& s);
    double mass(int body) const;
    bool inContact(int body) const;
    int size() const;

private:
    std::unique_ptr<Engine> engine_;
};

}  // namespace emps::rigid

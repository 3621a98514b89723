#pragma once
// Scenes are built from named solid shapes (boxes) and water bodies on one
// lattice with points at (k + 1/2) d, so a solid face at z = 0 lies half a
// spacing from the nearest wall and fluid particles on either side.
#include <string>
#include <vector>

#include "fluid/particles.hpp"
#include "fluid/solver.hpp"

namespace emps {

struct Shape {
    std::string name;  // "tank.bottom", "channel.step", "sill", ...
    Box box;
};

struct Geometry {
    std::vector<Shape> solids;
    Box open;                 // where fluid may be: open space is this minus the solids
    std::vector<Box> water;   // initial water bodies
    double wallThickness = 0; // of the shapes the builders make, m
};

// A box spanning x0..x1 streamwise, z0..z1 vertically and, in 3D, y0..y1
// across (ignored in 2D).
inline Box spanBox(double x0, double z0, double x1, double z1, double y0, double y1) {
    Vec lo = Vec::Zero(), hi = Vec::Zero();
    lo[0] = x0, lo[kUp] = z0, hi[0] = x1, hi[kUp] = z1;
    if constexpr (kDim == 3) lo[1] = y0, hi[1] = y1;
    return {lo, hi};
}
// The same with no extent across: the x-z plane of a 2D scene.
inline Box planeBox(double x0, double z0, double x1, double z1) { return spanBox(x0, z0, x1, z1, 0.0, 0.0); }

// Solid lattice points within r_e of open space become Wall (they carry a
// pressure), those within r_e of a Wall become Dummy (they complete its
// support), the rest are dropped. Water points inside the open space become Fluid.
Particles buildParticles(const Geometry& g, double spacing, double re);
bool insideSolid(const Geometry& g, const Vec& p);
// How many lattice points buildParticles visits (the solids' and the water
// bodies'), counted without visiting them: a bound on the particles and on
// the builder's memory, for refusing a case that is too large.
double latticePoints(const Geometry& g, double spacing);
// Bounding box of all particles a geometry can hold (solids and open space).
Box extent(const Geometry& g);
// The bed under x0..x1 (x0 = x1: under a point): the top of the highest
// solid there that does not reach the top of the open space (a side or end
// wall does), or the open space's bottom where there is none.
double bedUnder(const Geometry& g, double x0, double x1);

}  // namespace emps

#include "cases/geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_set>
#include <utility>

namespace emps {

namespace {
bool strictlyInside(const Box& b, const Vec& p) {
    return (p.array() > b.lo.array()).all() && (p.array() < b.hi.array()).all();
}

// The first and last k of the lattice points (k + 1/2) d inside b along
// axis a, in double: counting them must not overflow an int.
std::pair<double, double> latticeRange(const Box& b, double d, int a) {
    return {std::ceil(b.lo[a] / d - 0.5 - 1e-9), std::floor(b.hi[a] / d - 0.5 + 1e-9)};
}

// Calls f(point) for every lattice point (k + 1/2) d inside box b.
template <class F>
void forLattice(const Box& b, double d, F&& f) {
    IVec lo, hi;
    for (int a = 0; a < kDim; ++a) {
        const auto [first, last] = latticeRange(b, d, a);
        lo[a] = static_cast<int>(first);
        hi[a] = static_cast<int>(last);
    }
    forEachIndex(lo, hi, [&](const IVec& k) { f(Vec(((k.cast<double>().array() + 0.5) * d).matrix())); });
}

// The lattice point (k + 1/2) d by its k.
using LatticeIndex = std::array<int, kDim>;
LatticeIndex latticeIndex(const Vec& p, double d) {
    LatticeIndex k;
    for (int a = 0; a < kDim; ++a) k[static_cast<std::size_t>(a)] = static_cast<int>(std::lround(p[a] / d - 0.5));
    return k;
}
struct LatticeIndexHash {
    std::size_t operator()(const LatticeIndex& k) const {
        std::size_t h = 0;
        for (int v : k) h = h * 0x9E3779B97F4A7C15ull + static_cast<std::uint32_t>(v);
        return h;
    }
};

bool isOpen(const Geometry& g, const Vec& p) { return strictlyInside(g.open, p) && !insideSolid(g, p); }

template <class Pred>
bool anyWithin(const Vec& p, double d, double re, Pred&& pred) {
    const Box around{p - Vec::Constant(re), p + Vec::Constant(re)};
    bool found = false;
    forLattice(around, d, [&](const Vec& q) {
        if (!found && (q - p).norm() < re && pred(q)) found = true;
    });
    return found;
}
}  // namespace

bool insideSolid(const Geometry& g, const Vec& p) {
    for (const auto& s : g.solids)
        if (strictlyInside(s.box, p)) return true;
    return false;
}

Box extent(const Geometry& g) {
    Box e = g.open;
    for (const auto& s : g.solids) {
        e.lo = e.lo.cwiseMin(s.box.lo);
        e.hi = e.hi.cwiseMax(s.box.hi);
    }
    return e;
}

double bedUnder(const Geometry& g, double x0, double x1) {
    double bed = g.open.lo[kUp];
    const double ceiling = g.open.hi[kUp] - 1e-9;
    for (const auto& s : g.solids)
        if (s.box.lo[0] < x1 && x0 < s.box.hi[0] && s.box.hi[kUp] < ceiling) bed = std::max(bed, s.box.hi[kUp]);
    return bed;
}

double latticePoints(const Geometry& g, double d) {
    auto points = [d](const Box& b) {
        double n = 1;
        for (int a = 0; a < kDim; ++a) {
            const auto [first, last] = latticeRange(b, d, a);
            n *= std::max(0.0, last - first + 1);
        }
        return n;
    };
    double n = 0;
    for (const auto& s : g.solids) n += points(s.box);
    for (const auto& w : g.water) n += points(w);
    return n;
}

Particles buildParticles(const Geometry& g, double d, double re) {
    Particles parts;
    // Wall points first, so dummies can be classified against them.
    std::vector<Vec> solidPts;
    for (const auto& s : g.solids)
        forLattice(s.box, d, [&](const Vec& p) {
            // A point on a face (a height that is an odd multiple of d/2) is
            // not inside the solid: as a dummy it would stand in the open.
            if (!strictlyInside(s.box, p)) return;
            // A point shared by two overlapping shapes is taken once, by the first.
            for (const auto& o : g.solids) {
                if (&o == &s) break;
                if (strictlyInside(o.box, p)) return;
            }
            solidPts.push_back(p);
        });
    // Walls found once each and kept by lattice index: the dummies' test then
    // looks them up instead of asking every neighbour's neighbours for open
    // space (625 tests a point in 2D; a case of 10^6 points took minutes).
    std::vector<std::uint8_t> wall(solidPts.size());
    std::unordered_set<LatticeIndex, LatticeIndexHash> walls;
    for (std::size_t i = 0; i < solidPts.size(); ++i) {
        wall[i] = anyWithin(solidPts[i], d, re, [&](const Vec& x) { return isOpen(g, x); });
        if (wall[i]) walls.insert(latticeIndex(solidPts[i], d));
    }
    // A lattice point is a wall point only if it is a solid point (strictly
    // inside a shape): every such point is in solidPts once.
    auto isWall = [&](const Vec& q) { return walls.count(latticeIndex(q, d)) > 0; };
    for (std::size_t i = 0; i < solidPts.size(); ++i) {
        if (wall[i])
            parts.add(solidPts[i], Vec::Zero(), Kind::Wall);
        else if (anyWithin(solidPts[i], d, re, isWall))
            parts.add(solidPts[i], Vec::Zero(), Kind::Dummy);
    }
    for (const auto& w : g.water)
        forLattice(w, d, [&](const Vec& p) {
            if (isOpen(g, p)) parts.add(p, Vec::Zero(), Kind::Fluid);
        });
    return parts;
}

}  // namespace emps

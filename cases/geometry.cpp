#include "cases/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace emps {

namespace {
bool strictlyInside(const Box& b, const Vec& p) {
    return (p.array() > b.lo.array()).all() && (p.array() < b.hi.array()).all();
}

// Calls f(point) for every lattice point (k + 1/2) d inside box b.
template <class F>
void forLattice(const Box& b, double d, F&& f) {
    IVec lo, hi;
    for (int a = 0; a < kDim; ++a) {
        lo[a] = static_cast<int>(std::ceil(b.lo[a] / d - 0.5 - 1e-9));
        hi[a] = static_cast<int>(std::floor(b.hi[a] / d - 0.5 + 1e-9));
    }
    forEachIndex(lo, hi, [&](const IVec& k) { f(Vec(((k.cast<double>().array() + 0.5) * d).matrix())); });
}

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
    auto isWall = [&](const Vec& q) {
        return insideSolid(g, q) && anyWithin(q, d, re, [&](const Vec& x) { return isOpen(g, x); });
    };
    for (const auto& p : solidPts) {
        if (isWall(p))
            parts.add(p, Vec::Zero(), Kind::Wall);
        else if (anyWithin(p, d, re, isWall))
            parts.add(p, Vec::Zero(), Kind::Dummy);
    }
    for (const auto& w : g.water)
        forLattice(w, d, [&](const Vec& p) {
            if (isOpen(g, p)) parts.add(p, Vec::Zero(), Kind::Fluid);
        });
    return parts;
}

}  // namespace emps

#pragma once
// Random clouds of particles in the unit square and their pair lists, as the
// solver keeps them (sorted by cell), for the neighbour and pair-sum tests.
#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <vector>

#include "fluid/neighbours.hpp"

namespace cloud_test {
using namespace emps;

struct Cloud {
    std::vector<Vec> pos;
    std::vector<std::uint8_t> needs;
};

// n particles at random in the unit square; need(i) says whether particle i
// needs pairs (asked after its position is drawn).
template <class Need>
Cloud randomCloud(std::size_t n, std::mt19937& rng, Need need) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Cloud c;
    for (std::size_t i = 0; i < n; ++i) {
        Vec p;
        for (int a = 0; a < kDim; ++a) p[a] = u(rng);
        c.pos.push_back(p);
        c.needs.push_back(need(i) ? 1 : 0);
    }
    return c;
}

// The radius that holds as many partners in the unit cube as r2 holds in
// the unit square: pi r2^2 = 4/3 pi r^3 in 3D.
inline double radiusLike2D(double r2) { return kDim == 2 ? r2 : std::cbrt(0.75 * r2 * r2); }

// The grid of cells of the given size over the unit square, with a margin.
inline Grid unitSquareGrid(double cell) {
    return {Vec::Constant(-cell), cell, IVec::Constant(static_cast<int>(std::ceil(1.0 / cell)) + 2)};
}

// The list of a search within radius. With sort, the cloud is first put in
// cell order; without, it must be in cell order already.
inline PairList search(Cloud& c, double radius, bool sort = true) {
    CellList cl;
    cl.build(unitSquareGrid(radius), c.pos);
    if (sort) {
        Cloud s;
        for (std::uint32_t k : cl.sorted) s.pos.push_back(c.pos[k]), s.needs.push_back(c.needs[k]);
        c = s;
    } else {
        for (std::size_t k = 0; k < cl.sorted.size(); ++k) EXPECT_EQ(cl.sorted[k], k) << "not in cell order";
    }
    PairList pl;
    buildPairs(cl, c.pos, c.needs, radius, {}, pl);
    return pl;
}
}  // namespace cloud_test

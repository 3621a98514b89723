#include <algorithm>
#include <gtest/gtest.h>
#include <random>

#include "fluid/neighbours.hpp"

using namespace emps;

TEST(Neighbours, MatchBruteForceOnRandomCloud) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const std::size_t n = 3000;
    std::vector<Vec> pos(n);
    for (auto& p : pos)
        for (int a = 0; a < kDim; ++a) p[a] = u(rng);
    std::vector<std::uint8_t> needs(n);
    for (std::size_t i = 0; i < n; ++i) needs[i] = i % 3 != 0;  // some rows not wanted
    const double radius = 0.031;
    CellList cl;
    Grid g{Vec::Constant(-radius), radius, IVec::Constant(static_cast<int>(std::ceil(1.0 / radius)) + 2)};
    cl.build(g, pos);
    NeighbourList nl;
    buildNeighbours(cl, pos, needs, radius, nl);
    ASSERT_EQ(nl.rows(), n);
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::vector<std::uint32_t> brute;
        if (needs[i])
            for (std::size_t j = 0; j < n; ++j)
                if (j != i && (pos[j] - pos[i]).norm() < radius) brute.push_back(static_cast<std::uint32_t>(j));
        std::vector<std::uint32_t> got(nl.index.begin() + nl.offset[i], nl.index.begin() + nl.offset[i + 1]);
        std::sort(got.begin(), got.end());
        ASSERT_EQ(got, brute) << "row " << i;
        pairs += got.size();
    }
    EXPECT_GT(pairs, n);  // the cloud is dense enough that the test compares real rows
}

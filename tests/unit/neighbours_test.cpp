#include <algorithm>
#include <gtest/gtest.h>
#include <random>

#include "fluid/neighbours.hpp"

using namespace emps;

// Every pair within the radius exactly once, in the row of its lower index,
// when either particle needs it; blocks cover the rows and their reach holds
// every partner.
TEST(Neighbours, HalfPairsMatchBruteForceOnRandomCloud) {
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
    std::vector<Vec> p2;
    std::vector<std::uint8_t> n2;
    for (std::uint32_t k : cl.sorted) p2.push_back(pos[k]), n2.push_back(needs[k]);
    pos = p2;
    needs = n2;
    PairList pl;
    buildPairs(cl, pos, needs, radius, pl);
    ASSERT_EQ(pl.rows(), n);
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::vector<std::uint32_t> brute;
        for (std::size_t j = i + 1; j < n; ++j)
            if ((needs[i] || needs[j]) && (pos[j] - pos[i]).norm() < radius)
                brute.push_back(static_cast<std::uint32_t>(j));
        std::vector<std::uint32_t> got(pl.index.begin() + pl.offset[i], pl.index.begin() + pl.offset[i + 1]);
        // Ascending as found: the blocks' reach is read off the rows' last entries.
        ASSERT_TRUE(std::is_sorted(got.begin(), got.end())) << "row " << i;
        ASSERT_EQ(got, brute) << "row " << i;
        pairs += got.size();
    }
    EXPECT_GT(pairs, n);  // the cloud is dense enough that the test compares real rows
    ASSERT_GT(pl.blocks(), 1u);
    EXPECT_EQ(pl.blockStart.front(), 0u);
    EXPECT_EQ(pl.blockStart.back(), n);
    for (std::size_t b = 0; b < pl.blocks(); ++b) {
        std::uint32_t reach = pl.blockStart[b + 1];  // past the block's farthest partner, at least its end
        for (std::uint32_t s = pl.offset[pl.blockStart[b]]; s < pl.offset[pl.blockStart[b + 1]]; ++s)
            reach = std::max(reach, pl.index[s] + 1);
        EXPECT_EQ(pl.reach[b], reach) << "block " << b;
    }
}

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

namespace {
struct Cloud {
    std::vector<Vec> pos;
    std::vector<std::uint8_t> needs;
};

// Sorted by cell, as the solver keeps its particles: the list of a search.
PairList search(Cloud& c, const Grid& g, double radius, bool sort) {
    CellList cl;
    cl.build(g, c.pos);
    if (sort) {
        Cloud s;
        for (std::uint32_t k : cl.sorted) s.pos.push_back(c.pos[k]), s.needs.push_back(c.needs[k]);
        c = s;
    } else {
        for (std::size_t k = 0; k < cl.sorted.size(); ++k) EXPECT_EQ(cl.sorted[k], k) << "not in cell order";
    }
    PairList pl;
    buildPairs(cl, c.pos, c.needs, radius, pl);
    return pl;
}
}  // namespace

// Removing particles and compacting the list gives the list that a search of
// the remaining particles at the same positions, with the same needs, builds:
// the same rows, in the same order, cut into the same blocks.
TEST(Neighbours, CompactionAfterRemovalEqualsSearch) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const std::size_t n = 4000;
    Cloud all;
    for (std::size_t i = 0; i < n; ++i) {
        Vec p;
        for (int a = 0; a < kDim; ++a) p[a] = u(rng);
        all.pos.push_back(p);
        all.needs.push_back(u(rng) < 0.7);
    }
    const double radius = 0.03;
    const Grid g{Vec::Constant(-radius), radius, IVec::Constant(static_cast<int>(std::ceil(1.0 / radius)) + 2)};
    PairList pl = search(all, g, radius, true);
    std::vector<std::uint32_t> newIndex(n);
    Cloud kept;
    for (std::size_t k = 0; k < n; ++k) {
        // A run of removals and scattered ones, the first and last particles too.
        const bool gone = k == 0 || k == n - 1 || (k > 1000 && k < 1200) || u(rng) < 0.05;
        newIndex[k] = gone ? kGone : static_cast<std::uint32_t>(kept.pos.size());
        if (!gone) kept.pos.push_back(all.pos[k]), kept.needs.push_back(all.needs[k]);
    }
    compactPairs(pl, newIndex);
    const PairList fresh = search(kept, g, radius, false);
    EXPECT_EQ(pl.offset, fresh.offset);
    EXPECT_EQ(pl.index, fresh.index);
    EXPECT_EQ(pl.blockStart, fresh.blockStart);
    EXPECT_EQ(pl.reach, fresh.reach);
    EXPECT_GT(pl.index.size(), kept.pos.size());
}

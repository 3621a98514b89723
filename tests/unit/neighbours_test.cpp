#include <algorithm>
#include <gtest/gtest.h>
#include <random>

#include "fluid/neighbours.hpp"
#include "random_cloud.hpp"

using namespace emps;

// Every pair within the radius exactly once, in the row of its lower index,
// when either particle needs it; blocks cover the rows and their reach holds
// every partner.
TEST(Neighbours, HalfPairsMatchBruteForceOnRandomCloud) {
    std::mt19937 rng(42);
    const std::size_t n = 3000;
    cloud_test::Cloud c = cloud_test::randomCloud(n, rng, [](std::size_t i) { return i % 3 != 0; });  // some rows not wanted
    const double radius = cloud_test::radiusLike2D(0.031);
    const PairList pl = cloud_test::search(c, radius);
    const std::vector<Vec>& pos = c.pos;
    const std::vector<std::uint8_t>& needs = c.needs;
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


// With allowances h_i (the adaptive skin) the pair {i, j} is listed when
// closer than radius + h_i + h_j: every such pair once, and no other.
TEST(Neighbours, PairsWithAllowancesMatchBruteForce) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const std::size_t n = 3000;
    cloud_test::Cloud c = cloud_test::randomCloud(n, rng, [](std::size_t i) { return i % 4 != 0; });
    const double radius = cloud_test::radiusLike2D(0.025), hMax = 0.2 * radius;
    CellList cl;
    cl.build(cloud_test::unitSquareGrid(radius + 2 * hMax), c.pos);
    std::vector<Vec> pos;
    std::vector<std::uint8_t> needs;
    std::vector<double> h;
    for (std::uint32_t k : cl.sorted) pos.push_back(c.pos[k]), needs.push_back(c.needs[k]), h.push_back(hMax * u(rng));
    h[0] = 0.0;  // a particle that cannot move
    PairList pl;
    buildPairs(cl, pos, needs, radius, h, pl);
    std::size_t pairs = 0, beyondRadius = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::vector<std::uint32_t> brute;
        for (std::size_t j = i + 1; j < n; ++j) {
            const double r = (pos[j] - pos[i]).norm();
            if ((needs[i] || needs[j]) && r < radius + h[i] + h[j]) {
                brute.push_back(static_cast<std::uint32_t>(j));
                beyondRadius += r >= radius;
            }
        }
        const std::vector<std::uint32_t> got(pl.index.begin() + pl.offset[i], pl.index.begin() + pl.offset[i + 1]);
        ASSERT_EQ(got, brute) << "row " << i;
        pairs += got.size();
    }
    EXPECT_GT(pairs, n);
    EXPECT_GT(beyondRadius, pairs / 20);  // the allowances do list pairs beyond the radius
}


// Removing particles and compacting the list gives the list that a search of
// the remaining particles at the same positions, with the same needs, builds:
// the same rows, in the same order, cut into the same blocks.
TEST(Neighbours, CompactionAfterRemovalEqualsSearch) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const std::size_t n = 4000;
    cloud_test::Cloud all = cloud_test::randomCloud(n, rng, [&](std::size_t) { return u(rng) < 0.7; });
    const double radius = cloud_test::radiusLike2D(0.03);
    PairList pl = cloud_test::search(all, radius);
    std::vector<std::uint32_t> newIndex(n);
    cloud_test::Cloud kept;
    for (std::size_t k = 0; k < n; ++k) {
        // A run of removals and scattered ones, the first and last particles too.
        const bool gone = k == 0 || k == n - 1 || (k > 1000 && k < 1200) || u(rng) < 0.05;
        newIndex[k] = gone ? kGone : static_cast<std::uint32_t>(kept.pos.size());
        if (!gone) kept.pos.push_back(all.pos[k]), kept.needs.push_back(all.needs[k]);
    }
    compactPairs(pl, newIndex);
    const PairList fresh = cloud_test::search(kept, radius, false);
    EXPECT_EQ(pl.offset, fresh.offset);
    EXPECT_EQ(pl.index, fresh.index);
    EXPECT_EQ(pl.blockStart, fresh.blockStart);
    EXPECT_EQ(pl.reach, fresh.reach);
    EXPECT_GT(pl.index.size(), kept.pos.size());
}

// Each cell flagged when a cell of its 3^kDim block was, cells ordered first
// axis fastest; thin grids (one cell along an axis) and edges included, at
// several thread counts.
TEST(Neighbours, DilatedCellsMatchTheirBlocks) {
    std::mt19937 rng(7);
    for (const int nx : {1, 2, 5, 17})
        for (const int nz : {1, 3, 11})
            for (const int threads : {1, 2, 3}) {
                IVec cells = IVec::Constant(nz);
                cells[0] = nx;
                const auto total = static_cast<std::size_t>(cells.prod());
                std::vector<std::uint8_t> flags(total), spare(total);
                for (auto& f : flags) f = std::bernoulli_distribution(0.08)(rng) ? 1 : 0;
                const std::vector<std::uint8_t> given = flags;
                auto index = [&](const IVec& c) {
                    std::size_t k = 0;
                    for (int a = kDim - 1; a >= 0; --a) k = k * static_cast<std::size_t>(cells[a]) + static_cast<std::size_t>(c[a]);
                    return k;
                };
#pragma omp parallel num_threads(threads)
                dilateCells(cells, flags, spare);
                std::size_t set = 0;
                forEachIndex(IVec::Zero(), (cells.array() - 1).matrix(), [&](const IVec& c) {
                    bool any = false;
                    forEachIndex((c.array() - 1).max(0).matrix(), (c.array() + 1).min(cells.array() - 1).matrix(),
                                 [&](const IVec& q) { any = any || given[index(q)]; });
                    ASSERT_EQ(flags[index(c)], any ? 1 : 0) << nx << " x " << nz << " cells, at " << c.transpose();
                    set += any;
                });
                if (total > 50) {
                    EXPECT_GT(set, 0u);  // the flags hit something
                }
            }
}

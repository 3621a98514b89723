#pragma once
// Cell-linked list and a half-pair list built from it.
#include <cstdint>
#include <vector>

#include "fluid/dim.hpp"

namespace emps {

struct Grid {
    Vec origin;   // lower corner of cell (0, ..., 0)
    double cell;  // cell edge, >= the search radius
    IVec cells;   // number of cells per axis
};

// Particles binned by cell (counting sort) on the cells of g that the
// smallest box of cells holding every particle covers: `grid` is that box,
// cellStart has one entry per cell of it + 1.
struct CellList {
    Grid grid;
    std::vector<std::uint32_t> cellStart;
    std::vector<std::uint32_t> sorted;  // particle indices, cell by cell
    std::vector<IVec> coord;            // cell coordinates of particle sorted[s] at s

    void build(const Grid& g, const std::vector<Vec>& pos);
    std::uint32_t cellIndex(const IVec& c) const;

private:
    IVec fullCoord(const Vec& p) const;
    Grid full_;
    IVec offset_ = IVec::Zero();  // coordinates in g of the box's first cell
    struct Bounds {
        IVec lo, hi;
    };
    std::vector<Bounds> bounds_;            // per thread
    std::vector<IVec> coord_;               // per particle, in g, then in the box
    std::vector<std::uint32_t> cellOf_;     // per particle
    std::vector<std::uint32_t> slots_;      // per thread and cell: count, then next slot
    std::vector<std::uint32_t> rangeBase_;  // per thread + 1: particles in its range of cells
};

// Inside a parallel region, by every thread (it ends with a barrier): each
// cell's flag (cells ordered as CellList's, `cells` per axis) becomes 1 when
// it or one of the cells around it (its 3^kDim block) was flagged. One pass
// per axis; spare is a buffer of the same size.
void dilateCells(const IVec& cells, std::vector<std::uint8_t>& flags, std::vector<std::uint8_t>& spare);

// Every pair {i, j} closer than the search radius once, in the row of the
// lower index i (so index[offset[i] .. offset[i+1]) are all > i), kept when
// either particle needs it. Each pair term is then computed once and added
// to both particles (pair_sums.hpp).
// The rows are cut into blocks by the list alone (never by the thread count):
// block b holds rows blockStart[b] .. blockStart[b+1], and its pairs reach
// particles up to reach[b] - 1. Summing block by block in a fixed order makes
// the results bit-identical at any thread count.
struct PairList {
    std::vector<std::uint32_t> offset;
    std::vector<std::uint32_t> index;
    std::vector<std::uint32_t> blockStart;
    std::vector<std::uint32_t> reach;
    std::size_t rows() const { return offset.empty() ? 0 : offset.size() - 1; }
    std::size_t blocks() const { return reach.size(); }
    std::vector<std::vector<std::uint32_t>> scratch;  // one buffer per thread, kept warm
    std::vector<std::size_t> rowsOfThread;
    std::vector<std::uint32_t> spareOffset;  // the offsets' other buffer for a compaction
    std::vector<std::uint8_t> wantedCells;
};

// Needs the particles in the order cells.sorted gives (permuted after build):
// the partners of i are then the particles after i in its own cell and in the
// cells after it, and the search looks only there.
// With reach (one entry per particle), the pair {i, j} is kept when closer
// than radius + reach[i] + reach[j]; empty, when closer than radius.
void buildPairs(const CellList& cells, const std::vector<Vec>& pos, const std::vector<std::uint8_t>& needs,
                double radius, const std::vector<double>& reach, PairList& out);

// After particles were removed (newIndex[k] the new index of old particle k,
// kGone for the removed, the others in their old order): drops the removed
// particles' rows and pairs and renames the rest. The list is then the one a
// search at the same positions with the same needs would build.
inline constexpr std::uint32_t kGone = 0xffffffffu;
void compactPairs(PairList& pl, const std::vector<std::uint32_t>& newIndex);

}  // namespace emps

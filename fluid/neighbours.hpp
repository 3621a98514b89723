#pragma once
// Cell-linked list and a compressed-row neighbour list built from it.
#include <cstdint>
#include <vector>

#include "fluid/dim.hpp"

namespace emps {

struct Grid {
    Vec origin;   // lower corner of cell (0, ..., 0)
    double cell;  // cell edge, >= the search radius
    IVec cells;   // number of cells per axis
};

// Particles binned by cell (counting sort): cellStart has one entry per cell + 1.
struct CellList {
    Grid grid;
    std::vector<std::uint32_t> cellStart;
    std::vector<std::uint32_t> sorted;  // particle indices, cell by cell
    std::vector<std::uint32_t> cellOf;  // cell of each particle

    void build(const Grid& g, const std::vector<Vec>& pos);
    // After the particles were permuted by `sorted`: the same cells, identity order.
    void adoptSortedOrder();
    std::uint32_t cellIndex(const IVec& c) const;
    IVec cellCoord(const Vec& p) const;
};

// Compressed rows: the neighbours of row i are index[offset[i] .. offset[i+1]).
struct NeighbourList {
    std::vector<std::uint32_t> offset;
    std::vector<std::uint32_t> index;
    std::size_t rows() const { return offset.empty() ? 0 : offset.size() - 1; }
    std::vector<std::vector<std::uint32_t>> scratch;  // one buffer per thread, kept warm
};

// For every particle with needs[i] != 0, lists all particles j != i with
// |r_j - r_i| < radius; the order within a row is deterministic (cell order).
// Fastest when the particles are sorted by cell (sorted is then the identity
// and every candidate run is contiguous in memory).
void buildNeighbours(const CellList& cells, const std::vector<Vec>& pos,
                     const std::vector<std::uint8_t>& needs, double radius, NeighbourList& out);

}  // namespace emps

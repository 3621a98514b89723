#include "fluid/neighbours.hpp"

#include <algorithm>
#include <utility>

#include "fluid/parallel.hpp"

namespace emps {

// On the lattice of the full grid: a particle's cell coordinates less the
// box's offset are the same integers whatever the box is.
IVec CellList::fullCoord(const Vec& p) const {
    IVec c;
    for (int a = 0; a < kDim; ++a) {
        const int k = static_cast<int>(std::floor((p[a] - full_.origin[a]) / full_.cell));
        c[a] = std::clamp(k, 0, full_.cells[a] - 1);
    }
    return c;
}

std::uint32_t CellList::cellIndex(const IVec& c) const {
    std::uint32_t idx = 0;
    for (int a = kDim - 1; a >= 0; --a) idx = idx * static_cast<std::uint32_t>(grid.cells[a]) + c[a];
    return idx;
}

// A counting sort in one parallel region: each thread finds the cells of its
// contiguous share of particles; the cells in use are those of the box that
// holds every particle (a scene's domain has empty headroom for splash, and a
// pass over empty cells costs as much as one over particles); each thread
// counts its share per cell; each thread turns the counts of its range of
// cells into every thread's first slot in those cells, counted from the
// range's start; each thread places its share. Within a cell the particles
// stay in index order (thread 0's share holds the lowest indices), as a
// serial sort would leave them: the same order at any thread count. Cells
// are ordered by their coordinates, last axis first, in the box as in the
// full grid, so the box changes no order and no pair.
void CellList::build(const Grid& g, const std::vector<Vec>& pos) {
    full_ = g;
    const std::size_t n = pos.size();
    const int maxThreads = threadCount();
    coord_.resize(n);
    coord.resize(n);
    cellOf_.resize(n);
    sorted.resize(n);
    rangeBase_.resize(static_cast<std::size_t>(maxThreads) + 1);
    bounds_.resize(static_cast<std::size_t>(maxThreads));
    std::size_t nCells = 0;
#pragma omp parallel num_threads(maxThreads)
    {
        const auto nt = static_cast<std::size_t>(teamSize()), t = static_cast<std::size_t>(threadIndex());
        const std::size_t pb = n * t / nt, pe = n * (t + 1) / nt;
        IVec from = (g.cells.array() - 1).matrix(), to = IVec::Zero();  // empty
        for (std::size_t i = pb; i < pe; ++i) {
            const IVec c = coord_[i] = fullCoord(pos[i]);
            from = from.cwiseMin(c);
            to = to.cwiseMax(c);
        }
        bounds_[t] = {from, to};  // once: the threads' entries share a cache line
#pragma omp barrier
#pragma omp single
        {
            Bounds all = bounds_[0];
            for (std::size_t u = 1; u < nt; ++u) all = {all.lo.cwiseMin(bounds_[u].lo), all.hi.cwiseMax(bounds_[u].hi)};
            all.hi = all.hi.cwiseMax(all.lo);  // no particles: one cell
            offset_ = all.lo;
            grid = {g.origin + g.cell * offset_.cast<double>(), g.cell, ((all.hi - all.lo).array() + 1).matrix()};
            nCells = static_cast<std::size_t>(grid.cells.prod());
            cellStart.resize(nCells + 1);
            slots_.resize(nCells * nt);
        }
        const auto rangeOf = [&](std::size_t u) { return nCells * u / nt; };  // first cell of thread u's range
        std::uint32_t* mine = slots_.data() + t * nCells;
        std::fill(mine, mine + nCells, 0u);
        for (std::size_t i = pb; i < pe; ++i) {
            coord_[i] -= offset_;
            ++mine[cellOf_[i] = cellIndex(coord_[i])];
        }
#pragma omp barrier
        std::uint32_t run = 0;
        for (std::size_t c = rangeOf(t); c < rangeOf(t + 1); ++c) {
            cellStart[c] = run;
            for (std::size_t u = 0; u < nt; ++u) run += std::exchange(slots_[u * nCells + c], run);
        }
        rangeBase_[t + 1] = run;
#pragma omp barrier
        std::uint32_t own = 0;  // absolute first slot of this thread's range
        for (std::size_t u = 0; u < t; ++u) own += rangeBase_[u + 1];
        if (own != 0)
            for (std::size_t c = rangeOf(t); c < rangeOf(t + 1); ++c) cellStart[c] += own;
        if (t + 1 == nt) cellStart[nCells] = static_cast<std::uint32_t>(n);
        // The range o holding the particle's cell, its cells [lo, hi) and first
        // slot: the share is nearly sorted by cell, so o seldom moves.
        std::size_t o = 0, lo = 0, hi = rangeOf(1);
        std::uint32_t first = 0;
        for (std::size_t i = pb; i < pe; ++i) {
            const std::uint32_t c = cellOf_[i];
            while (c >= hi) first += rangeBase_[++o], lo = hi, hi = rangeOf(o + 1);
            while (c < lo) first -= rangeBase_[o--], hi = lo, lo = rangeOf(o);
            const std::uint32_t slot = first + mine[c]++;
            sorted[slot] = static_cast<std::uint32_t>(i);
            coord[slot] = coord_[i];
        }
    }
}

// Along axis a the cells of a line are `stride` apart, stride the product of
// the counts of the axes before a. Along the first axis each line is one
// contiguous sweep; along the others each run of stride cells at coordinate q
// takes the runs at q - 1 and q + 1. Both loops vectorise. (Asking each dry
// wall particle's 3^kDim cells cost as many reads and index computations per
// particle, most of them in one thread's share of the particles.)
void dilateCells(const IVec& cells, std::vector<std::uint8_t>& flags, std::vector<std::uint8_t>& spare) {
    std::uint8_t* from = flags.data();
    std::uint8_t* to = spare.data();
    const auto total = static_cast<std::size_t>(cells.prod());
    std::size_t stride = 1;
    for (int a = 0; a < kDim; ++a) {
        const auto len = static_cast<std::size_t>(cells[a]);
        if (a == 0) {
#pragma omp for schedule(static)
            for (std::size_t l = 0; l < total / len; ++l) {
                const std::uint8_t* in = from + l * len;
                std::uint8_t* out = to + l * len;
                out[0] = in[0] | (len > 1 ? in[1] : 0);
                for (std::size_t k = 1; k + 1 < len; ++k) out[k] = in[k - 1] | in[k] | in[k + 1];
                if (len > 1) out[len - 1] = in[len - 2] | in[len - 1];
            }
        } else {
#pragma omp for schedule(static)
            for (std::size_t r = 0; r < total / stride; ++r) {
                const std::size_t q = r % len;
                const std::uint8_t* in = from + r * stride;
                std::uint8_t* out = to + r * stride;
                for (std::size_t k = 0; k < stride; ++k)
                    out[k] = in[k] | (q > 0 ? in[k - stride] : 0) | (q + 1 < len ? in[k + stride] : 0);
            }
        }
        std::swap(from, to);
        stride *= len;
    }
    if (from != flags.data()) {  // an odd number of axes: the result is in spare
#pragma omp for schedule(static)
        for (std::size_t c = 0; c < total; ++c) flags[c] = from[c];
    }
}

namespace {
// Calls f(first, last) for the runs of particles that can pair with particle i
// (index i, in cell c) from ahead of it in the cell order. Along the first axis
// the cells c-1, c, c+1 follow each other, so a 3^kDim stencil is 3^(kDim-1)
// runs; the runs of rows before c's are skipped (their pairs with i are in
// their own rows), c's own row starts after i.
// With wanted, a run of cells none of which holds a wanted particle is skipped.
template <class F>
void forEachRunAhead(const CellList& cl, std::uint32_t i, const IVec& c, const std::uint8_t* wanted, F&& f) {
    IVec lo = (c.array() - 1).max(0).matrix();
    IVec hi = (c.array() + 1).min(cl.grid.cells.array() - 1).matrix();
    const int x0 = lo[0], x1 = hi[0];
    hi[0] = lo[0];
    forEachIndex(lo, hi, [&](IVec q) {
        int order = 0;  // sign of q - c on the most significant axis that differs
        for (int a = kDim - 1; a >= 1 && order == 0; --a) order = (q[a] > c[a]) - (q[a] < c[a]);
        if (order < 0) return;
        q[0] = x1;
        const std::uint32_t c1 = cl.cellIndex(q);
        q[0] = x0;
        const std::uint32_t c0 = cl.cellIndex(q);
        if (wanted && std::none_of(wanted + c0, wanted + c1 + 1, [](std::uint8_t w) { return w != 0; })) return;
        f(order == 0 ? i + 1 : cl.cellStart[c0], cl.cellStart[c1 + 1]);
    });
}

// Blocks of about equal pair counts, at least kRowsPerBlock rows on average:
// enough blocks to share among threads, few enough that the pairs reaching
// past a block's end (its halo, summed separately) stay a small part.
constexpr std::size_t kRowsPerBlock = 512, kMaxBlocks = 64;

void cutBlocks(PairList& out) {
    const std::size_t n = out.rows();
    const std::size_t nb = std::clamp<std::size_t>(n / kRowsPerBlock, 1, kMaxBlocks);
    const std::uint64_t total = out.offset[n];
    out.blockStart.resize(nb + 1);
    out.reach.resize(nb);
    out.blockStart[0] = 0;
    out.blockStart[nb] = static_cast<std::uint32_t>(n);
    for (std::size_t b = 1; b < nb; ++b) {
        const auto target = static_cast<std::uint32_t>(total * b / nb);
        const auto it = std::lower_bound(out.offset.begin(), out.offset.end() - 1, target);
        out.blockStart[b] = std::max(out.blockStart[b - 1], static_cast<std::uint32_t>(it - out.offset.begin()));
    }
}

// Inside a parallel region: the rows that threads 1, 2, ... wrote into their
// buffers (local[u], rowsOfThread[u] entries) go after thread 0's in dst, each
// thread copying an equal part.
void copyOtherThreadsRows(const std::vector<std::vector<std::uint32_t>>& local,
                          const std::vector<std::size_t>& rowsOfThread, std::uint32_t* dst) {
    const auto nt = static_cast<std::size_t>(teamSize()), t = static_cast<std::size_t>(threadIndex());
    std::size_t all = 0;
    for (std::size_t u = 0; u < nt; ++u) all += rowsOfThread[u];
    const std::size_t from = rowsOfThread[0];
    const std::size_t lo = from + (all - from) * t / nt, hi = from + (all - from) * (t + 1) / nt;
    std::size_t at = from;  // where thread u's rows go
    for (std::size_t u = 1; u < nt; ++u) {
        const std::size_t a = std::max(lo, at), b = std::min(hi, at + rowsOfThread[u]);
        if (a < b) std::copy(local[u].data() + (a - at), local[u].data() + (b - at), dst + a);
        at += rowsOfThread[u];
    }
}

// Inside a parallel region: the index past the farthest partner of each
// block. A row's partners ascend (its runs are cells in ascending order), so
// its last is its farthest.
void findReach(PairList& out, const std::vector<std::uint32_t>& index) {
#pragma omp for schedule(static) nowait
    for (std::size_t b = 0; b < out.blocks(); ++b) {
        std::uint32_t r = out.blockStart[b + 1];
        for (std::uint32_t i = out.blockStart[b]; i < out.blockStart[b + 1]; ++i)
            if (out.offset[i + 1] > out.offset[i]) r = std::max(r, index[out.offset[i + 1] - 1] + 1);
        out.reach[b] = r;
    }
}

// Inside a parallel region, by every thread once it has written its rows
// (thread 0's at the start of index, the others' in out.scratch), their
// count in out.rowsOfThread and each row's length at out.offset[r + 1] for
// its rows [from, to): the lengths become offsets, the rows are copied
// together, and the blocks and their reach are found.
void joinRows(PairList& out, std::vector<std::uint32_t>& index, std::size_t from, std::size_t to) {
    const auto t = static_cast<std::size_t>(threadIndex());
#pragma omp barrier
    // Each thread over its own rows, from where the shares before it end.
    std::uint32_t run = 0;
    for (std::size_t u = 0; u < t; ++u) run += static_cast<std::uint32_t>(out.rowsOfThread[u]);
    for (std::size_t r = from; r < to; ++r) out.offset[r + 1] = run += out.offset[r + 1];
#pragma omp barrier
#pragma omp single
    {
        index.resize(out.offset.back());  // thread 0's rows are already in place
        cutBlocks(out);
    }
    copyOtherThreadsRows(out.scratch, out.rowsOfThread, index.data());
#pragma omp barrier
    findReach(out, index);
}
}  // namespace

// One parallel region: the wanted cells, each thread's rows into its own
// buffer, the offsets, the rows copied together, the blocks and their reach.
void buildPairs(const CellList& cells, const std::vector<Vec>& pos, const std::vector<std::uint8_t>& needs,
                double radius, const std::vector<double>& reach, PairList& out) {
    const std::size_t n = pos.size();
    const double r2 = radius * radius;
    const double* h = reach.empty() ? nullptr : reach.data();
    out.offset.resize(n + 1);
    out.offset[0] = 0;
    const int maxThreads = threadCount();
    const std::size_t nCells = cells.cellStart.size() - 1;
    auto& wanted = out.wantedCells;
    wanted.resize(nCells);
    auto& local = out.scratch;
    local.resize(static_cast<std::size_t>(maxThreads));
    out.rowsOfThread.resize(static_cast<std::size_t>(maxThreads));
    // Thread 0 writes its rows into the old list's storage, which then becomes
    // the new list: the rows are copied once fewer and held once fewer.
    std::swap(out.index, local[0]);
#pragma omp parallel num_threads(maxThreads)
    {
        // Cells holding a particle that needs pairs: a row that needs none (a
        // dummy, a dry wall) searches only those, and in most of the boundary
        // there are none.
#pragma omp for schedule(static)
        for (std::size_t c = 0; c < nCells; ++c)
            wanted[c] = std::any_of(needs.begin() + cells.cellStart[c], needs.begin() + cells.cellStart[c + 1],
                                    [](std::uint8_t x) { return x != 0; });
        // Each thread fills its own contiguous share of rows; the shares are
        // then concatenated in thread order: one search pass, the same list at
        // any thread count.
        const auto nt = static_cast<std::size_t>(teamSize()), t = static_cast<std::size_t>(threadIndex());
        auto& buf = local[t];
        std::size_t used = 0;  // buf keeps its size between calls: no clearing, no zero-fill
        const std::size_t begin = n * t / nt, end = n * (t + 1) / nt;
        for (std::size_t i = begin; i < end; ++i) {
            const std::size_t before = used;
            const Vec pi = pos[i];
            const auto ui = static_cast<std::uint32_t>(i);
            const bool needI = needs[i] != 0;
            const double ri = h ? radius + h[i] : radius;
            forEachRunAhead(cells, ui, cells.coord[i], needI ? nullptr : wanted.data(), [&](std::uint32_t first, std::uint32_t last) {
                if (last <= first) return;
                // Room for every candidate, then a branch-free append: a hit
                // rate near 1/3 would mispredict a branch half the time.
                // Grown by a quarter: doubling would leave up to half of a
                // buffer as large as the list unused (memory per particle).
                if (buf.size() < used + (last - first)) buf.resize((used + (last - first)) * 5 / 4 + 64);
                std::uint32_t* dst = buf.data();
                if (h) {
                    for (std::uint32_t j = first; j < last; ++j) {
                        dst[used] = j;
                        const double rij = ri + h[j];
                        used += static_cast<std::size_t>((needI | (needs[j] != 0)) & ((pos[j] - pi).squaredNorm() < rij * rij));
                    }
                } else {
                    for (std::uint32_t j = first; j < last; ++j) {
                        dst[used] = j;
                        used += static_cast<std::size_t>((needI | (needs[j] != 0)) & ((pos[j] - pi).squaredNorm() < r2));
                    }
                }
            });
            out.offset[i + 1] = static_cast<std::uint32_t>(used - before);
        }
        out.rowsOfThread[t] = used;
        joinRows(out, local[0], begin, end);
    }
    std::swap(out.index, local[0]);
}

// One parallel region, as buildPairs: each thread renames its share of the
// old rows (thread 0 in place, the others into their buffers) and notes the
// new rows' lengths; then joinRows. Serial, the renaming would cost a good
// part of a search.
void compactPairs(PairList& pl, const std::vector<std::uint32_t>& newIndex) {
    const std::size_t rows = pl.rows();
    std::uint32_t kept = 0;  // rows after the compaction
    for (std::size_t k = rows; k-- > 0;)
        if (newIndex[k] != kGone) {
            kept = newIndex[k] + 1;
            break;
        }
    const int maxThreads = threadCount();
    auto& local = pl.scratch;
    local.resize(static_cast<std::size_t>(maxThreads));
    pl.rowsOfThread.resize(static_cast<std::size_t>(maxThreads));
    // The old offsets are read from the spare buffer; the new ones go where
    // joinRows and the list expect them.
    std::swap(pl.offset, pl.spareOffset);
    const std::vector<std::uint32_t>& old = pl.spareOffset;
    pl.offset.resize(kept + 1);
    pl.offset[0] = 0;
#pragma omp parallel num_threads(maxThreads)
    {
        const auto nt = static_cast<std::size_t>(teamSize()), t = static_cast<std::size_t>(threadIndex());
        const std::size_t begin = rows * t / nt, end = rows * (t + 1) / nt;
        if (t > 0 && local[t].size() < old[end] - old[begin]) local[t].resize(old[end] - old[begin]);
        std::uint32_t* dst = t == 0 ? pl.index.data() : local[t].data();  // in place: thread 0 writes behind what it reads
        std::size_t w = 0;
        std::uint32_t rowsFrom = kGone, rowsTo = 0;  // this thread's new rows: its kept old rows
        for (std::size_t k = begin; k < end; ++k) {
            const std::uint32_t r = newIndex[k];
            if (r == kGone) continue;
            rowsFrom = std::min(rowsFrom, r);
            rowsTo = r + 1;
            const std::size_t before = w;
            for (std::uint32_t s = old[k]; s < old[k + 1]; ++s) {
                const std::uint32_t j = newIndex[pl.index[s]];
                dst[w] = j;
                w += j != kGone;
            }
            pl.offset[r + 1] = static_cast<std::uint32_t>(w - before);
        }
        pl.rowsOfThread[t] = w;
        joinRows(pl, pl.index, rowsFrom, rowsTo);  // none kept: from > to
    }
}

}  // namespace emps

#pragma once
// Sums of pair terms over a half-pair list into per-particle totals: each
// pair's term is computed once and added to both of its particles.
#include <algorithm>
#include <type_traits>
#include <vector>

#include "fluid/neighbours.hpp"
#include "fluid/parallel.hpp"

namespace emps {

// Block b adds to the totals of its own rows directly and keeps what its pairs
// give to particles past its end in its halo; the halos are added afterwards,
// block by block in ascending order. Every total is so summed in an order
// fixed by the list: the same bits at any thread count.
// The default finish of PairSums::run: nothing per particle.
struct NoFinish {
    template <class T>
    void operator()(std::uint32_t, const T&) const {}
};

// The default weights of PairSums::run: none; the pair term computes its own.
struct NoWeights {};

template <class T>
class PairSums {
public:
    // pair(i, j, s, toI, toJ) adds pair s's terms to toI and toJ; then
    // finish(i, total) or finish(i, total, thread) is called once per particle
    // with its total (in the same parallel region: no pass of its own; nothing
    // reads the particles then). The thread index is for per-thread reductions.
    // With weights(i, s0, s1, w), which fills w[s - s0] for a run of row i's
    // pairs (pair_weights.hpp: two at a time), the pair term is
    // pair(i, j, s, w[s - s0], toI, toJ).
    template <class F, class G = NoFinish, class W = NoWeights>
    void run(const PairList& pl, std::vector<T>& out, const T zero, F pair, G finish = {}, W weights = {}) {
        const std::size_t nb = pl.blocks();
        out.resize(pl.rows());
        halo_.resize(nb);
        const std::uint32_t* __restrict idx = pl.index.data();
        claims_.reset(nb, threadCount());
#pragma omp parallel
        {
            // Shared with stealing (parallel.hpp): a block's cost is not its
            // pair count alone, and a VM core is at times slower than the
            // other; with fixed shares one thread idled up to a fifth of the loop.
            claims_.run([&](std::size_t b) {
                const std::uint32_t lo = pl.blockStart[b], hi = pl.blockStart[b + 1];
                auto& h = halo_[b];
                h.assign(pl.reach[b] - hi, zero);
                std::fill(out.begin() + lo, out.begin() + hi, zero);
                T* own = out.data();
                for (std::uint32_t i = lo; i < hi; ++i) {
                    T ti = zero;
                    if constexpr (std::is_same_v<W, NoWeights>) {
                        for (std::uint32_t s = pl.offset[i], e = pl.offset[i + 1]; s < e; ++s) {
                            const std::uint32_t j = idx[s];
                            pair(i, j, s, ti, j < hi ? own[j] : h[j - hi]);
                        }
                    } else {
                        double w[kRun];  // a row's pairs in runs of kRun: on the stack, in L1
                        for (std::uint32_t s0 = pl.offset[i], e = pl.offset[i + 1]; s0 < e; s0 += kRun) {
                            const std::uint32_t s1 = std::min<std::uint32_t>(e, s0 + kRun);
                            weights(i, s0, s1, w);
                            for (std::uint32_t s = s0; s < s1; ++s) {
                                const std::uint32_t j = idx[s];
                                pair(i, j, s, w[s - s0], ti, j < hi ? own[j] : h[j - hi]);
                            }
                        }
                    }
                    own[i] += ti;
                }
            });
#pragma omp barrier
            const int thread = threadIndex();
#pragma omp for schedule(static) nowait  // the region's end waits anyway
            for (std::size_t c = 0; c < nb; ++c) {
                const std::uint32_t lo = pl.blockStart[c], hi = pl.blockStart[c + 1];
                for (std::size_t b = 0; b < c; ++b) {
                    const std::uint32_t end = pl.blockStart[b + 1];
                    const std::uint32_t from = std::max(end, lo), to = std::min(pl.reach[b], hi);
                    for (std::uint32_t i = from; i < to; ++i) out[i] += halo_[b][i - end];
                }
                for (std::uint32_t i = lo; i < hi; ++i) {
                    if constexpr (std::is_invocable_v<G&, std::uint32_t, const T&, int>)
                        finish(i, out[i], thread);
                    else
                        finish(i, out[i]);
                }
            }
        }
    }

private:
    static constexpr std::uint32_t kRun = 64;
    std::vector<std::vector<T>> halo_;
    BlockClaims claims_;
};

}  // namespace emps

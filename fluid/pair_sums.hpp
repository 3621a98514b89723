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
    // with its total, in the same parallel region (no pass of its own). A
    // finish may change particle i's data that the pair terms read (it runs
    // only when every pair holding i is summed), and no other particle's.
    // The thread index is for per-thread reductions.
    // With weights(i, s0, s1, w), which fills w[s - s0] for a run of row i's
    // pairs (pair_weights.hpp: two at a time), the pair term is
    // pair(i, j, s, w[s - s0], toI, toJ).
    // Outside a parallel region, run() opens one. Inside one, run() is the
    // calling thread's part only, with no barrier at the end, and prepare()
    // must have been called for it before the region (at one thread a
    // region is not active, and run() prepares and opens its own).
    template <class F, class G = NoFinish, class W = NoWeights>
    void run(const PairList& pl, std::vector<T>& out, const T zero, F pair, G finish = {}, W weights = {}) {
        if (inParallel()) {
            team(pl, out, zero, pair, finish, weights);
            return;
        }
        prepare(pl, out);
#pragma omp parallel
        team(pl, out, zero, pair, finish, weights);
    }

    // The totals sized and the blocks' claims reset for one run() over pl by
    // `threads` (inside a region, by one thread of it: its team's size).
    void prepare(const PairList& pl, std::vector<T>& out, int threads = threadCount()) {
        out.resize(pl.rows());
        halo_.resize(pl.blocks());
        findDependencies(pl);
        claims_.reset(pl.blocks(), threads);
    }

private:
    // By every thread of the region. Blocks are shared with stealing
    // (parallel.hpp): a block's cost is not its pair count alone, and a VM
    // core is at times slower than the other. A block is completed as soon as
    // it and the blocks whose pairs reach into it are summed, by the first
    // thread free to do it: no barrier between the sums and the finish, and
    // the finish is shared as the sums are (with one pass after a barrier,
    // the thread holding the fluid rows took up to half as long again as the
    // other).
    template <class F, class G, class W>
    void team(const PairList& pl, std::vector<T>& out, const T zero, F pair, G finish, W weights) {
        const std::size_t nb = pl.blocks();
        auto ready = [&](std::size_t c) {
            for (std::size_t b = firstDep_[c]; b <= c; ++b)
                if (!claims_.summed(b)) return false;
            return true;
        };
        const int thread = threadIndex();
        claims_.run([&](std::size_t b) {
            sumBlock(pl, b, out, zero, pair, weights);
            claims_.markSummed(b);
            for (std::size_t c = b; c <= b + 1 && c < nb; ++c)
                if (ready(c) && claims_.claimCompletion(c)) completeBlock(pl, c, out, finish, thread);
        });
        for (std::size_t c = 0; c < nb; ++c) {
            if (!claims_.claimCompletion(c)) continue;
            while (!ready(c)) spinPause();  // the blocks it waits for are being summed
            completeBlock(pl, c, out, finish, thread);
        }
    }

    // The pair term and the finish come by value: their captures are then
    // locals that stay in registers (through a reference they would be
    // loaded again for every pair).
    template <class F, class W>
    void sumBlock(const PairList& pl, std::size_t b, std::vector<T>& out, const T zero, F pair, W weights) {
        const std::uint32_t* __restrict idx = pl.index.data();
        const std::uint32_t* __restrict offset = pl.offset.data();
        const std::uint32_t lo = pl.blockStart[b], hi = pl.blockStart[b + 1];
        auto& h = halo_[b];
        h.assign(pl.reach[b] - hi, zero);
        std::fill(out.begin() + lo, out.begin() + hi, zero);
        T* own = out.data();
        T* halo = h.data();
        for (std::uint32_t i = lo; i < hi; ++i) {
            T ti = zero;
            if constexpr (std::is_same_v<W, NoWeights>) {
                for (std::uint32_t s = offset[i], e = offset[i + 1]; s < e; ++s) {
                    const std::uint32_t j = idx[s];
                    pair(i, j, s, ti, j < hi ? own[j] : halo[j - hi]);
                }
            } else {
                double w[kRun];  // a row's pairs in runs of kRun: on the stack, in L1
                for (std::uint32_t s0 = offset[i], e = offset[i + 1]; s0 < e; s0 += kRun) {
                    const std::uint32_t s1 = std::min<std::uint32_t>(e, s0 + kRun);
                    weights(i, s0, s1, w);
                    for (std::uint32_t s = s0; s < s1; ++s) {
                        const std::uint32_t j = idx[s];
                        pair(i, j, s, w[s - s0], ti, j < hi ? own[j] : halo[j - hi]);
                    }
                }
            }
            own[i] += ti;
        }
    }

    // Block c's totals: its own sums, then the halos of the blocks before it
    // in ascending order; then its finish.
    template <class G>
    void completeBlock(const PairList& pl, std::size_t c, std::vector<T>& out, G finish, int thread) {
        const std::uint32_t lo = pl.blockStart[c], hi = pl.blockStart[c + 1];
        T* total = out.data();
        for (std::size_t b = firstDep_[c]; b < c; ++b) {
            const std::uint32_t end = pl.blockStart[b + 1];
            const std::uint32_t to = std::min(pl.reach[b], hi);
            const T* h = halo_[b].data();
            for (std::uint32_t i = std::max(end, lo); i < to; ++i) total[i] += h[i - end];
        }
        for (std::uint32_t i = lo; i < hi; ++i) {
            if constexpr (std::is_invocable_v<G&, std::uint32_t, const T&, int>)
                finish(i, total[i], thread);
            else
                finish(i, total[i]);
        }
    }

    // firstDep_[c]: the first block whose pairs reach into block c (c itself
    // when none before it does). A block's pairs reach forward only.
    void findDependencies(const PairList& pl) {
        const std::size_t nb = pl.blocks();
        firstDep_.resize(nb);
        std::size_t next = 0;  // blocks below next have their entry
        for (std::size_t b = 0; b < nb; ++b) {
            if (next <= b) firstDep_[b] = b, next = b + 1;
            for (; next < nb && pl.blockStart[next] < pl.reach[b]; ++next) firstDep_[next] = b;
        }
    }

    static constexpr std::uint32_t kRun = 64;
    std::vector<std::vector<T>> halo_;
    std::vector<std::size_t> firstDep_;
    BlockClaims claims_;
};

}  // namespace emps

#pragma once
// OpenMP thread count and index, also without OpenMP (one thread), and the
// block scheduler of the pair sums.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <memory>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace emps {

inline int threadCount() {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

inline int threadIndex() {
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}

// Threads in the current parallel region (1 outside one).
inline int teamSize() {
#ifdef _OPENMP
    return omp_get_num_threads();
#else
    return 1;
#endif
}

// Blocks 0..n-1 shared by the threads of a parallel region. Each thread first
// takes the blocks of its own contiguous share, in order, so that it sums the
// same particles in every call (they are still in its core's cache); then it
// takes what is left of the others' shares, so that a core slowed by the host
// (these are VM cores) or a share of costlier pairs holds no thread up.
// Which thread sums a block changes no result.
class BlockClaims {
public:
    // Outside the parallel region, before it.
    void reset(std::size_t n, int threads) {
        if (threads > capacity_) {
            shares_ = std::make_unique<Share[]>(static_cast<std::size_t>(threads));
            capacity_ = threads;
        }
        threads_ = threads;
        for (int t = 0; t < threads; ++t) {
            shares_[t].next.store(n * t / threads, std::memory_order_relaxed);
            shares_[t].end = n * (t + 1) / threads;
        }
    }
    // Inside it, by every thread: f(b) once per block over all threads. No
    // barrier at the end.
    template <class F>
    void run(F&& f) {
        const int self = std::min(threadIndex(), threads_ - 1);
        for (int k = 0; k < threads_; ++k) {
            Share& s = shares_[(self + k) % threads_];
            for (std::size_t b; (b = s.next.fetch_add(1, std::memory_order_relaxed)) < s.end;) f(b);
        }
    }

private:
    struct alignas(64) Share {
        std::atomic<std::size_t> next{0};
        std::size_t end = 0;
    };
    std::unique_ptr<Share[]> shares_;
    int capacity_ = 0;
    int threads_ = 1;
};

}  // namespace emps

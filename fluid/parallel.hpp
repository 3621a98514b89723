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

// Inside an active parallel region (one of more than one thread).
inline bool inParallel() {
#ifdef _OPENMP
    return omp_in_parallel() != 0;
#else
    return false;
#endif
}

// Inside a spin-wait: tells the core that this is one (x86: pause).
inline void spinPause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

// f(x) for each x of xs, the calls shared among the threads (fields of the
// particles each compacted in place, side by side).
template <class F, class... X>
void sideBySide(F&& f, X&... xs) {
    constexpr int n = sizeof...(X);
#pragma omp parallel for schedule(dynamic)
    for (int k = 0; k < n; ++k) {
        int at = 0;
        ((at++ == k ? f(xs) : void()), ...);
    }
}

// Blocks 0..n-1 shared by the threads of a parallel region. Each thread first
// takes the blocks of its own contiguous share, in order, so that it sums the
// same particles in every call (they are still in its core's cache); then it
// takes what is left of the others' shares, so that a core slowed by the host
// (these are VM cores) or a share of costlier pairs holds no thread up.
// Which thread sums a block changes no result. Each block is also marked
// when summed and claimed once for its completion (pair_sums.hpp).
class BlockClaims {
public:
    // Outside the parallel region, before it.
    void reset(std::size_t n, int threads) {
        if (threads > capacity_) {
            shares_ = std::make_unique<Share[]>(static_cast<std::size_t>(threads));
            capacity_ = threads;
        }
        if (n > blocks_) {
            summed_ = std::make_unique<std::atomic<bool>[]>(n);
            completion_ = std::make_unique<std::atomic<bool>[]>(n);
            blocks_ = n;
        }
        threads_ = threads;
        for (int t = 0; t < threads; ++t) {
            shares_[t].next.store(n * t / threads, std::memory_order_relaxed);
            shares_[t].end = n * (t + 1) / threads;
        }
        for (std::size_t b = 0; b < n; ++b) {
            summed_[b].store(false, std::memory_order_relaxed);
            completion_[b].store(false, std::memory_order_relaxed);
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
    // What a thread wrote before markSummed(b) is seen by a thread that then
    // finds summed(b).
    void markSummed(std::size_t b) { summed_[b].store(true, std::memory_order_release); }
    bool summed(std::size_t b) const { return summed_[b].load(std::memory_order_acquire); }
    // True for the one caller that gets block b's completion.
    bool claimCompletion(std::size_t b) {
        return !completion_[b].load(std::memory_order_relaxed) && !completion_[b].exchange(true, std::memory_order_relaxed);
    }

private:
    struct alignas(64) Share {
        std::atomic<std::size_t> next{0};
        std::size_t end = 0;
    };
    std::unique_ptr<Share[]> shares_;
    int capacity_ = 0;
    int threads_ = 1;
    std::unique_ptr<std::atomic<bool>[]> summed_, completion_;
    std::size_t blocks_ = 0;
};

}  // namespace emps

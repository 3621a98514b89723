// What the machine charges for OpenMP synchronisation, which every step pays
// a few times over (docs/benchmarks.md): an empty parallel region (its fork
// and join) and a barrier, at 2 threads; and what they are made of, a cache
// line's round trip between two cores.
//   ./build/bench/emps_sync
#include <atomic>
#include <benchmark/benchmark.h>
#include <omp.h>
#include <thread>

namespace {
void ForkJoin(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    int sink = 0;
    for (auto _ : state) {
#pragma omp parallel num_threads(threads)
        {
            if (omp_get_thread_num() == 0) ++sink;
        }
    }
    benchmark::DoNotOptimize(sink);
}

// 1000 barriers per region, so the region's own fork and join add about 0.2%.
void Barrier(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    constexpr int kPerRegion = 1000;
    for (auto _ : state) {
#pragma omp parallel num_threads(threads)
        for (int k = 0; k < kPerRegion; ++k) {
#pragma omp barrier
        }
    }
    state.counters["seconds_per_barrier"] = benchmark::Counter(static_cast<double>(state.iterations()) * kPerRegion,
                                                               benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Two threads hand a counter back and forth: each iteration is one round
// trip of its cache line between their cores.
void PingPong(benchmark::State& state) {
    alignas(64) std::atomic<long> turn{0};
    std::atomic<bool> stop{false};
    std::thread other([&] {
        for (long k = 1; !stop.load(std::memory_order_relaxed); k += 2) {
            while (turn.load(std::memory_order_acquire) != k)
                if (stop.load(std::memory_order_relaxed)) return;
            turn.store(k + 1, std::memory_order_release);
        }
    });
    long k = 0;
    for (auto _ : state) {
        turn.store(k + 1, std::memory_order_release);
        while (turn.load(std::memory_order_acquire) != k + 2) {
        }
        k += 2;
    }
    stop.store(true, std::memory_order_relaxed);
    other.join();
}
}  // namespace

BENCHMARK(PingPong)->Unit(benchmark::kMicrosecond)->Iterations(200000)->UseRealTime();
BENCHMARK(ForkJoin)->Arg(2)->Unit(benchmark::kMicrosecond)->Iterations(200000)->UseRealTime();
BENCHMARK(Barrier)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(200)->UseRealTime();
BENCHMARK_MAIN();

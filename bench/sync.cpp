// What the machine charges for OpenMP synchronisation, which every step pays
// a few times over (docs/benchmarks.md): an empty parallel region (its fork
// and join) and a barrier, at 2 threads.
//   ./build/bench/emps_sync
#include <benchmark/benchmark.h>
#include <omp.h>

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
}  // namespace

BENCHMARK(ForkJoin)->Arg(2)->Unit(benchmark::kMicrosecond)->Iterations(200000)->UseRealTime();
BENCHMARK(Barrier)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(200)->UseRealTime();
BENCHMARK_MAIN();

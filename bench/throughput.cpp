// Throughput of the fluid step (particle-steps per second) on the shipped
// dam break and drop jet, at 1 and 2 threads:
//   ./build/bench/emps_bench          (or --benchmark_filter=DamBreak)
// Record the figures with machine and commit in docs/benchmarks.md.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "cases/case_file.hpp"
#include "cases/scene.hpp"
#include "fluid/open_channel.hpp"
#include "fluid/solver.hpp"

namespace {
const std::string kCases = EMPS_SOURCE_DIR "/cases/";

void run(benchmark::State& state, const std::string& file) {
    omp_set_num_threads(static_cast<int>(state.range(0)));
    emps::Scene scene = emps::buildScene(emps::loadCaseTable(kCases + file));
    emps::Solver solver(scene.fluid, scene.particles, scene.domain);
    for (int k = 0; k < 200; ++k) solver.step();  // past the start-up
    double particleSteps = 0;
    for (auto _ : state) {
        solver.step();
        particleSteps += static_cast<double>(solver.particles().size());
    }
    state.counters["particle_steps_per_s"] = benchmark::Counter(particleSteps, benchmark::Counter::kIsRate);
    state.counters["particles"] = static_cast<double>(solver.particles().size());
}

void DamBreak(benchmark::State& state) { run(state, "dam_break.toml"); }
void DropJet(benchmark::State& state) { run(state, "drop_jet.toml"); }
}  // namespace

// A fixed number of steps, so that both thread counts time the same stretch of
// the flow (with a minimum time the faster one ran further into the collapse,
// where the particles move faster and the pairs are searched more often).
// Dam break: steps 200-5200 of its 6000 (t = 0.01-0.26 s).
BENCHMARK(DamBreak)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(5000)->UseRealTime();
BENCHMARK(DropJet)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3000)->UseRealTime();
BENCHMARK_MAIN();

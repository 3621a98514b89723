// Peak memory per particle (issue 5): a still tank of N particles is built
// and stepped as a user's run holds it (a Simulation of the scene, whose own
// particles are then released, as runScene does); the peak resident set
// size divided by N is what a particle costs (state, neighbour rows,
// per-pair weights, scratch). Each count runs in a process of its own: in
// one process a count's peak would reuse the memory a larger earlier count
// freed, and read low.
//   ./build/bench/emps_memory [N ...]     (default 1e6 and 1e7; emps_memory3d: the 3D tank)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cases/case_file.hpp"
#include "cases/scene.hpp"
#include "sim/simulation.hpp"

namespace {
double peakBytes() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) * 1024.0;  // Linux reports KiB
}

void measure(double want) {
    // A square tank 1 m wide (3D: 1 m x 1 m), water 0.9 m deep: N ~ 0.9 / d^2 (3D: 0.9 / d^3) fluid particles.
    const double d = emps::kDim == 3 ? std::cbrt(0.9 / want) : std::sqrt(0.9 / want);
    std::vector<std::string> set = {fmt::format("particles.spacing={}", d), fmt::format("time.dt={}", 0.3 * d / 15.0),
                                    "tank.width=1.0", "tank.height=1.0", "water.depth=0.9"};
    if (emps::kDim == 3) set.push_back("tank.depth=1.0");
    const double before = peakBytes();
    const char* tank = emps::kDim == 3 ? EMPS_SOURCE_DIR "/cases/3d/hydrostatic.toml" : EMPS_SOURCE_DIR "/cases/hydrostatic.toml";
    emps::Scene scene = emps::buildScene(emps::loadCaseTable(tank, set));
    emps::Simulation sim(scene, 1.0);
    scene.particles = {};
    for (int k = 0; k < 2; ++k) sim.step();
    const auto& p = sim.particles();
    const std::size_t n = p.size();
    double state = 0;
    emps::forEachField(p, [&](emps::FieldInfo, const auto& field) {
        state += static_cast<double>(field.capacity() * sizeof(field[0]));
    });
    const double peak = peakBytes() - before;
    std::printf("%12zu %12zu %14.0f %14.0f %16.2f\n", n, p.count(emps::Kind::Fluid), state / n, peak / n, peak / (1 << 30));
    std::fflush(stdout);
}
}  // namespace

int main(int argc, char** argv) {
    std::vector<double> counts;
    for (int a = 1; a < argc; ++a) counts.push_back(std::atof(argv[a]));
    if (counts.empty()) counts = {1e6, 1e7};
    std::printf("%12s %12s %14s %14s %16s\n", "particles", "fluid", "state B/part", "peak B/part", "peak GiB");
    std::fflush(stdout);
    for (double want : counts) {
        const pid_t child = fork();
        if (child < 0) return 1;
        if (child == 0) {
            measure(want);
            std::_Exit(0);
        }
        int status = 0;
        waitpid(child, &status, 0);
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return 1;
    }
}

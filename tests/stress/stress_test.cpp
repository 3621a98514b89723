// Numerical stability under stress (issue 6), label `stress`
// (./emps test -L stress, ~6 min); StressShort.* is the short version in the
// default suite. Maps and figures: docs/stability.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "sim/simulation.hpp"
#include "support.hpp"

using namespace emps;

namespace {
double maxOver(const Series& s, double t0, double t1) {
    double m = 0;
    for (const auto& [t, v] : s)
        if (t >= t0 && t <= t1) m = std::max(m, v);
    return m;
}

// A still tank over a long time: nothing may leave, the energy of the initial
// acoustic transient may only decay (a stable scheme has no source of energy
// in still water; growth is the start of an instability), the surface stays
// within one spacing of H (compression g H / c^2 = 1.3% = 4 mm, plus the
// lattice's half spacing), and the bed load within 2% of rho g H (the 1 cm
// tank of the validation test gives +0.5%; this one has H/d = 15 only).
void stillTank(double endTime) {
    const double d = 0.02;
    const RunResult r = cases_test::runCase(
        "hydrostatic.toml", {"particles.spacing=0.02", "time.dt=4e-4", "time.output_interval=0.25"}, endTime);
    ASSERT_EQ(r.status, "ok");
    const Series& ke = r.series.at("kinetic_energy");
    const double first = maxOver(ke, 0, 5), late = maxOver(ke, 0.75 * endTime, endTime),
                 before = maxOver(ke, 0.5 * endTime, 0.75 * endTime);
    std::printf("kinetic energy, J/m: max over 0-5 s %.3g, %.0f-%.0f s %.3g, %.0f-%.0f s %.3g\n", first, 0.5 * endTime,
                0.75 * endTime, before, 0.75 * endTime, endTime, late);
    EXPECT_LT(late, 0.01 * first);
    EXPECT_LE(late, before);
    const double H = r.summary["water_depth"].get<double>();
    EXPECT_NEAR(r.summary["water_level"].get<double>(), H, d);
    EXPECT_NEAR(r.summary["bottom_pressure"].get<double>() / r.summary["bottom_pressure_expected"].get<double>(), 1.0, 0.02);
}

// The dam break hitting a block on the bed (cases/dam_break_obstacle.toml):
// it must run through impact, run-up and plunge. Energy: the fluid cannot gain
// kinetic energy beyond the potential energy the column had above the bed,
// M g (2a)/2; the surge carries about half of it.
void obstacleImpact(const std::vector<std::string>& overrides) {
    const RunResult r = cases_test::runCase("dam_break_obstacle.toml", overrides);
    ASSERT_EQ(r.status, "ok");
    const double a = 0.1, rho = 1000, g = 9.81, mass = rho * a * 2 * a;
    const double potential = mass * g * a;
    const double peak = maxOver(r.series.at("kinetic_energy"), 0, 1e9);
    std::printf("peak kinetic energy %.3g J/m = %.2f of the column's potential energy\n", peak, peak / potential);
    EXPECT_LT(peak, potential);
}
}  // namespace

TEST(StressShort, StillTankTenSeconds) { stillTank(10.0); }
TEST(Stress, StillTankSixtySeconds) { stillTank(60.0); }

TEST(StressShort, DamBreakObstacleCoarse) { obstacleImpact({"particles.spacing=0.01", "time.dt=2e-4"}); }
TEST(Stress, DamBreakObstacle) { obstacleImpact({}); }

// The drop jet at twice the paper's inflow velocity (1.6 m/s, q = 0.08 m^2/s):
// a faster nappe, a harder impact on the bed. Must run, deliver its discharge
// (2%, as issue 3 asks of the paper's case) and pass it out (within 10%: after
// 6 s the pool is still filling towards its new depth).
TEST(Stress, DropJetDoubledInflow) {
    const RunResult r = cases_test::runCase(
        "drop_jet.toml", {"particles.spacing=0.01", "time.dt=2e-4", "inflow.velocity=1.6", "diagnostics.average_window=2"}, 6.0);
    ASSERT_EQ(r.status, "ok");
    const double qIn = r.summary["discharge_in"].get<double>(), target = r.summary["discharge_in_target"].get<double>();
    std::printf("q_in %.4f (target %.4f), q_out %.4f m^2/s\n", qIn, target, r.summary["discharge_out"].get<double>());
    EXPECT_NEAR(qIn / target, 1.0, 0.02);
    EXPECT_NEAR(r.summary["discharge_out"].get<double>() / qIn, 1.0, 0.10);
}

// The subcritical inflow of cases/critical_block.toml at d = 1 cm, at the
// velocity whose run blew up in session 20 (0.3417 m/s, Fr 0.28).
// - The buffer's depth must follow the water downstream, not its own
//   columns. Read at its own end, it rose to 24 cm over a 15-17 cm pool by
//   3 s and fed a fall of water into it (docs/validation.md). The buffer's
//   depth is whole layers (half a spacing off) and follows the water's
//   fluctuating depth over 0.5 s: 2 d of the mean surface (measured: 0.160
//   against 0.163 m).
// - The water the buffer feeds in must keep its volume: without the case's
//   density relaxation the carried density lets it settle into a packing
//   that holds 13-15% more particles per area than the lattice by 3-6 s
//   (1.145 here at 6 s; also at d = 5 mm); the summed density keeps it
//   within 2%, the relaxation here at 0.998. 5% allowed.
TEST(StressShort, SubcriticalInflowFollowsTheWaterDownstream) {
    const double d = 0.01, end = 6.0;
    const Scene scene = buildScene(loadCaseTable(
        cases_test::casePath("critical_block.toml"),
        {"particles.spacing=0.01", "time.dt=2e-4", "inflow.velocity=0.341667", "diagnostics.average_window=3"}));
    Simulation sim(scene, end);
    // The blocks' and the diagnostics' records at the case's output times, as a run writes them.
    const long outputEvery = stepsPer(scene.outputInterval, scene.fluid.dt);
    while (sim.time() < end - 1e-9) {
        sim.step();
        ASSERT_FALSE(sim.check().has_value()) << "at t = " << sim.time();
        if (sim.steps() % outputEvery == 0) sim.record();
    }
    nlohmann::json summary;
    std::map<std::string, Series> series;
    std::vector<NamedArray> arrays;
    sim.finish(summary, series, arrays);
    EXPECT_FALSE(summary["inflow_depth_at_bound"].get<bool>());
    // The mean surface where the buffer reads it (15 cm past its end at
    // x = -0.26 m), and over the 7 cm past the buffer where a fall would
    // stand. The bin at the buffer's end is left out: the water stands up to
    // 4 cm higher there, with either reading (docs/validation.md).
    double reach = 0, n = 0, highest = 0;
    for (const auto& pt : summary["surface_profile"]) {
        const double x = pt[0].get<double>(), z = pt[1].get<double>();
        if (x > -0.16 && x < -0.10) reach += z, n += 1;
        if (x > -0.25 && x < -0.18) highest = std::max(highest, z);
    }
    ASSERT_GT(n, 0);
    reach /= n;
    const double buffer = summary["inflow_depth"].get<double>();
    // Fluid particles per d^2 under water, over x = 0-0.5 m, z = 2-10 cm.
    const Particles& p = sim.particles();
    long inBox = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == Kind::Fluid && p.pos[i][0] > 0 && p.pos[i][0] < 0.5 && p.pos[i][kUp] > 0.02 && p.pos[i][kUp] < 0.10)
            ++inBox;
    const double packing = inBox * d * d / (0.5 * 0.08);
    std::printf("inflow depth %.3f m, mean surface at x = -0.16 to -0.10 m %.4f m, highest over -0.25 to -0.18 m %.4f m, "
                "packing %.3f\n",
                buffer, reach, highest, packing);
    EXPECT_NEAR(buffer, reach, 2 * d);
    EXPECT_LT(highest, reach + 2 * d);
    EXPECT_NEAR(packing, 1.0, 0.05);
}

// The map of docs/stability.md: the dam break with an obstacle at d = 1 cm
// over sound speed c and Courant number c dt / d, plain and with each aid.
// The case reader's limits rest on it: every point they admit must run to the
// end (c dt / d <= 0.3; with the collision model: <= 0.4; Mach <= 0.3), and the
// plain scheme must fail at 0.4 for the paper's c = 15 m/s (else the limit is
// needlessly tight). The whole map goes to stress_map.csv in the build folder.
TEST(Stress, SoundSpeedTimeStepMap) {
    const double d = 0.01, uMax = std::sqrt(2 * 9.81 * 0.2);
    const std::vector<double> speeds = {5, 10, 15, 30}, courants = {0.2, 0.3, 0.4, 0.5, 0.7, 1.0};
    const std::vector<std::pair<std::string, std::string>> aids = {
        {"plain", ""}, {"collision", "stability.collision=true"}, {"shifting", "stability.shifting=true"}};
    // One row a point (scripts/plot_stability_map.py draws it and makes the table).
    std::ofstream csv("stress_map.csv");
    csv << "aid,sound_speed,mach,courant,ran_to_end,simulated_time\n";
    for (const auto& [aid, set] : aids)
        for (double c : speeds)
            for (double cr : courants) {
                std::vector<std::string> o = {"particles.spacing=0.01", fmt::format("time.dt={}", cr * d / c),
                                              fmt::format("fluid.sound_speed={}", c), "numerics.enforce_limits=false",
                                              "time.output_interval=0.05"};
                if (!set.empty()) o.push_back(set);
                const RunResult r = cases_test::runCase("dam_break_obstacle.toml", o);
                const bool ok = r.status == "ok";
                csv << fmt::format("{},{},{:.3g},{},{},{:.4g}\n", aid, c, uMax / c, cr, ok ? 1 : 0,
                                   r.summary["simulated_time"].get<double>());
                const bool admitted = cr <= (aid == "collision" ? 0.4 : 0.3) + 1e-9 && uMax / c <= 0.3;
                if (admitted) {
                    EXPECT_TRUE(ok) << aid << ", c = " << c << ", c dt/d = " << cr << ": " << r.status;
                }
                if (set.empty() && c == 15 && cr == 0.4) {
                    EXPECT_FALSE(ok) << "plain at c dt/d = 0.4 ran: the limit 0.3 is too tight";
                }
            }
}

// Probes in 3D (run as 3d:...): at a point [x, y, z] of a lattice of known
// pressure and velocity they return it, with the component across (y) in
// the velocity and the summary, and a position with the 2D layout is refused.
#include <gtest/gtest.h>
#include <string>

#include "cases/case_file.hpp"
#include "cases/scene.hpp"
#include "diagnostics/probes.hpp"

using namespace emps;

namespace {
constexpr double kD = 0.005, kH = 0.1, kWidth = 0.05, kRho = 1000, kG = 9.81;

// Water 0.2 m long, kWidth across and H deep on a bed at z = 0, hydrostatic pressure, uniform velocity.
Particles stillWater(const Vec& u) {
    Particles p;
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 10; ++j)
            for (int k = 0; k < 20; ++k) {
                p.add(Vec((i + 0.5) * kD, (j + 0.5) * kD, (k + 0.5) * kD), u, Kind::Fluid);
                p.pressure.back() = kRho * kG * (kH - (k + 0.5) * kD);
            }
    p.add(Vec(0.1, 0.025, -0.5 * kD), Vec::Zero(), Kind::Wall);  // solids do not count
    p.pressure.back() = 1e9;
    return p;
}
}  // namespace

TEST(Probes3D, ReadAHydrostaticFieldAndAUniformFlowAtAPoint) {
    const Vec u(0.3, 0.2, -0.1), g(0, 0, -kG);
    const Particles p = stillWater(u);
    const double re = 2.1 * kD, exact = 1e-9 * kRho * kG * kH;
    // On the bed, in the middle and in a corner where the side wall meets it: rho g (H - z).
    EXPECT_NEAR(probePressure(p, Vec(0.1, 0.025, 0.0), re, kRho, g), kRho * kG * kH, exact);
    EXPECT_NEAR(probePressure(p, Vec(0.1, 0.025, 0.04), re, kRho, g), kRho * kG * (kH - 0.04), exact);
    EXPECT_NEAR(probePressure(p, Vec(0.1, 0.0, 0.0), re, kRho, g), kRho * kG * kH, exact);
    EXPECT_EQ(probePressure(p, Vec(0.1, 0.2, 0.05), re, kRho, g), 0.0);  // no water within r_e
    const Vec v = probeVelocity(p, Vec(0.05, 0.02, 0.05), re);
    EXPECT_NEAR((v - u).norm(), 0.0, 1e-12);
    EXPECT_NEAR(probeLevel(p, 0.1025, kD, kWidth), kH, 1e-12);  // the column's volume over its width and kWidth
}

TEST(Probes3D, SummaryGivesThePositionAndTheVelocityInThreeComponents) {
    FluidParams f;
    f.dt = 1e-3;
    f.gravity = Vec(0, 0, -kG);
    const ProbeSpec gauge{"u", Vec(0.05, 0.02, 0.05), ProbeSpec::Velocity, 0.0};
    Probes probes({gauge}, Resolution::of(kD, 2.1), f, kWidth);
    const Particles p = stillWater(Vec(0.3, 0.2, -0.1));
    for (long step = 1; step <= 3; ++step) probes.sample(p, {}, step * f.dt, step);
    const auto s = probes.summary();
    EXPECT_EQ(s[0]["position"], nlohmann::json({0.05, 0.02, 0.05}));
    const auto value = s[0]["series"][2][1];
    ASSERT_EQ(value.size(), 3u);  // [u, v, w]
    EXPECT_NEAR(value[0].get<double>(), 0.3, 1e-12);
    EXPECT_NEAR(value[1].get<double>(), 0.2, 1e-12);
    EXPECT_NEAR(value[2].get<double>(), -0.1, 1e-12);
    Probes copy({gauge}, Resolution::of(kD, 2.1), f, kWidth);
    copy.restore(probes.state());
    EXPECT_EQ(copy.summary(), s);
    nlohmann::json older = probes.state();
    older[0].erase("v");
    EXPECT_THROW(copy.restore(older), std::invalid_argument);
}

TEST(Probes3D, APositionWithoutItsYIsRefusedByItsKey) {
    const std::string tank = std::string(EMPS_SOURCE_DIR) + "/cases/3d/hydrostatic.toml";
    std::string error;
    try {
        buildScene(loadCaseTable(tank, {"probes.0.position=[0.075, 0.0]"}));
    } catch (const CaseError& e) {
        error = e.what();
    }
    EXPECT_NE(error.find("probes.0.position"), std::string::npos) << error;
}

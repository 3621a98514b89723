// Eddy centres on synthetic fields: a solid-body vortex off the grid's
// points is found where it is, with its sense of rotation, and the region
// centroid moves with the vortex by less than a cell, where the peak jumps.
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

#include "diagnostics/eddies.hpp"

using namespace emps;

namespace {
// Two vortices of opposite sense on a 1 cm grid, each a solid-body core of
// radius R with a 1/r outer flow: (xa, za) counter-clockwise, (xb, zb) clockwise.
MeanGrid twoVortices(double xa, double za, double xb, double zb) {
    MeanGrid g;
    g.cell = 0.01, g.nx = 60, g.nz = 20;
    g.u.resize(static_cast<std::size_t>(g.nx * g.nz));
    g.w.resize(g.u.size());
    const double R = 0.03;
    auto swirl = [&](double x, double z, double xc, double zc, double sense, double& u, double& w) {
        const double dx = x - xc, dz = z - zc, r2 = dx * dx + dz * dz;
        const double f = r2 < R * R ? 1.0 : R * R / r2;  // omega r inside, decaying outside
        u += -sense * f * dz;
        w += sense * f * dx;
    };
    for (int k = 0; k < g.nz; ++k)
        for (int i = 0; i < g.nx; ++i) {
            const double x = (i + 0.5) * g.cell, z = (k + 0.5) * g.cell;
            double u = 0, w = 0;
            swirl(x, z, xa, za, 1.0, u, w);
            swirl(x, z, xb, zb, -1.0, u, w);
            g.u[static_cast<std::size_t>(k * g.nx + i)] = u;
            g.w[static_cast<std::size_t>(k * g.nx + i)] = w;
        }
    return g;
}
}  // namespace

TEST(Eddies, RegionCentroidsFindBothVorticesWithTheirSense) {
    const auto eddies = eddyRegions(twoVortices(0.153, 0.097, 0.447, 0.104), 2, 0.6366);
    ASSERT_GE(eddies.size(), 2u);
    int ccw = 0, cw = 0;
    for (const Eddy& e : eddies) {
        if (e.circulation > 0 && std::abs(e.x - 0.153) < 0.005 && std::abs(e.z - 0.097) < 0.005) ++ccw;
        if (e.circulation < 0 && std::abs(e.x - 0.447) < 0.005 && std::abs(e.z - 0.104) < 0.005) ++cw;
    }
    EXPECT_EQ(ccw, 1);
    EXPECT_EQ(cw, 1);
}

TEST(Eddies, CentroidFollowsAVortexThatMovesLessThanACell) {
    double last = 0;
    for (int step = 0; step <= 5; ++step) {
        const double xc = 0.150 + 0.002 * step;
        const auto eddies = eddyRegions(twoVortices(xc, 0.1, 0.45, 0.1), 2, 0.6366);
        const auto it = std::find_if(eddies.begin(), eddies.end(), [](const Eddy& e) { return e.circulation > 0; });
        ASSERT_NE(it, eddies.end());
        EXPECT_NEAR(it->x, xc, 0.004) << "vortex at " << xc;
        if (step > 0) EXPECT_GT(it->x, last);  // moves on with the vortex, not in cell-sized jumps
        last = it->x;
    }
}

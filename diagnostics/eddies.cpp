#include "diagnostics/eddies.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace emps {

namespace {
// Below this share of the neighbourhood in water, Gamma-1 is too one-sided to mark a centre.
constexpr double kEddyWaterShare = 0.7;

struct Cells {
    const MeanGrid& g;
    double at(const std::vector<double>& f, int i, int k) const { return f[static_cast<std::size_t>(k * g.nx + i)]; }
    bool valid(int i, int k) const { return i >= 0 && k >= 0 && i < g.nx && k < g.nz && !std::isnan(at(g.u, i, k)); }
    // Vorticity dw/dx - du/dz by central differences; 0 where a neighbour is dry.
    double vorticity(int a, int b) const {
        if (!valid(a - 1, b) || !valid(a + 1, b) || !valid(a, b - 1) || !valid(a, b + 1)) return 0.0;
        return (at(g.w, a + 1, b) - at(g.w, a - 1, b)) / (2 * g.cell) - (at(g.u, a, b + 1) - at(g.u, a, b - 1)) / (2 * g.cell);
    }
};

bool byCirculation(const Eddy& a, const Eddy& b) { return std::abs(a.circulation) > std::abs(b.circulation); }
}  // namespace

std::vector<double> gamma1(const MeanGrid& g, int radius) {
    const Cells c{g};
    auto at = [&](const std::vector<double>& f, int i, int k) { return c.at(f, i, k); };
    auto valid = [&](int i, int k) { return c.valid(i, k); };
    std::vector<double> gamma(g.u.size(), 0.0);
    const int need = static_cast<int>((2 * radius + 1) * (2 * radius + 1) * kEddyWaterShare);
    for (int k = 0; k < g.nz; ++k)
        for (int i = 0; i < g.nx; ++i) {
            if (!valid(i, k)) continue;
            double sum = 0;
            int n = 0;
            for (int dk = -radius; dk <= radius; ++dk)
                for (int di = -radius; di <= radius; ++di) {
                    if ((di == 0 && dk == 0) || !valid(i + di, k + dk)) continue;
                    const double u = at(g.u, i + di, k + dk), w = at(g.w, i + di, k + dk);
                    const double speed = std::hypot(u, w);
                    if (speed <= 0) continue;
                    sum += (di * w - dk * u) / (std::hypot(di, dk) * speed);
                    ++n;
                }
            if (n >= need) gamma[static_cast<std::size_t>(k * g.nx + i)] = sum / n;
        }
    return gamma;
}

std::vector<Eddy> findEddies(const MeanGrid& g, int radius, double threshold) {
    const Cells c{g};
    auto valid = [&](int i, int k) { return c.valid(i, k); };
    const std::vector<double> gamma = gamma1(g, radius);
    std::vector<Eddy> eddies;
    for (int k = 0; k < g.nz; ++k)
        for (int i = 0; i < g.nx; ++i) {
            const double gi = std::abs(gamma[static_cast<std::size_t>(k * g.nx + i)]);
            if (gi < threshold) continue;
            bool peak = true;
            for (int dk = -radius; dk <= radius && peak; ++dk)
                for (int di = -radius; di <= radius && peak; ++di)
                    if (valid(i + di, k + dk) && std::abs(gamma[static_cast<std::size_t>((k + dk) * g.nx + i + di)]) > gi) peak = false;
            if (!peak) continue;
            // Circulation = integral of the vorticity over the neighbourhood.
            double circ = 0;
            for (int dk = -radius; dk <= radius; ++dk)
                for (int di = -radius; di <= radius; ++di) circ += c.vorticity(i + di, k + dk) * g.cell * g.cell;
            eddies.push_back({g.x0 + (i + 0.5) * g.cell, g.z0 + (k + 0.5) * g.cell, circ});
        }
    std::sort(eddies.begin(), eddies.end(), byCirculation);
    return eddies;
}

std::vector<Eddy> eddyRegions(const MeanGrid& g, int radius, double threshold) {
    const Cells c{g};
    const std::vector<double> gamma = gamma1(g, radius);
    std::vector<std::uint8_t> seen(gamma.size(), 0);
    std::vector<Eddy> eddies;
    std::vector<int> stack;
    for (std::size_t start = 0; start < gamma.size(); ++start) {
        if (seen[start] || std::abs(gamma[start]) < threshold) continue;
        const double sign = gamma[start] > 0 ? 1.0 : -1.0;
        double wsum = 0, xs = 0, zs = 0, circ = 0;
        stack.assign(1, static_cast<int>(start));
        seen[start] = 1;
        while (!stack.empty()) {
            const int cellIndex = stack.back();
            stack.pop_back();
            const int i = cellIndex % g.nx, k = cellIndex / g.nx;
            const double w = std::abs(gamma[static_cast<std::size_t>(cellIndex)]) - threshold;
            wsum += w;
            xs += w * (g.x0 + (i + 0.5) * g.cell);
            zs += w * (g.z0 + (k + 0.5) * g.cell);
            circ += c.vorticity(i, k) * g.cell * g.cell;
            for (int dk = -1; dk <= 1; ++dk)
                for (int di = -1; di <= 1; ++di) {
                    const int a = i + di, b = k + dk;
                    if (a < 0 || b < 0 || a >= g.nx || b >= g.nz) continue;
                    const auto n = static_cast<std::size_t>(b * g.nx + a);
                    if (!seen[n] && sign * gamma[n] >= threshold) {
                        seen[n] = 1;
                        stack.push_back(static_cast<int>(n));
                    }
                }
        }
        if (wsum > 0) eddies.push_back({xs / wsum, zs / wsum, circ});  // a region exactly at the threshold has no centre
    }
    std::sort(eddies.begin(), eddies.end(), byCirculation);
    return eddies;
}


}  // namespace emps

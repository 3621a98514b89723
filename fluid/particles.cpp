#include "fluid/particles.hpp"

#include <algorithm>

namespace emps {

namespace {
template <class T>
void applyOrder(std::vector<T>& field, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
    scratch.resize(order.size());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < order.size(); ++i) scratch[i] = field[order[i]];
    // Copy back rather than swap, so the field keeps its reserved capacity.
    std::copy(scratch.begin(), scratch.end(), field.begin());
}

template <class T>
void compact(std::vector<T>& field, const std::vector<std::uint8_t>& flag) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < field.size(); ++i)
        if (!flag[i]) field[w++] = field[i];
    field.resize(w);
}
}  // namespace

void Particles::reserve(std::size_t n) {
    pos.reserve(n);
    vel.reserve(n);
    pressure.reserve(n);
    numberDensity.reserve(n);
    kind.reserve(n);
    id.reserve(n);
    body.reserve(n);
}

void Particles::add(const Vec& p, const Vec& v, Kind k, std::int32_t bodyIndex) {
    pos.push_back(p);
    vel.push_back(v);
    pressure.push_back(0.0);
    numberDensity.push_back(0.0);
    kind.push_back(k);
    id.push_back(nextId++);
    body.push_back(bodyIndex);
}

void Particles::permute(const std::vector<std::uint32_t>& order) {
    // Scratch buffers keep their capacity across calls: no allocation once warm.
    static thread_local std::vector<Vec> sv;
    static thread_local std::vector<double> sd;
    static thread_local std::vector<Kind> sk;
    static thread_local std::vector<std::int64_t> si;
    static thread_local std::vector<std::int32_t> sb;
    applyOrder(pos, order, sv);
    applyOrder(vel, order, sv);
    applyOrder(pressure, order, sd);
    applyOrder(numberDensity, order, sd);
    applyOrder(kind, order, sk);
    applyOrder(id, order, si);
    applyOrder(body, order, sb);
}

std::size_t Particles::removeFlagged(const std::vector<std::uint8_t>& flag) {
    const std::size_t before = size();
    compact(pos, flag);
    compact(vel, flag);
    compact(pressure, flag);
    compact(numberDensity, flag);
    compact(kind, flag);
    compact(id, flag);
    compact(body, flag);
    return before - size();
}

std::size_t Particles::count(Kind k) const {
    return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

}  // namespace emps

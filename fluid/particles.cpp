#include "fluid/particles.hpp"

#include <algorithm>
#include <cstddef>
#include <new>
#include <type_traits>

namespace emps {

namespace {
// One scratch buffer of raw bytes serves every field (the widest is 16 bytes
// per particle), instead of one buffer per type.
template <class T>
void applyOrder(std::vector<T>& field, const std::vector<std::uint32_t>& order, std::vector<std::byte>& bytes) {
    static_assert(std::is_trivially_destructible_v<T> && alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);
    if (bytes.size() < order.size() * sizeof(T)) bytes.resize(order.size() * sizeof(T));
    T* scratch = reinterpret_cast<T*>(bytes.data());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < order.size(); ++i) new (scratch + i) T(field[order[i]]);
    // Copy back rather than swap, so the field keeps its reserved capacity.
    std::copy(scratch, scratch + order.size(), field.begin());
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
    // The scratch keeps its capacity across calls: no allocation once warm.
    static thread_local std::vector<std::byte> s;
    applyOrder(pos, order, s);
    applyOrder(vel, order, s);
    applyOrder(pressure, order, s);
    applyOrder(numberDensity, order, s);
    applyOrder(kind, order, s);
    applyOrder(id, order, s);
    applyOrder(body, order, s);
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

#include "fluid/particles.hpp"

#include <algorithm>
#include <cstddef>

#include "fluid/parallel.hpp"

namespace emps {

namespace {
// dst sized as src, with at least its capacity: after a swap the field keeps
// the reserve that was made for it.
template <class T>
void shape(std::vector<T>& dst, const std::vector<T>& src) {
    if (dst.capacity() < src.capacity()) dst.reserve(src.capacity());
    dst.resize(src.size());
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
    forEachField(*this, [&](FieldInfo, auto& field) { field.reserve(n); });
}

void Particles::add(const Vec& p, const Vec& v, Kind k, std::int32_t bodyIndex) {
    const auto values = std::make_tuple(p, v, 0.0, 0.0, k, nextId++, bodyIndex, 0.0);
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        (std::get<I>(fields()).push_back(std::get<I>(values)), ...);
    }(std::make_index_sequence<kFields.size()>{});
}

void Particles::permute(const std::vector<std::uint32_t>& order, Particles& spare) {
    forEachFieldPair(spare, *this, [](auto& to, const auto& from) { shape(to, from); });
    // Every field in one pass: one fork and join, each particle's fields read together.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < order.size(); ++i) {
        const std::uint32_t k = order[i];
        forEachFieldPair(spare, *this, [&](auto& to, const auto& from) { to[i] = from[k]; });
    }
    forEachFieldPair(*this, spare, [](auto& a, auto& b) { a.swap(b); });
}

// The fields are compacted side by side, each in place, in order: a serial
// compaction would hold the other threads idle.
std::size_t Particles::removeFlagged(const std::vector<std::uint8_t>& flag) {
    const std::size_t before = size();
    std::apply([&](auto&... field) { sideBySide([&](auto& f) { compact(f, flag); }, field...); }, fields());
    return before - size();
}

std::size_t Particles::count(Kind k) const {
    return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

}  // namespace emps

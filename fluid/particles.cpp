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

void Particles::permute(const std::vector<std::uint32_t>& order, Particles& spare) {
    shape(spare.pos, pos);
    shape(spare.vel, vel);
    shape(spare.pressure, pressure);
    shape(spare.numberDensity, numberDensity);
    shape(spare.kind, kind);
    shape(spare.id, id);
    shape(spare.body, body);
    // Every field in one pass: one fork and join, each particle's fields read together.
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < order.size(); ++i) {
        const std::uint32_t k = order[i];
        spare.pos[i] = pos[k];
        spare.vel[i] = vel[k];
        spare.pressure[i] = pressure[k];
        spare.numberDensity[i] = numberDensity[k];
        spare.kind[i] = kind[k];
        spare.id[i] = id[k];
        spare.body[i] = body[k];
    }
    pos.swap(spare.pos);
    vel.swap(spare.vel);
    pressure.swap(spare.pressure);
    numberDensity.swap(spare.numberDensity);
    kind.swap(spare.kind);
    id.swap(spare.id);
    body.swap(spare.body);
}

// The fields are compacted side by side, each in place, in order (serial,
// this held the other thread idle for 2% of a drop-jet run).
std::size_t Particles::removeFlagged(const std::vector<std::uint8_t>& flag) {
    const std::size_t before = size();
    sideBySide([&](auto& field) { compact(field, flag); }, pos, vel, pressure, numberDensity, id, body, kind);
    return before - size();
}

std::size_t Particles::count(Kind k) const {
    return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

}  // namespace emps

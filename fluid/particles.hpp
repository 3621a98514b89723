#pragma once
// Particle state as a structure of arrays: one contiguous array per field.
#include <array>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

#include "fluid/dim.hpp"

namespace emps {

// Fluid moves under the momentum equation; Wall is fixed and carries a
// pressure; Dummy is fixed and only completes the walls' support; Block moves
// rigidly with a body (coupling/); Inflow is fluid whose velocity is imposed
// (the inflow buffer) and which turns into Fluid when it leaves the buffer.
enum class Kind : std::uint8_t { Fluid = 0, Wall = 1, Dummy = 2, Block = 3, Inflow = 4 };
// The particles the momentum equation integrates.
constexpr bool isFluid(Kind k) { return k == Kind::Fluid; }
// Water in the wide sense: particles that move through the fixed boundaries.
constexpr bool isWater(Kind k) { return k == Kind::Fluid || k == Kind::Inflow; }
// The solid surfaces that carry a pressure: walls and blocks (dummies only fill the support).
constexpr bool isBoundary(Kind k) { return k == Kind::Wall || k == Kind::Block; }

// The per-particle fields, by the names the output and checkpoint files give
// them. inFrames: written to every output frame (the others only to checkpoints).
struct FieldInfo {
    const char* name;
    bool inFrames;
    const char* units;  // SI; "1" dimensionless, "" a label or an index
};

struct Particles {
    std::vector<Vec> pos;
    std::vector<Vec> vel;
    std::vector<double> pressure;
    std::vector<double> numberDensity;
    std::vector<Kind> kind;
    std::vector<std::int64_t> id;    // stable across reordering, inflow and outflow
    std::vector<std::int32_t> body;  // owning block for Kind::Block, else -1
    std::vector<double> densityChange;  // rho - rho0, kg/m^3, carried by the continuity density model (else 0)

    // The one list of fields: every pass over all of them iterates it (forEachField).
    static constexpr std::array<FieldInfo, 8> kFields = {{{"position", true, "m"},
                                                          {"velocity", true, "m/s"},
                                                          {"pressure", true, "Pa"},
                                                          {"number_density", true, "1"},
                                                          {"kind", true, ""},
                                                          {"id", true, ""},
                                                          {"body", false, ""},
                                                          {"density_change", false, "kg/m^3"}}};
    auto fields() { return std::tie(pos, vel, pressure, numberDensity, kind, id, body, densityChange); }
    auto fields() const { return std::tie(pos, vel, pressure, numberDensity, kind, id, body, densityChange); }

    std::size_t size() const { return pos.size(); }
    void reserve(std::size_t n);
    std::size_t capacity() const { return pos.capacity(); }
    // Appends one particle; id is assigned from a running counter.
    void add(const Vec& p, const Vec& v, Kind k, std::int32_t bodyIndex = -1);
    // Applies a permutation: new[i] = old[order[i]]. The new fields are
    // written into spare's, and the old ones left there (its nextId unused).
    void permute(const std::vector<std::uint32_t>& order, Particles& spare);
    // Removes the particles whose flag is set, keeping the others' order.
    std::size_t removeFlagged(const std::vector<std::uint8_t>& flag);
    std::size_t count(Kind k) const;

    std::int64_t nextId = 0;
};

// f(info, field) for every field of p, in the order of Particles::kFields.
template <class P, class F>
void forEachField(P& p, F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        (f(Particles::kFields[I], std::get<I>(p.fields())), ...);
    }(std::make_index_sequence<Particles::kFields.size()>{});
}
// f(a's field, b's field) for every field, pairwise.
template <class A, class B, class F>
void forEachFieldPair(A& a, B& b, F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        (f(std::get<I>(a.fields()), std::get<I>(b.fields())), ...);
    }(std::make_index_sequence<Particles::kFields.size()>{});
}

}  // namespace emps

#pragma once
// Particle state as a structure of arrays: one contiguous array per field.
#include <cstdint>
#include <vector>

#include "fluid/dim.hpp"

namespace emps {

// Fluid moves under the momentum equation; Wall is fixed and carries a
// pressure; Dummy is fixed and only completes the walls' support; Block moves
// rigidly with a body (coupling/); Inflow is fluid whose velocity is imposed
// (the inflow buffer) and which turns into Fluid when it leaves the buffer.
enum class Kind : std::uint8_t { Fluid = 0, Wall = 1, Dummy = 2, Block = 3, Inflow = 4 };

struct Particles {
    std::vector<Vec> pos;
    std::vector<Vec> vel;
    std::vector<double> pressure;
    std::vector<double> numberDensity;
    std::vector<Kind> kind;
    std::vector<std::int64_t> id;    // stable across reordering, inflow and outflow
    std::vector<std::int32_t> body;  // owning block for Kind::Block, else -1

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

}  // namespace emps

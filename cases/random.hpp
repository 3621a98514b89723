#pragma once
// Seeded draws that are the same on every machine: only mt19937_64's raw
// output is used, since the distributions of <random> differ between
// standard libraries.
#include <random>

namespace emps {

// Uniform in [0, 1), from the top 53 bits of one draw.
inline double unitDraw(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace emps

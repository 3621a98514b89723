#pragma once
// The numbers that follow from the particle spacing, computed in one place.
#include <cmath>

#include "fluid/dim.hpp"

namespace emps {

struct Resolution {
    double spacing = 0;        // d, m
    double re = 0;             // influence radius r_e = (r_e/d) d, m
    double volume = 0;         // particle volume d^dim (an area per metre of width in 2D)
    double wallThickness = 0;  // solid rows a wall needs: wall rows within r_e of the fluid, dummies within r_e of those

    static Resolution of(double spacing, double influenceRatio) {
        return {spacing, influenceRatio * spacing, std::pow(spacing, kDim), 2.0 * std::ceil(influenceRatio) * spacing};
    }
};

}  // namespace emps

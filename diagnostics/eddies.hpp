#pragma once
// Eddies of a mean velocity field on a grid, by the Gamma-1 criterion of
// Graftieaux, Michard & Grosjean (2001): Gamma1(P) = mean over the cells M
// near P of sin(angle(PM, U_M)); |Gamma1| near 1 marks a vortex centre.
#include <vector>

namespace emps {

struct MeanGrid {
    double x0 = 0, z0 = 0, cell = 0;
    int nx = 0, nz = 0;
    std::vector<double> u, w;  // nz x nx, row-major (z outer), NaN where no water
};

struct Eddy {
    double x, z, circulation;  // m, m, m^2/s (positive counter-clockwise in the x-z plane)
};

// Gamma1 on every cell (0 where the neighbourhood of `radius` cells holds too little water).
std::vector<double> gamma1(const MeanGrid& g, int radius);
// The local peaks of |Gamma1| above threshold, each with the circulation of
// the vorticity inside its neighbourhood (Stokes); largest |circulation| first.
std::vector<Eddy> findEddies(const MeanGrid& g, int radius, double threshold);
// One eddy per connected region (8-neighbours) of cells whose Gamma1 exceeds
// threshold with one sign: its centre the centroid of the region weighted by
// |Gamma1| - threshold, which moves continuously as the field changes (a
// cell joins the region with no weight) where a peak jumps from cell to
// cell; its circulation the vorticity summed over the region.
// Largest |circulation| first.
std::vector<Eddy> eddyRegions(const MeanGrid& g, int radius, double threshold);

}  // namespace emps

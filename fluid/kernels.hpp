#pragma once
// Pure formulas of the E-MPS scheme (docs/scheme.md; Koshizuka & Oka 1996;
// the source paper's eqs. 3-10). The loops that apply them are in solver.cpp.
#include <cmath>

namespace emps {

// The gradient's weight: the paper's eq. (5), w_grad(r) = r_e/r - r/r_e, or
// Wendland's C2 kernel of support r_e written as an MPS weight,
// w_grad(r) = r^2 (1 - r/r_e)^3 (w_grad/r^2 is then -W'(r)/r up to a factor,
// which n0_grad divides out; docs/scheme.md). Zero from r_e on.
enum class GradientWeight { paper, wendland };
inline double weightGrad(double r, double re, GradientWeight g = GradientWeight::paper) {
    if (r >= re) return 0.0;
    const double u = 1.0 - r / re;
    return g == GradientWeight::wendland ? r * r * u * u * u : re / r - r / re;
}

// Density / Laplacian weight, paper eq. (6): w(r) = r_e/r + r/r_e - 2 for r < r_e, else 0.
inline double weight(double r, double re) { return r < re ? re / r + r / re - 2.0 : 0.0; }

// Both weights from the squared distance, for the hot loops: one square root
// and one division, no branch. A branch on r < r_e is mispredicted for the
// listed pairs that lie in the skin, and each miss discards the square roots
// and divisions in flight.
struct PairWeights {
    double w;           // w(r)
    double gradOverR2;  // w_grad(r) / r^2
};
// Held by value in the loops: its constants then stay in registers (through a
// reference, every store into a double array might change r_e for the compiler).
struct PairKernel {
    double re, invRe, re2;
    bool wendland;  // GradientWeight::wendland: a run-long choice, well predicted
    explicit PairKernel(double radius, GradientWeight g = GradientWeight::paper)
        : re(radius), invRe(1.0 / radius), re2(radius * radius), wendland(g == GradientWeight::wendland) {}
    PairWeights both(double r2) const {
        const double inside = r2 < re2 ? 1.0 : 0.0;  // a select, not a jump
        const double r = std::sqrt(r2), q = 1.0 / r, a = re * q, b = r * invRe;
        return {inside * (a + b - 2.0), grad(inside, q, a, b)};
    }
    // The same operations as both(): the same bits.
    double gradOverR2(double r2) const {
        const double inside = r2 < re2 ? 1.0 : 0.0;
        const double r = std::sqrt(r2), q = 1.0 / r, a = re * q, b = r * invRe;
        return grad(inside, q, a, b);
    }
    double w(double r2) const {
        const double inside = r2 < re2 ? 1.0 : 0.0;
        const double r = std::sqrt(r2);
        return inside * (re / r + r * invRe - 2.0);
    }
private:
    // w_grad / r^2 from the terms of r that both() and gradOverR2() share.
    double grad(double inside, double q, double a, double b) const {
        if (wendland) {
            const double u = 1.0 - b;
            return inside * (u * u * u);
        }
        return inside * (a - b) * q * q;
    }
};

// Clamped equation of state, paper eqs. (9)-(10):
//   rho = rho0 n / n0,  P = c^2 (rho - rho0) if rho > rho0, else 0.
inline double eosPressure(double n, double n0, double c, double rho0) {
    const double rho = rho0 * n / n0;
    return rho > rho0 ? c * c * (rho - rho0) : 0.0;
}

// Reference values of a full, uncompressed lattice of spacing d (paper eqs. 7-8):
//   n0_grad = sum_j w_grad(|r_ij|), n0 = sum_j w(|r_ij|),
//   lambda0 = sum_j |r_ij|^2 w(|r_ij|) / sum_j w(|r_ij|).
struct Reference {
    double n0 = 0.0;
    double n0Grad = 0.0;
    double lambda0 = 0.0;
};
Reference referenceValues(double spacing, double re, GradientWeight g = GradientWeight::paper);

}  // namespace emps

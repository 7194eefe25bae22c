#pragma once
// One-dimensional point distributions for the wing grids.
#include <vector>

namespace flapwing::mesh {

// Ratio r of the geometric progression first * (1 + r + ... + r^(n-1)) = total (r < 1 allowed).
double geometric_ratio(double total, double first, int n);

// n + 1 points from 0 to total, first spacing `first`, constant ratio of consecutive spacings.
std::vector<double> geometric_points(double total, double first, int n);

// n + 1 points from 0 to total with the spacing `first` at 0 and `last` at total, both ends
// matched by slope: Vinokur's two-sided tanh (or tan, when the ends are coarser than uniform)
// stretching function (M. Vinokur, On one-dimensional stretching functions for
// finite-difference calculations, J. Comput. Phys. 50, 1983, 215-234). The end spacings come
// out within a few per cent of the asked ones for n >= 8; the ratio of consecutive spacings
// varies smoothly and stays near its asymptotic value exp(y / n) for the solved y.
std::vector<double> two_sided_points(double total, double first, double last, int n);

// Max over consecutive spacings of max(r, 1/r).
double max_spacing_ratio(const std::vector<double>& points);

}  // namespace flapwing::mesh

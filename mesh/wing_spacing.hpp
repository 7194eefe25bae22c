#pragma once
// One-dimensional point distributions for the wing grids.
#include <vector>

namespace flapwing::mesh {

// Ratio r of the geometric progression first * (1 + r + ... + r^(n-1)) = total (r < 1 allowed).
double geometric_ratio(double total, double first, int n);

// n + 1 points from 0 to total, first spacing `first`, constant ratio of consecutive spacings.
std::vector<double> geometric_points(double total, double first, int n);

}  // namespace flapwing::mesh

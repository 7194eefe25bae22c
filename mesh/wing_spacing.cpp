#include "mesh/wing_spacing.hpp"

#include <cmath>

#include "mesh/error.hpp"

namespace flapwing::mesh {

namespace {
// 1 + r + ... + r^(n-1), exact for r == 1.
double geometric_sum(double r, int n) {
  if (std::abs(r - 1.0) < 1e-12) return n;
  return std::expm1(n * std::log(r)) / (r - 1.0);
}
}  // namespace

double geometric_ratio(double total, double first, int n) {
  FLAPWING_ASSERT(n >= 1 && total > 0.0 && first > 0.0);
  const double target = total / first;
  if (n == 1) return 1.0;
  double lo = 1e-6, hi = 1.0;
  while (geometric_sum(hi, n) < target) hi *= 2.0;
  for (int it = 0; it < 200; ++it) {  // bisection: the sum is increasing in r
    const double mid = 0.5 * (lo + hi);
    (geometric_sum(mid, n) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<double> geometric_points(double total, double first, int n) {
  const double r = geometric_ratio(total, first, n);
  std::vector<double> s(n + 1, 0.0);
  double ds = first;
  for (int k = 1; k <= n; ++k, ds *= r) s[k] = s[k - 1] + ds;
  // Remove the round-off of the sum so that the last point is exactly `total`.
  const double scale = total / s[n];
  for (double& v : s) v *= scale;
  s[n] = total;
  return s;
}

}  // namespace flapwing::mesh

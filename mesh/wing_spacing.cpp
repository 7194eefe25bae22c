#include "mesh/wing_spacing.hpp"

#include <algorithm>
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

namespace {
// y > 0 with f(y) / y = b for f = sinh (b > 1) or f = sin (b < 1, y < pi): bisection.
double solve_vinokur(double b) {
  const bool hyperbolic = b > 1.0;
  auto g = [&](double y) { return (hyperbolic ? std::sinh(y) : std::sin(y)) / y - b; };
  double lo = 1e-12, hi = hyperbolic ? 1.0 : M_PI;
  if (hyperbolic)
    while (g(hi) < 0.0) hi *= 2.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    // g increases with y for sinh, decreases for sin.
    ((g(mid) < 0.0) == hyperbolic ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

std::vector<double> two_sided_points(double total, double first, double last, int n) {
  FLAPWING_ASSERT(n >= 2 && total > 0.0 && first > 0.0 && last > 0.0);
  // Vinokur's slopes s0 = 1 / (n ds0), s1 = 1 / (n ds1) of the normalised distribution.
  const double s0 = total / (n * first), s1 = total / (n * last);
  const double a = std::sqrt(s0 / s1), b = std::sqrt(s0 * s1);
  std::vector<double> s(n + 1, 0.0);
  double y = 0.0;
  if (std::abs(b - 1.0) > 1e-3) y = solve_vinokur(b);
  for (int m = 0; m <= n; ++m) {
    const double xi = double(m) / n;
    double u;
    if (b > 1.0 + 1e-3)
      u = 0.5 * (1.0 + std::tanh(y * (xi - 0.5)) / std::tanh(0.5 * y));
    else if (b < 1.0 - 1e-3)
      u = 0.5 * (1.0 + std::tan(y * (xi - 0.5)) / std::tan(0.5 * y));
    else
      u = xi * (1.0 + 2.0 * (b - 1.0) * (xi - 0.5) * (1.0 - xi));
    s[m] = total * u / (a + (1.0 - a) * u);
  }
  s[0] = 0.0;
  s[n] = total;
  return s;
}

double max_spacing_ratio(const std::vector<double>& p) {
  double r = 1.0;
  for (std::size_t m = 2; m < p.size(); ++m) {
    const double a = p[m - 1] - p[m - 2], b = p[m] - p[m - 1];
    r = std::max({r, a / b, b / a});
  }
  return r;
}

}  // namespace flapwing::mesh

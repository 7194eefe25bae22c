#include "mesh/naca.hpp"

#include <cmath>

namespace flapwing::mesh {

namespace {
// y_t = 5 t (a0 sqrt(x) + a1 x + a2 x^2 + a3 x^3 + a4 x^4), closed trailing edge.
constexpr double a0 = 0.2969, a1 = -0.1260, a2 = -0.3516, a3 = 0.2843, a4 = -0.1036;
}  // namespace

double naca00_half_thickness(double x, double t) {
  if (x <= 0.0) return 0.0;
  return 5.0 * t * (a0 * std::sqrt(x) + x * (a1 + x * (a2 + x * (a3 + x * a4))));
}

double naca00_half_thickness_slope(double x, double t) {
  return 5.0 * t * (0.5 * a0 / std::sqrt(x) + a1 + x * (2.0 * a2 + x * (3.0 * a3 + x * 4.0 * a4)));
}

}  // namespace flapwing::mesh

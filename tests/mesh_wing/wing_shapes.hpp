#pragma once
// Test deformations of the Heathcote wing: cantilever bending with spanwise shortening and a
// linear twist, as displacement of body-frame wall nodes.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace flapwing::test {

struct WingBending {
  double semi_span = 0.3;
  double tip_deflection = 0.1;  // m (1.0 c)
  double tip_twist = 10.0 * M_PI / 180.0;
  double twist_axis_x = 0.05;  // mid-chord (the plate's centre line)

  // Cantilever tip-load shape w = delta (3 eta^2 - eta^3) / 2, eta = y / b; the section moves
  // on the arc: u_y = -1/2 int_0^y w'^2; and turns by theta = theta_tip eta about x = x_a.
  std::array<double, 3> displacement(const std::array<double, 3>& x) const {
    const double eta = std::clamp(x[1] / semi_span, 0.0, 1.0), d = tip_deflection;
    const double w = d * (3 * eta * eta - eta * eta * eta) / 2;
    const double uy = -0.5 * (9 * d * d / (4 * semi_span)) *
                      (4 * std::pow(eta, 3) / 3 - std::pow(eta, 4) + std::pow(eta, 5) / 5);
    const double th = tip_twist * eta, c = std::cos(th), s = std::sin(th);
    const double rx = x[0] - twist_axis_x, rz = x[2];
    return {c * rx + s * rz - rx, uy, -s * rx + c * rz - rz + w};
  }
  std::vector<std::array<double, 3>> on(const std::vector<std::array<double, 3>>& pts) const {
    std::vector<std::array<double, 3>> d;
    for (const auto& p : pts) d.push_back(displacement(p));
    return d;
  }
};

}  // namespace flapwing::test

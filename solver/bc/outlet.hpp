#pragma once
// Pressure outlet as a ghost state: fixed static pressure p_b, velocity and temperature
// extrapolated from the interior. Reverse flow (relative normal velocity into the domain) is
// treated as an inlet of total pressure p_b and total temperature T_backflow, entering normal to
// the boundary (the usual "backflow" convention of pressure outlets).
#include "solver/bc/inlet.hpp"

namespace flapwing::solver {

// S: outward area vector, vgn = x_t . S grid volume flux of the face.
inline Vec5 ghost_pressure_outlet(const GasModel& gas, const Vec5& qi, const Vec3& S, double vgn,
                                  double p_b, double T_backflow) {
  const double area = S.norm();
  const Vec3 n = S / area;
  const double u_rel = velocity(qi).dot(n) - vgn / area;
  if (u_rel >= 0.0) return primitive(p_b, velocity(qi), qi[kT]);
  return ghost_total_inlet(gas, qi, p_b, T_backflow, -n);
}

}  // namespace flapwing::solver

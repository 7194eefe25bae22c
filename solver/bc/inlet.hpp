#pragma once
// Inflow boundaries as ghost states.
#include <algorithm>
#include <cmath>

#include "solver/gas_model.hpp"

namespace flapwing::solver {

// Fixed velocity and temperature; the pressure is extrapolated from the interior (subsonic).
inline Vec5 ghost_velocity_inlet(const Vec5& qi, const Vec3& u_in, double T_in) {
  return primitive(qi[kP], u_in, T_in);
}

// Fixed total pressure p0, total temperature T0 and flow direction (any length); static pressure
// extrapolated from the interior. Isentropic relations:
//   M^2 = 2/(gamma-1) ((p0/p)^((gamma-1)/gamma) - 1)  (computed with expm1/log1p, accurate at
//   low Mach),  T = T0 / (1 + (gamma-1)/2 M^2),  |u| = M c(T).
// p >= p0 (reverse pressure difference) gives zero velocity.
inline Vec5 ghost_total_inlet(const GasModel& gas, const Vec5& qi, double p0, double T0,
                              const Vec3& direction) {
  const double g = gas.gamma;
  const double p = qi[kP];
  const double m2 =
      std::max(0.0, 2.0 / (g - 1.0) * std::expm1((g - 1.0) / g * std::log1p((p0 - p) / p)));
  const double T = T0 / (1.0 + 0.5 * (g - 1.0) * m2);
  const double speed = std::sqrt(m2) * sound_speed(gas, T);
  return primitive(p, speed * direction.normalized(), T);
}

// Free-stream total temperature T0 = 1 + (gamma-1)/2 M^2 and total pressure
// p0 = p_inf (1 + (gamma-1)/2 M^2)^(gamma/(gamma-1)) in flapwing units (|u_inf| = 1, T_inf = 1).
inline double free_stream_total_temperature(const GasModel& gas) {
  return 1.0 + 0.5 * (gas.gamma - 1.0) * gas.mach * gas.mach;
}
inline double free_stream_total_pressure(const GasModel& gas) {
  return gas.free_stream_pressure() *
         std::pow(free_stream_total_temperature(gas), gas.gamma / (gas.gamma - 1.0));
}

}  // namespace flapwing::solver

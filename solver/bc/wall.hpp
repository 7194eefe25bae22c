#pragma once
// Wall boundaries as ghost states (PyFR style): the ghost primitive state is built from the
// interior state so that the common Roe flux and the viscous flux serve every face.
// The face state seen by the viscous flux is the average (q_i + q_g)/2.
#include "solver/types.hpp"

namespace flapwing::solver {

// No-slip adiabatic wall moving with the grid: u_g = 2 v_wall - u_i (face velocity = v_wall),
// p_g = p_i (zero normal pressure gradient), T_g = T_i (dT/dn = 0).
inline Vec5 ghost_no_slip_adiabatic_wall(const Vec5& qi, const Vec3& v_wall) {
  return primitive(qi[kP], 2.0 * v_wall - velocity(qi), qi[kT]);
}

// No-slip isothermal wall at temperature T_wall: as above with T_g = 2 T_wall - T_i.
inline Vec5 ghost_no_slip_isothermal_wall(const Vec5& qi, const Vec3& v_wall, double T_wall) {
  return primitive(qi[kP], 2.0 * v_wall - velocity(qi), 2.0 * T_wall - qi[kT]);
}

}  // namespace flapwing::solver

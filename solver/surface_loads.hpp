#pragma once
// Surface loads on a wall face, for force coefficients and the fluid-structure coupling
// (section 2 of Cho et al. 2016: "distributed loads are obtained by integrating the pressures and
// the skin friction over the surface").
//
// S is the wall-face area vector pointing out of the fluid domain (into the body), as for the
// ghost states. The force of the fluid on the body through the face is the momentum the fluid
// loses through it: the pressure part (p - p_ref) S and the viscous part -tau S, i.e. the
// momentum components of F - F_v of the face (F has no convective part on a wall). Subtracting
// p_ref (e.g. p_inf) does not change the force on a closed body and avoids round-off at low Mach.
// Reference dynamic pressure: rho_inf U_inf^2 / 2 = 1/2 in flapwing units.
#include "solver/viscous_flux.hpp"

namespace flapwing::solver {

// Pressure force on the body through the face: (p - p_ref) S.
inline Vec3 pressure_force(double p, double p_ref, const Vec3& S) {
  return (p - p_ref) * S;
}

// Viscous force on the body through the face: -tau S (tau from the face state and gradient).
inline Vec3 viscous_force(const GasModel& gas, const Vec5& q_face, const PrimitiveGradient& grad,
                          const Vec3& S) {
  return -viscous_flux(gas, q_face, grad, S).segment<3>(kMomX);
}

// Pressure coefficient C_p = (p - p_inf) / (rho_inf U_inf^2 / 2) = 2 (p - p_inf).
inline double pressure_coefficient(const GasModel& gas, double p) {
  return 2.0 * (p - gas.free_stream_pressure());
}

// Skin-friction vector C_f = tau_w / (rho_inf U_inf^2 / 2) = 2 tau n_b, n_b = -S/|S| the unit
// normal out of the body; its tangential part is the usual skin-friction coefficient.
inline Vec3 skin_friction(const GasModel& gas, const Vec5& q_face, const PrimitiveGradient& grad,
                          const Vec3& S) {
  return 2.0 * viscous_force(gas, q_face, grad, S) / S.norm();
}

}  // namespace flapwing::solver

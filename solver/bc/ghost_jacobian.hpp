#pragma once
// Jacobians dQ_g/dQ_i of the ghost states with respect to the interior state, for the implicit
// boundary operator: the boundary-face flux F(Q_i, Q_g(Q_i)) linearises to
//   dF/dQ_i = A+(Q_i) + A-(Q_g) dQ_g/dQ_i      (solver/flux_jacobian.hpp).
// Boundary data (wall velocity, p_b, free stream, ...) are constants here.
#include <cmath>

#include "solver/bc/farfield.hpp"
#include "solver/bc/inlet.hpp"

namespace flapwing::solver {

// No-slip adiabatic wall: diag(1, -1, -1, -1, 1).
inline Mat5 ghost_no_slip_adiabatic_wall_jacobian() {
  Vec5 d;
  d << 1.0, -1.0, -1.0, -1.0, 1.0;
  return d.asDiagonal();
}

// No-slip isothermal wall: diag(1, -1, -1, -1, -1).
inline Mat5 ghost_no_slip_isothermal_wall_jacobian() {
  Vec5 d;
  d << 1.0, -1.0, -1.0, -1.0, -1.0;
  return d.asDiagonal();
}

// Symmetry: velocity block I - 2 n n^T, identity on p and T.
inline Mat5 ghost_symmetry_jacobian(const Vec3& S) {
  const Vec3 n = S.normalized();
  Mat5 j = Mat5::Identity();
  j.block<3, 3>(kU, kU) -= 2.0 * n * n.transpose();
  return j;
}

// Far field with the eigen-system frozen at Q_i: Q_g = Q_i + P (Q_inf - Q_i) => I - P, where P
// projects onto the incoming preconditioned waves. Exact derivative at Q_i = Q_inf.
inline Mat5 ghost_far_field_jacobian(const GasModel& gas, const Vec5& qi, const Vec3& S, double vgn,
                                     double ur_floor, bool precondition) {
  const WeissSmithEigensystem es = far_field_waves(gas, qi, S, vgn, ur_floor, precondition);
  const double f0 = incoming(es.convective()), fp = incoming(es.plus()), fm = incoming(es.minus());
  Mat5 j;
  for (int k = 0; k < 5; ++k) j.col(k) = Vec5::Unit(k) - es.apply(Vec5::Unit(k), f0, fp, fm);
  return j;
}

// Velocity inlet: only the extrapolated pressure depends on Q_i.
inline Mat5 ghost_velocity_inlet_jacobian() {
  Mat5 j = Mat5::Zero();
  j(kP, kP) = 1.0;
  return j;
}

// Total-condition inlet: p_g = p_i, T_g = T0 (p/p0)^((gamma-1)/gamma), |u_g| = sqrt(2 c_p (T0 -
// T_g)), so only the p column is non-zero: dT/dp = k T/p, d|u|/dp = -c_p k T/(p |u|), k =
// (gamma-1)/gamma. Zero velocity (p >= p0) has no velocity and temperature sensitivity.
inline Mat5 ghost_total_inlet_jacobian(const GasModel& gas, const Vec5& qi, double p0, double T0,
                                       const Vec3& direction) {
  const Vec5 qg = ghost_total_inlet(gas, qi, p0, T0, direction);
  Mat5 j = Mat5::Zero();
  j(kP, kP) = 1.0;
  const double speed = velocity(qg).norm();
  if (speed > 0.0) {
    const double k = (gas.gamma - 1.0) / gas.gamma;
    const double dTdp = k * qg[kT] / qg[kP];
    j(kT, kP) = dTdp;
    j.block<3, 1>(kU, kP) = (-gas.cp() * dTdp / speed) * direction.normalized();
  }
  return j;
}

// Pressure outlet: outflow diag(0, 1, 1, 1, 1); reverse flow as the total inlet (p_b, T_backflow).
inline Mat5 ghost_pressure_outlet_jacobian(const GasModel& gas, const Vec5& qi, const Vec3& S,
                                           double vgn, double p_b, double T_backflow) {
  const double area = S.norm();
  const Vec3 n = S / area;
  const double u_rel = velocity(qi).dot(n) - vgn / area;
  if (u_rel < 0.0) return ghost_total_inlet_jacobian(gas, qi, p_b, T_backflow, -n);
  Mat5 j = Mat5::Identity();
  j(kP, kP) = 0.0;
  return j;
}

}  // namespace flapwing::solver

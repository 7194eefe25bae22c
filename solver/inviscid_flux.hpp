#pragma once
// Physical (Euler) flux through a moving face, and its analytic Jacobian in primitive variables.
//
// S is the face area vector (normal times area, not normalised) and vgn = x_t . S is the grid
// volume flux of the face (normal grid velocity times area; ALE, swept volume rate for the GCL).
// With theta = u.S - vgn the flux of eq. (1) is
//   F = ( rho theta,  rho u theta + p S,  rho E theta + p u.S )
//     = ( rho theta,  rho u theta + p S,  rho H theta + p vgn ).
#include "solver/gas_model.hpp"

namespace flapwing::solver {

// rho and H: the state's density and total enthalpy (when the caller has them).
inline Vec5 inviscid_flux(const Vec5& q, double rho, double H, const Vec3& S, double vgn) {
  const Vec3 u = velocity(q);
  const double theta = u.dot(S) - vgn;
  const double mass = rho * theta;
  Vec5 f;
  f[kRho] = mass;
  f.segment<3>(kMomX) = mass * u + q[kP] * S;
  f[kRhoE] = mass * H + q[kP] * vgn;
  return f;
}
inline Vec5 inviscid_flux(const GasModel& gas, const Vec5& q, const Vec3& S, double vgn) {
  return inviscid_flux(q, density(gas, q), total_enthalpy(gas, q), S, vgn);
}

// A = dF/dQ of inviscid_flux (Q = (p,u,v,w,T)), analytic:
//   dF1/dp = rho_p theta,           dF1/du_j = rho S_j,                  dF1/dT = rho_T theta
//   dFm/dp = rho_p u_m theta + S_m, dFm/du_j = rho theta d_mj + rho u_m S_j, dFm/dT = rho_T u_m
//   theta dF5/dp = rho_p H theta + vgn,   dF5/du_j = rho u_j theta + rho H S_j, dF5/dT = (rho_T H +
//   rho c_p) theta
inline Mat5 inviscid_flux_jacobian(const GasModel& gas, const Vec5& q, const Vec3& S, double vgn) {
  const double rho = density(gas, q);
  const double rho_p = rho / q[kP];
  const double rho_T = -rho / q[kT];
  const Vec3 u = velocity(q);
  const double theta = u.dot(S) - vgn;
  const double H = total_enthalpy(gas, q);
  Mat5 a;
  a(0, 0) = rho_p * theta;
  a(0, 4) = rho_T * theta;
  a(4, 0) = rho_p * H * theta + vgn;
  a(4, 4) = (rho_T * H + rho * gas.cp()) * theta;
  for (int j = 0; j < 3; ++j) {
    a(0, 1 + j) = rho * S[j];
    a(4, 1 + j) = rho * (u[j] * theta + H * S[j]);
  }
  for (int m = 0; m < 3; ++m) {
    a(1 + m, 0) = rho_p * u[m] * theta + S[m];
    a(1 + m, 4) = rho_T * u[m] * theta;
    for (int j = 0; j < 3; ++j) a(1 + m, 1 + j) = rho * u[m] * S[j];
    a(1 + m, 1 + m) += rho * theta;
  }
  return a;
}

}  // namespace flapwing::solver

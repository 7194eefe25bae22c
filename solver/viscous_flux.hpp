#pragma once
// Viscous flux of eq. (1) through a face (central discretisation; independent of grid velocity).
//
//   tau = mu (grad u + grad u^T) - 2/3 mu (div u) I      (Stokes hypothesis)
//   q_heat = -k grad T                                   (Fourier)
//   F_v = ( 0,  tau S,  (tau u) . S + k grad T . S )
// with mu = viscosity(T), k = conductivity(T) at the face temperature (solver/gas_model.hpp).
// The residual of a cell is sum(F . S) - sum(F_v . S) over its faces.
#include <algorithm>
#include <array>

#include "solver/gas_model.hpp"

namespace flapwing::solver {

// Gradients at a face: grad[0] = grad u, grad[1] = grad v, grad[2] = grad w, grad[3] = grad T,
// each a Cartesian gradient (d/dx, d/dy, d/dz).
using PrimitiveGradient = std::array<Vec3, 4>;

inline Vec5 viscous_flux(const GasModel& gas, const Vec5& q_face, const PrimitiveGradient& grad,
                         const Vec3& S) {
  const double T = q_face[kT];
  const double mu = viscosity(gas, T);
  const double k = conductivity(gas, T);
  Eigen::Matrix3d g;  // g(i, j) = d u_i / d x_j
  for (int i = 0; i < 3; ++i) g.row(i) = grad[i].transpose();
  const double div = g.trace();
  Eigen::Matrix3d tau = mu * (g + g.transpose());
  tau.diagonal().array() -= (2.0 / 3.0) * mu * div;
  const Vec3 tS = tau * S;  // tau is symmetric
  Vec5 f;
  f[kRho] = 0.0;
  f.segment<3>(kMomX) = tS;
  f[kRhoE] = velocity(q_face).dot(tS) + k * grad[3].dot(S);
  return f;
}

// Thin-layer approximation of the viscous flux for the implicit operator (Pulliam & Steger,
// AIAA J. 18(2), 1980; Pulliam & Chaussee, JCP 39, 1981), in primitive variables: with only the
// derivative across the face, d/dn ~ (.)_R - (.)_L over dn = V/|S| (V: a volume associated with
// the face, e.g. the mean of the two cell volumes),
//   F_v ~ N (Q_R - Q_L),   N = |S|^2 / V * [ 0  0                     0 ]
//                                          [ 0  mu (I + n n^T / 3)     0 ]
//                                          [ 0  u^T mu (I + n n^T / 3) k ]
// frozen at the face state q. dF_v/dQ_R ~ N and dF_v/dQ_L ~ -N.
// Written out entry by entry: (s2/V) mu (I + n n^T/3) = (s2/V) mu I + (mu/(3V)) S S^T.
inline Mat5 viscous_jacobian_thin_layer(const GasModel& gas, const Vec5& q, const Vec3& S,
                                        double volume) {
  const double T = q[kT];
  const double mu = viscosity(gas, T);
  const double k = conductivity(gas, T);
  const double s2 = S.squaredNorm();
  const double diag = s2 * mu / volume, outer = mu / (3.0 * volume);
  const Vec3 u = velocity(q);
  const double uS = u.dot(S);
  Mat5 N;
  for (int r = 0; r < 5; ++r) N(r, 0) = 0.0;
  for (int a = 0; a < 3; ++a) {
    N(0, 1 + a) = 0.0;
    for (int b = 0; b < 3; ++b) N(1 + b, 1 + a) = outer * S[b] * S[a];
    N(1 + a, 1 + a) += diag;
    N(4, 1 + a) = diag * u[a] + outer * uS * S[a];  // u^T (block)
    N(1 + a, 4) = 0.0;
  }
  N(0, 4) = 0.0;
  N(4, 4) = (s2 / volume) * k;
  return N;
}

// Viscous spectral radius for local time steps and diagonal implicit operators:
//   rho_v = max(4/3, gamma/Pr) mu |S|^2 / (rho V),
// the larger of the momentum diffusivity 4/3 mu/rho and the thermal diffusivity of the energy
// equation k/(rho c_v) = gamma mu/(Pr rho) (cf. Blazek, "Computational Fluid Dynamics: Principles
// and Applications", ch. 6, whose max(4/3, gamma) mu/Pr agrees for Pr = 1). In conservative
// variables the diagonal viscous operator is rho_v I; in primitive variables use rho_v dw_dq(q).
inline double viscous_spectral_radius(const GasModel& gas, const Vec5& q, const Vec3& S,
                                      double volume) {
  const double rho = density(gas, q);
  const double mu = viscosity(gas, q[kT]);
  return std::max(4.0 / 3.0, gas.gamma / gas.prandtl) * mu * S.squaredNorm() / (rho * volume);
}

}  // namespace flapwing::solver

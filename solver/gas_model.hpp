#pragma once
// Calorically perfect gas in flapwing's non-dimensional variables.
//
// Non-dimensionalisation (free-stream reference, lengths by the reference length L):
//   rho* = rho / rho_inf,  u* = u / U_inf,  T* = T / T_inf,  p* = p / (rho_inf U_inf^2),
//   E* = E / U_inf^2,  t* = t U_inf / L,  mu* = mu / (mu_inf Re),  Re = rho_inf U_inf L / mu_inf.
// With M = U_inf / c_inf (c_inf^2 = gamma R_dim T_inf) the equation of state becomes
//   p* = rho* T* / (gamma M^2),  i.e. R* = 1 / (gamma M^2),
//   c*^2 = gamma R* T* = T* / M^2,  c_p* = gamma R* / (gamma - 1) = 1 / ((gamma - 1) M^2),
// and the free stream is rho = 1, |u| = 1, T = 1, p = 1 / (gamma M^2).
// Viscous terms: mu*(T) = f(T*) / Re with f = 1 (constant) or Sutherland's law
//   f(T) = T^{3/2} (1 + S) / (T + S),  S = S_dim / T_inf_dim,
// conductivity k* = mu* c_p* / Pr, so the Fourier heat flux is -k* grad T*.
// M and Re are independent inputs: a water flow at Re 3e4 runs as a low-Mach gas (M 0.01-0.1).
// Pressure is stored as absolute pressure (p_inf = 1/(gamma M^2)); at M = 0.01 this costs about
// four of the sixteen digits in pressure differences, which is acceptable in double precision.
#include <cmath>
#include <string>

#include "mesh/error.hpp"
#include "solver/types.hpp"

namespace flapwing::solver {

enum class ViscosityLaw { Constant, Sutherland };

struct GasModel {
  double gamma = 1.4;       // ratio of specific heats
  double mach = 0.1;        // free-stream Mach number M = U_inf / c_inf
  double reynolds = 1.0e4;  // Re = rho_inf U_inf L / mu_inf; +infinity gives mu = 0
  double prandtl = 0.72;    // laminar Prandtl number
  ViscosityLaw viscosity_law = ViscosityLaw::Constant;
  double sutherland_ratio = 110.4 / 288.15;  // S / T_inf (air: S = 110.4 K, T_inf = 288.15 K)

  // R* = 1 / (gamma M^2).
  double gas_constant() const { return 1.0 / (gamma * mach * mach); }
  // c_p* = gamma R* / (gamma - 1).
  double cp() const { return gamma * gas_constant() / (gamma - 1.0); }
  // c_v* = R* / (gamma - 1).
  double cv() const { return gas_constant() / (gamma - 1.0); }
  // Free-stream pressure 1 / (gamma M^2) (rho_inf = T_inf = 1).
  double free_stream_pressure() const { return gas_constant(); }

  // Throws InputError naming the offending parameter.
  void validate() const {
    auto bad = [](const char* what, double v) {
      throw InputError(std::string("gas model: ") + what + " = " + std::to_string(v) +
                       " is out of range");
    };
    if (!(gamma > 1.0)) bad("gamma (must be > 1)", gamma);
    if (!(mach > 0.0)) bad("mach (must be > 0)", mach);
    if (!(reynolds > 0.0)) bad("reynolds (must be > 0)", reynolds);
    if (!(prandtl > 0.0)) bad("prandtl (must be > 0)", prandtl);
    if (viscosity_law == ViscosityLaw::Sutherland && !(sutherland_ratio > 0.0))
      bad("sutherland_ratio S/T_inf (must be > 0)", sutherland_ratio);
  }
};

// rho = p / (R T).
inline double density(const GasModel& gas, const Vec5& q) {
  return q[kP] / (gas.gas_constant() * q[kT]);
}

// c^2 = gamma R T.
inline double sound_speed_squared(const GasModel& gas, double T) {
  return gas.gamma * gas.gas_constant() * T;
}
inline double sound_speed(const GasModel& gas, double T) {
  return std::sqrt(sound_speed_squared(gas, T));
}

// H = c_p T + |u|^2 / 2.
inline double total_enthalpy(const GasModel& gas, const Vec5& q) {
  return gas.cp() * q[kT] + 0.5 * velocity(q).squaredNorm();
}

// Primitive (p,u,v,w,T) -> conservative (rho, rho u, rho v, rho w, rho E), rho E = rho H - p.
// (The same from the state's density and total enthalpy when the caller has them.)
inline Vec5 to_conservative(const Vec5& q, double rho, double H) {
  Vec5 w;
  w[kRho] = rho;
  w.segment<3>(kMomX) = rho * velocity(q);
  w[kRhoE] = rho * H - q[kP];
  return w;
}
inline Vec5 to_conservative(const GasModel& gas, const Vec5& q) {
  return to_conservative(q, density(gas, q), total_enthalpy(gas, q));
}

// Conservative -> primitive: p = (gamma - 1)(rho E - rho |u|^2 / 2), T = p / (rho R).
inline Vec5 to_primitive(const GasModel& gas, const Vec5& w) {
  const double rho = w[kRho];
  const Vec3 u = w.segment<3>(kMomX) / rho;
  const double p = (gas.gamma - 1.0) * (w[kRhoE] - 0.5 * rho * u.squaredNorm());
  return primitive(p, u, p / (rho * gas.gas_constant()));
}

// Analytic dW/dQ for the ideal gas (rho_p = 1/(R T), rho_T = -rho/T):
//   [ rho_p          0      0      0      rho_T              ]
//   [ rho_p u        rho    0      0      rho_T u            ]
//   [ rho_p v        0      rho    0      rho_T v            ]
//   [ rho_p w        0      0      rho    rho_T w            ]
//   [ rho_p H - 1    rho u  rho v  rho w  rho_T H + rho c_p  ]
// (Weiss & Smith, AIAA J. 33(11), 1995; their Gamma differs only in the first column.)
inline Mat5 dw_dq(const GasModel& gas, const Vec5& q) {
  const double rho = density(gas, q);
  const double rho_p = rho / q[kP];
  const double rho_T = -rho / q[kT];
  const double H = total_enthalpy(gas, q);
  const Vec3 u = velocity(q);
  Mat5 m = Mat5::Zero();
  m(0, 0) = rho_p;
  m(0, 4) = rho_T;
  for (int i = 0; i < 3; ++i) {
    m(1 + i, 0) = rho_p * u[i];
    m(1 + i, 1 + i) = rho;
    m(1 + i, 4) = rho_T * u[i];
    m(4, 1 + i) = rho * u[i];
  }
  m(4, 0) = rho_p * H - 1.0;
  m(4, 4) = rho_T * H + rho * gas.cp();
  return m;
}

// dQ = (dW/dQ)^{-1} dW at state q, analytic (no matrix inversion):
//   drho = dW0,  du = (dm - u drho)/rho,  dp = (gamma-1)(d(rho E) - u.dm + |u|^2 drho / 2),
//   dT = (dp - R T drho) / (rho R).
inline Vec5 dq_from_dw(const GasModel& gas, const Vec5& q, const Vec5& dw) {
  const double R = gas.gas_constant();
  const double rho = q[kP] / (R * q[kT]);
  const Vec3 u = velocity(q);
  const Vec3 dm = dw.segment<3>(kMomX);
  const double drho = dw[kRho];
  const double dp = (gas.gamma - 1.0) * (dw[kRhoE] - u.dot(dm) + 0.5 * u.squaredNorm() * drho);
  return primitive(dp, (dm - u * drho) / rho, (dp - R * q[kT] * drho) / (rho * R));
}

// f(T) = mu / mu_inf.
inline double viscosity_ratio(const GasModel& gas, double T) {
  if (gas.viscosity_law == ViscosityLaw::Constant) return 1.0;
  const double S = gas.sutherland_ratio;
  return T * std::sqrt(T) * (1.0 + S) / (T + S);
}

// mu* = f(T) / Re.
inline double viscosity(const GasModel& gas, double T) {
  return viscosity_ratio(gas, T) / gas.reynolds;
}

// k* = mu* c_p* / Pr.
inline double conductivity(const GasModel& gas, double T) {
  return viscosity(gas, T) * gas.cp() / gas.prandtl;
}

// A state the gas model can use: finite, p > 0 and T > 0 (for run-time checks by the caller).
inline bool is_physical(const Vec5& q) {
  return q.allFinite() && q[kP] > 0.0 && q[kT] > 0.0;
}

// Free-stream primitive state moving along the unit vector `direction` (|u| = 1, T = 1).
inline Vec5 free_stream(const GasModel& gas, const Vec3& direction) {
  return primitive(gas.free_stream_pressure(), direction.normalized(), 1.0);
}

}  // namespace flapwing::solver

namespace flapwing::solver::kernels {

// The gas constants the closed-form kernels use, computed once (GasModel computes R and c_p on
// every call) with each reciprocal taken once: R, c_p, gamma, gamma - 1, 1/c_p, 1/R, 1/(gamma R).
struct GasConstants {
  double R, cp, gamma, gm1, inv_cp, inv_R, inv_gR;
  explicit GasConstants(const GasModel& gas)
      : R(gas.gas_constant()),
        cp(gas.cp()),
        gamma(gas.gamma),
        gm1(gas.gamma - 1.0),
        inv_cp(1.0 / cp),
        inv_R(1.0 / R),
        inv_gR(1.0 / (gamma * R)) {}
};

}  // namespace flapwing::solver::kernels

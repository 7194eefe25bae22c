#pragma once
// Point functions of the diagonalised AF-ADI operator (numerics.implicit = "diagonal";
// Pulliam & Chaussee, J. Comput. Phys. 39:347-363, 1981, extended to the Weiss-Smith
// preconditioned dual-time system; the line solves are in solver/af_adi.cpp, solve_diagonal).
//
// Dual-time preconditioner. The AF-ADI factors use N = c_tau Gamma + c_t dW/dQ with
// c_tau = V/dtau and c_t = a0 V/dt (solver/af_adi.hpp). Gamma and dW/dQ differ only in the
// density derivative of the dp column (Theta instead of rho_p, solver/weiss_smith.hpp), so
//   N = (c_tau + c_t) G,  G = Weiss-Smith matrix with Theta' = (c_tau Theta + c_t rho_p) /
//   (c_tau + c_t),
// i.e. G is Gamma with an effective reference velocity, 1/Ur'^2 = Theta' - 1/(c_p T), and
// b' = Ur'^2/c^2 = b (1 + r) / (1 + r b) with r = c_t/c_tau and b = Ur^2/c^2 (b' = 1 without
// preconditioning): dual_time_ur_ratio, weiss_smith_apply_ratio (G x), weiss_smith_solve_ratio
// (G^-1 x). Every Weiss-Smith matrix here is given by its b = Ur^2/c^2 <= 1.
//
// Characteristic variables. For a unit normal n, relative normal velocity U and a Weiss-Smith
// matrix Gamma_b, Gamma_b^-1 A (A = dF/dQ per unit area) is T Lambda T^-1 with eigenvalues U, U,
// U, u' +- c' (WS95) and the six characteristic variables (the two shear waves are carried as
// the tangential velocity vector, which avoids choosing tangent vectors; T is 5x6 and T^-1 6x5
// with T T^-1 = I):
//   w_0..2 = du - (n.du) n              (shear, eigenvalue U; the normal part of w_0..2 is zero)
//   w_3    = dT - phi dp                (entropy, U),  phi = (gamma - 1) T / (rho c^2)
//   w_4    =  (dp + rho (l+ - b U) n.du) / (2 rho c')   (acoustic, l+ = u' + c')
//   w_5    = -(dp + rho (l- - b U) n.du) / (2 rho c')   (acoustic, l- = u' - c')
// and back: dp = rho (w_4 (l+ - U) + w_5 (l- - U)), du = w_0..2 + (w_4 + w_5) n,
// dT = w_3 + phi dp (the eigenvectors of WeissSmithEigensystem, solver/weiss_smith.hpp).
// solve_diagonal uses the b of the Roe dissipation in each direction (Gamma_d), so that the
// split A+- = Gamma_d T Lambda+- T^-1 is the Roe flux's first-order Jacobian with its
// dissipation |S| Gamma_d |Gamma_d^-1 A|, and the time term N enters through
// C = T^-1 Gamma_d^-1 N T (exact, not diagonal in the acoustic columns).
#include <algorithm>
#include <array>
#include <cmath>

#include "solver/gas_model.hpp"
#include "solver/weiss_smith.hpp"

namespace flapwing::solver {

// b' = Ur'^2/c^2 of G = N/(c_tau + c_t) from the cell's Theta of Gamma: 1/Ur'^2 = Theta' -
// 1/(c_p T), Theta' = (c_tau Theta + c_t rho_p)/(c_tau + c_t); clipped to 1 (Theta >= rho_p).
inline double dual_time_ur_ratio(const GasModel& gas, const Vec5& q, double theta, double c_tau,
                                 double c_t) {
  const double rho_p = 1.0 / (gas.gas_constant() * q[kT]);
  const double theta_eff = (c_tau * theta + c_t * rho_p) / (c_tau + c_t);
  const double inv_ur2 = theta_eff - 1.0 / (gas.cp() * q[kT]);
  return std::min(1.0, 1.0 / (sound_speed_squared(gas, q[kT]) * inv_ur2));
}

// G^-1 x for the Weiss-Smith matrix G with Ur^2/c^2 = b (weiss_smith_solve with b given).
inline Vec5 weiss_smith_solve_ratio(const GasModel& gas, const Vec5& q, double b, const Vec5& x) {
  Vec5 y = dq_from_dw(gas, q, x);
  const double phi =
      (gas.gamma - 1.0) * q[kT] / (density(gas, q) * sound_speed_squared(gas, q[kT]));
  y[kT] -= (1.0 - b) * phi * y[kP];
  y[kP] *= b;
  return y;
}

// G x for the Weiss-Smith matrix G with Ur^2/c^2 = b (Theta = 1/(b c^2) + 1/(c_p T);
// weiss_smith_apply with b given).
inline Vec5 weiss_smith_apply_ratio(const GasModel& gas, const Vec5& q, double b, const Vec5& x) {
  const double rho = density(gas, q), rho_T = -rho / q[kT];
  const double theta = 1.0 / (b * sound_speed_squared(gas, q[kT])) + 1.0 / (gas.cp() * q[kT]);
  const double s = theta * x[kP] + rho_T * x[kT];
  const double ux = q[kU] * x[kU] + q[kV] * x[kV] + q[kW] * x[kW];
  Vec5 y;
  y[0] = s;
  for (int i = 0; i < 3; ++i) y[1 + i] = s * q[kU + i] + rho * x[kU + i];
  y[4] = s * total_enthalpy(gas, q) - x[kP] + rho * (ux + gas.cp() * x[kT]);
  return y;
}

using Char6 = std::array<double, 6>;

// Eigen-system of G^-1 A for a unit normal n, relative normal velocity U = u.n - vgn/|S| and
// Ur^2/c^2 = b (<= 1), with the explicit transforms to and from characteristic variables.
class PreconditionedCharacteristics {
 public:
  PreconditionedCharacteristics() = default;
  PreconditionedCharacteristics(const GasModel& gas, const Vec5& q, const Vec3& n, double U,
                                double b)
      : n_(n), rho_(density(gas, q)), U_(U), b_(b) {
    const double c2 = sound_speed_squared(gas, q[kT]);
    const double alpha = 0.5 * (1.0 - b);
    const double uprime = U * (1.0 - alpha);
    cprime_ = std::sqrt(alpha * alpha * U * U + b * c2);
    lp_ = uprime + cprime_;
    lm_ = uprime - cprime_;
    phi_ = (gas.gamma - 1.0) * q[kT] / (rho_ * c2);
  }

  double convective() const { return U_; }  // eigenvalue of w_0..3
  double plus() const { return lp_; }       // of w_4
  double minus() const { return lm_; }      // of w_5
  double phi() const { return phi_; }       // (gamma - 1) T / (rho c^2)
  double spectral_radius() const { return std::max(std::abs(lp_), std::abs(lm_)); }

  // w = T^-1 dq.
  Char6 to_characteristic(const Vec5& dq) const {
    const double dp = dq[kP];
    const double dun = n_[0] * dq[kU] + n_[1] * dq[kV] + n_[2] * dq[kW];
    const double inv = 1.0 / (2.0 * rho_ * cprime_);
    return {dq[kU] - dun * n_[0],
            dq[kV] - dun * n_[1],
            dq[kW] - dun * n_[2],
            dq[kT] - phi_ * dp,
            (dp + rho_ * (lp_ - b_ * U_) * dun) * inv,
            -(dp + rho_ * (lm_ - b_ * U_) * dun) * inv};
  }

  // dq = T w.
  Vec5 from_characteristic(const Char6& w) const {
    const double dp = rho_ * (w[4] * (lp_ - U_) + w[5] * (lm_ - U_));
    const double un = w[4] + w[5];
    Vec5 dq;
    dq[kP] = dp;
    dq[kU] = w[0] + un * n_[0];
    dq[kV] = w[1] + un * n_[1];
    dq[kW] = w[2] + un * n_[2];
    dq[kT] = w[3] + phi_ * dp;
    return dq;
  }

  // The normal-velocity weights of the acoustic variables: (w_4, w_5) of a pure normal-velocity
  // change dun are dun (g4, g5), g4 = (l+ - b U)/(2 c'), g5 = -(l- - b U)/(2 c'), g4 + g5 = 1; so
  // a viscous term sigma acting on dun alone is sigma [[g4, g4], [g5, g5]] on (w_4, w_5).
  double acoustic_weight_plus() const { return (lp_ - b_ * U_) / (2.0 * cprime_); }
  double acoustic_weight_minus() const { return -(lm_ - b_ * U_) / (2.0 * cprime_); }

  // The eigenvalue of characteristic variable v (0..5).
  double eigenvalue(int v) const { return v < 4 ? U_ : (v == 4 ? lp_ : lm_); }

 private:
  Vec3 n_ = Vec3::Zero();
  double rho_ = 1.0, U_ = 0.0, b_ = 1.0;
  double cprime_ = 1.0, lp_ = 0.0, lm_ = 0.0, phi_ = 0.0;
};

// Upwind split lambda+ = (lambda + |lambda|)/2 >= 0, lambda- = (lambda - |lambda|)/2 <= 0 of
// the three distinct eigenvalues (U, u' + c', u' - c'), times the area, with Harten's fix of
// the Roe flux on |lambda| (delta = eps (|u'| + c'), eps_convective on U, eps_acoustic on u' +- c';
// WeissSmithEigensystem::abs_eigenvalues).
struct SplitEigenvalues {
  double plus[3], minus[3];
};
inline SplitEigenvalues split_eigenvalues(const PreconditionedCharacteristics& ch, double area,
                                          double eps_acoustic, double eps_convective) {
  const double l[3] = {ch.convective(), ch.plus(), ch.minus()};
  const double sr = 0.5 * (std::abs(l[1] + l[2])) + 0.5 * (l[1] - l[2]);  // |u'| + c'
  SplitEigenvalues s;
  for (int f = 0; f < 3; ++f) {
    const double eps = f == 0 ? eps_convective : eps_acoustic;
    const double a = eps > 0.0 ? harten_abs(l[f], eps * sr) : std::abs(l[f]);
    s.plus[f] = 0.5 * area * (l[f] + a);
    s.minus[f] = 0.5 * area * (l[f] - a);
  }
  return s;
}

// The eigenvalue family (0: U, 1: u' + c', 2: u' - c') of characteristic variable v.
inline constexpr int kCharFamily[6] = {0, 0, 0, 0, 1, 2};

}  // namespace flapwing::solver

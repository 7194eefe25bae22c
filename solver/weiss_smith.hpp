#pragma once
// Weiss-Smith low-Mach preconditioning in primitive variables Q = (p,u,v,w,T).
//
// Reference: J. M. Weiss and W. A. Smith, "Preconditioning applied to variable and constant
// density flows", AIAA J. 33(11):2050-2057, 1995 (cited as WS95 below).
//
// Gamma (WS95) equals dW/dQ with the first column rho_p (1,u,v,w,H) replaced by
// Theta (1,u,v,w,H), Theta = 1/Ur^2 - rho_T/(rho c_p); for the ideal gas rho_T = -rho/T, so
//   Theta = 1/Ur^2 + 1/(c_p T),
// and Ur = c gives Theta = 1/c^2 + (gamma-1)/(gamma R T) = 1/(R T) = rho_p, i.e. Gamma = dW/dQ.
//
// Eigen-structure (derived here; the eigenvalues are those given in WS95). Write Gamma = M P with
// M = dW/dQ and P = I + (1/Ur^2 - 1/c^2) v e_p^T, v = M^{-1}(1,u,v,w,H) =
// (c^2,0,0,0,(gamma-1)T/rho). Then Gamma^{-1} A = P^{-1} (M^{-1} A) and, for a unit normal n and
// relative normal velocity U = u.n - vgn/|S|, it has the eigenvalues
//   U, U, U,  u' + c',  u' - c',   u' = U (1 - alpha),  c' = sqrt(alpha^2 U^2 + Ur^2),
//   alpha = (1 - beta Ur^2) / 2,  beta = rho_p + rho_T/(rho c_p) = 1/c^2,
// i.e. the moving-grid (ALE) case is the fixed-grid one with u.n replaced by the relative U.
// Left/right eigenvectors used by WeissSmithEigensystem (phi = (gamma-1) T/(rho c^2), b =
// Ur^2/c^2):
//   shear:    l = (0, t, 0),   r = (0, t, 0) for the two tangents t,              eigenvalue U
//   entropy:  l = (-phi, 0, 1) (dT - phi dp, isentropic relation), r = (0,0,0,0,1), eigenvalue U
//   acoustic: l = (1, rho (lambda - b U) n, 0),  r = (rho (lambda - U), n, phi rho (lambda - U)),
//             l.r = +-2 rho c' for lambda = u' +- c'.
// The construction never diagonalises numerically.
#include <algorithm>
#include <array>
#include <cmath>

#include "solver/gas_model.hpp"
#include "solver/lanes.hpp"

namespace flapwing::solver {

// Floor of the reference velocity, WS95 section "Choice of Ur": max(eps U_inf, nu / dx), where
// eps U_inf guards stagnation points (eps ~ 1e-3..1e-1 with U_inf = 1) and nu/dx (nu = mu/rho,
// dx a cell length across the face) is the viscous limit. A dual-time unsteady limit such as
// L/(pi dt) can be folded in by the caller with std::max.
inline double reference_velocity_floor(double eps_uinf, double nu, double dx) {
  return std::max(eps_uinf, nu / dx);
}

// Ur = min(c, max(speed, floor)); speed is the local (relative) flow speed.
inline double reference_velocity(double speed, double c, double ur_floor) {
  return std::min(c, std::max(speed, ur_floor));
}

// Ur = min(c, max(|u|, eps U_inf, nu / dx)), WS95.
inline double reference_velocity(double speed, double c, double eps_uinf, double nu, double dx) {
  return reference_velocity(speed, c, reference_velocity_floor(eps_uinf, nu, dx));
}

// Theta = 1/Ur^2 - rho_T/(rho c_p) = 1/Ur^2 + 1/(c_p T), with Ur capped at c (as in
// WeissSmithEigensystem) so that Gamma never falls below dW/dQ.
inline double weiss_smith_theta(const GasModel& gas, const Vec5& q, double ur) {
  const double inv_ur2 = std::max(1.0 / (ur * ur), 1.0 / sound_speed_squared(gas, q[kT]));
  return inv_ur2 + 1.0 / (gas.cp() * q[kT]);
}

// Gamma (5x5), WS95.
inline Mat5 weiss_smith_matrix(const GasModel& gas, const Vec5& q, double ur) {
  Mat5 g = dw_dq(gas, q);
  const double theta = weiss_smith_theta(gas, q, ur);
  const double H = total_enthalpy(gas, q);
  g(0, 0) = theta;
  for (int i = 0; i < 3; ++i) g(1 + i, 0) = theta * q[kU + i];
  g(4, 0) = theta * H - 1.0;
  return g;
}

// Gamma x without forming Gamma:
//   Gamma x = (Theta x_p + rho_T x_T)(1,u,v,w,H) + (0, rho x_u, -x_p + rho u.x_u + rho c_p x_T).
inline Vec5 weiss_smith_apply(const GasModel& gas, const Vec5& q, double ur, const Vec5& x) {
  const double rho = density(gas, q);
  const double rho_T = -rho / q[kT];
  const Vec3 u = velocity(q);
  const Vec3 xu = x.segment<3>(kU);
  const double s = weiss_smith_theta(gas, q, ur) * x[kP] + rho_T * x[kT];
  Vec5 y;
  y[0] = s;
  y.segment<3>(1) = s * u + rho * xu;
  y[4] = s * total_enthalpy(gas, q) - x[kP] + rho * (u.dot(xu) + gas.cp() * x[kT]);
  return y;
}

// Gamma frozen at one state, with the state-dependent coefficients computed once (for applying
// Gamma to several vectors, e.g. the columns of a Jacobian).
class WeissSmith {
 public:
  WeissSmith(const GasModel& gas, const Vec5& q, double ur)
      : u_(velocity(q)),
        rho_(density(gas, q)),
        rho_T_(-rho_ / q[kT]),
        theta_(weiss_smith_theta(gas, q, ur)),
        H_(total_enthalpy(gas, q)),
        rho_cp_(rho_ * gas.cp()) {}

  double theta() const { return theta_; }

  // Gamma x (same formula as weiss_smith_apply).
  Vec5 apply(const Vec5& x) const {
    const Vec3 xu = x.segment<3>(kU);
    const double s = theta_ * x[kP] + rho_T_ * x[kT];
    Vec5 y;
    y[0] = s;
    y.segment<3>(1) = s * u_ + rho_ * xu;
    y[4] = s * H_ - x[kP] + rho_ * u_.dot(xu) + rho_cp_ * x[kT];
    return y;
  }

 private:
  Vec3 u_;
  double rho_, rho_T_, theta_, H_, rho_cp_;
};

// Gamma^{-1} x without forming or factorising Gamma: Gamma = M P (header comment), so
//   Gamma^{-1} x = P^{-1} M^{-1} x,  P^{-1} y = y - (c^2 - Ur^2)/c^4 y_p (c^2, 0, 0, 0,
//   (gamma-1)T/rho),
// i.e. (P^{-1} y)_p = (Ur^2/c^2) y_p and (P^{-1} y)_T = y_T - (1 - Ur^2/c^2) phi y_p, phi =
// (gamma-1) T/(rho c^2). For the explicit pseudo-time update dQ = -dtau/V Gamma^{-1} R.
inline Vec5 weiss_smith_solve(const GasModel& gas, const Vec5& q, double ur, const Vec5& x) {
  Vec5 y = dq_from_dw(gas, q, x);
  const double c2 = sound_speed_squared(gas, q[kT]);
  const double b = std::min(1.0, ur * ur / c2);
  const double phi = (gas.gamma - 1.0) * q[kT] / (density(gas, q) * c2);
  y[kT] -= (1.0 - b) * phi * y[kP];
  y[kP] *= b;
  return y;
}

// Harten's entropy fix: |lambda| -> (lambda^2 + delta^2)/(2 delta) for |lambda| < delta.
inline double harten_abs(double lambda, double delta) {
  return kernels::lane_harten_abs(lambda, delta);
}

// Eigen-system of Gamma^{-1} A for a unit normal, frozen at state q (see header comment).
class WeissSmithEigensystem {
 public:
  // q: state; n: unit normal; u_rel: relative normal velocity u.n - vgn/|S|; ur: Ur <= c.
  WeissSmithEigensystem(const GasModel& gas, const Vec5& q, const Vec3& n, double u_rel, double ur)
      : n_(n), rho_(density(gas, q)), U_(u_rel) {
    const double c2 = sound_speed_squared(gas, q[kT]);
    b_ = std::min(1.0, ur * ur / c2);  // Ur^2 / c^2 = beta Ur^2, clipped so that Ur <= c
    const double alpha = 0.5 * (1.0 - b_);
    uprime_ = U_ * (1.0 - alpha);
    cprime_ = std::sqrt(alpha * alpha * U_ * U_ + b_ * c2);
    phi_ = (gas.gamma - 1.0) * q[kT] / (rho_ * c2);
  }

  double convective() const { return U_; }            // U (triple)
  double plus() const { return uprime_ + cprime_; }   // u' + c'
  double minus() const { return uprime_ - cprime_; }  // u' - c'
  double uprime() const { return uprime_; }           // u'
  double cprime() const { return cprime_; }           // c'
  double spectral_radius() const { return std::abs(uprime_) + cprime_; }

  // R f(Lambda) R^{-1} dq with f(U) = f0, f(u'+c') = fp, f(u'-c') = fm: the matrix function of
  // Gamma^{-1} A applied to a primitive vector (f = identity gives Gamma^{-1} A dq, f = |.| gives
  // |Gamma^{-1} A| dq, f = indicator of incoming waves gives a characteristic projection).
  Vec5 apply(const Vec5& dq, double f0, double fp, double fm) const {
    const double dp = dq[kP];
    const Vec3 du = dq.segment<3>(kU);
    const double dun = n_.dot(du);
    const Vec3 dut = du - dun * n_;
    const double ds = dq[kT] - phi_ * dp;
    const double lp = plus(), lm = minus();
    const double inv = 1.0 / (2.0 * rho_ * cprime_);
    const double ap = (dp + rho_ * (lp - b_ * U_) * dun) * inv;
    const double am = -(dp + rho_ * (lm - b_ * U_) * dun) * inv;
    const double pp = rho_ * (fp * ap * (lp - U_) + fm * am * (lm - U_));
    const double un = fp * ap + fm * am;
    Vec5 out;
    out[kP] = pp;
    out.segment<3>(kU) = f0 * dut + un * n_;
    out[kT] = f0 * ds + phi_ * pp;
    return out;
  }

  // Entropy-fixed |U|, |u'+c'|, |u'-c'|: Harten's fix with delta = eps (|u'| + c') on the
  // acoustic and eps_convective (|u'| + c') on the convective eigenvalues (0: plain |.|).
  std::array<double, 3> abs_eigenvalues(double eps_acoustic, double eps_convective) const {
    const double sr = spectral_radius();
    const double f0 = eps_convective > 0.0 ? harten_abs(U_, eps_convective * sr) : std::abs(U_);
    const double dac = eps_acoustic * sr;
    const double fp = eps_acoustic > 0.0 ? harten_abs(plus(), dac) : std::abs(plus());
    const double fm = eps_acoustic > 0.0 ? harten_abs(minus(), dac) : std::abs(minus());
    return {f0, fp, fm};
  }

  // The coefficients of the matrix of apply(., f0, fp, fm): its dp column is (P_p, U_p n,
  // phi (P_p - f0)), its du column a is (P_n n_a, (U_n - f0) n_a n + f0 e_a, phi P_n n_a) and
  // its dT column f0 e_T.
  struct MatrixCoefficients {
    double P_p, P_n, U_p, U_n, f0, phi;
  };
  MatrixCoefficients matrix_coefficients(const std::array<double, 3>& f) const {
    const double f0 = f[0], fp = f[1], fm = f[2];
    const double lp = plus(), lm = minus();
    const double inv = 1.0 / (2.0 * rho_ * cprime_);
    const double ap_p = inv, ap_n = rho_ * (lp - b_ * U_) * inv;
    const double am_p = -inv, am_n = -rho_ * (lm - b_ * U_) * inv;
    return {rho_ * (fp * ap_p * (lp - U_) + fm * am_p * (lm - U_)),
            rho_ * (fp * ap_n * (lp - U_) + fm * am_n * (lm - U_)),
            fp * ap_p + fm * am_p,
            fp * ap_n + fm * am_n,
            f0,
            phi_};
  }

  // The matrix of apply(., f0, fp, fm) in closed form (same algebra, no column loop).
  Mat5 matrix(double f0, double fp, double fm) const {
    const MatrixCoefficients c = matrix_coefficients({f0, fp, fm});
    Mat5 m = Mat5::Zero();
    m(kP, kP) = c.P_p;
    m(kT, kP) = phi_ * (c.P_p - f0);
    m(kT, kT) = f0;
    for (int a = 0; a < 3; ++a) {
      m(kP, kU + a) = c.P_n * n_[a];
      m(kT, kU + a) = phi_ * c.P_n * n_[a];
      m(kU + a, kP) = c.U_p * n_[a];
      for (int e = 0; e < 3; ++e)
        m(kU + a, kU + e) = (c.U_n - f0) * n_[a] * n_[e] + (a == e ? f0 : 0.0);
    }
    return m;
  }

  // |Gamma^{-1} A| as a matrix, with the entropy fix of abs_eigenvalues.
  Mat5 abs_matrix(double eps_acoustic, double eps_convective) const {
    const auto f = abs_eigenvalues(eps_acoustic, eps_convective);
    return matrix(f[0], f[1], f[2]);
  }

  // |Gamma^{-1} A| dq with the entropy fix of abs_eigenvalues.
  Vec5 apply_abs(const Vec5& dq, double eps_acoustic, double eps_convective) const {
    const auto f = abs_eigenvalues(eps_acoustic, eps_convective);
    return apply(dq, f[0], f[1], f[2]);
  }

  // Right eigenvector of an acoustic wave (sign = +1: u'+c', -1: u'-c'), primitive variables.
  Vec5 acoustic_eigenvector(int sign) const {
    const double l = sign > 0 ? plus() : minus();
    Vec5 r;
    r[kP] = rho_ * (l - U_);
    r.segment<3>(kU) = n_;
    r[kT] = phi_ * rho_ * (l - U_);
    return r;
  }

 private:
  Vec3 n_;
  double rho_, U_;
  double b_ = 1.0, uprime_ = 0.0, cprime_ = 0.0, phi_ = 0.0;
};

// Reference velocity for a face: Ur from the larger of |u| and |u.n - vgn/|S|| (the latter is the
// speed the grid sees on moving faces), floored by ur_floor and capped by c; Ur = c without
// preconditioning (then Gamma = dW/dQ and the scheme is standard Roe).
inline double face_reference_velocity(const GasModel& gas, const Vec5& q, double u_rel,
                                      double ur_floor, bool precondition) {
  const double c = sound_speed(gas, q[kT]);
  if (!precondition) return c;
  return reference_velocity(std::max(velocity(q).norm(), std::abs(u_rel)), c, ur_floor);
}

// Spectral radius |S| (|u'| + c') of Gamma^{-1} A for the local pseudo-time step.
inline double preconditioned_spectral_radius(const GasModel& gas, const Vec5& q, const Vec3& S,
                                             double vgn, double ur) {
  const double area = S.norm();
  const Vec3 n = S / area;
  const WeissSmithEigensystem es(gas, q, n, velocity(q).dot(n) - vgn / area, ur);
  return area * es.spectral_radius();
}

}  // namespace flapwing::solver

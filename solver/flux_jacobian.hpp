#pragma once
// Approximate flux Jacobians for the AF-ADI implicit operator, primitive variables (5x5).
//
//   D = |S| Gamma |Gamma^{-1} A_n|         (preconditioned dissipation matrix, WS95)
//   A+ = 1/2 (A + D),  A- = 1/2 (A - D),   A = dF/dQ (solver/inviscid_flux.hpp)
// so that Gamma^{-1} A+ has eigenvalues max(lambda, 0)-like (>= 0) and Gamma^{-1} A- <= 0, and
// A+ + A- = A. The same Harten entropy fix as the Roe flux may be applied (then the eigenvalues of
// Gamma^{-1} A+ are (lambda + |lambda|_fix)/2 >= 0). The time terms use dw_dq (physical time)
// and weiss_smith_matrix (pseudo time).
#include "solver/inviscid_flux.hpp"
#include "solver/roe.hpp"
#include "solver/weiss_smith.hpp"

namespace flapwing::solver {

// D = |S| Gamma |Gamma^{-1} A| at state q with reference velocity ur (use
// face_reference_velocity or the cell's Ur), from the analytic eigen-system (no numerical
// diagonalisation) in closed form. |Gamma^{-1} A| = WeissSmithEigensystem::matrix(f0, fp, fm)
// has the columns (P_p, U_p n, phi (P_p - f0)) for dp, (P_n n_a, (U_n - f0) n_a n + f0 e_a,
// phi P_n n_a) for du_a and f0 e_T for dT; Gamma x = s (1, u, H) + (0, rho x_u, -x_p +
// rho u.x_u + rho c_p x_T) with s = Theta x_p + rho_T x_T (weiss_smith_apply) gives, column by
// column, the products below (no 5x5 product).
inline Mat5 preconditioned_dissipation_matrix(const GasModel& gas, const Vec5& q, const Vec3& S,
                                              double vgn, double ur, double entropy_fix = 0.0,
                                              double entropy_fix_convective = 0.0) {
  const double area = S.norm();
  const Vec3 n = S / area;
  const Vec3 u = velocity(q);
  const WeissSmithEigensystem es(gas, q, n, u.dot(n) - vgn / area, ur);
  const WeissSmithEigensystem::MatrixCoefficients mc =
      es.matrix_coefficients(es.abs_eigenvalues(entropy_fix, entropy_fix_convective));
  const double rho = density(gas, q), rho_T = -rho / q[kT], rho_cp = rho * gas.cp();
  const double theta = weiss_smith_theta(gas, q, ur), H = total_enthalpy(gas, q);
  const double un = u.dot(n), f0 = mc.f0;
  Mat5 d;
  // dp column.
  const double tp = mc.phi * (mc.P_p - f0);
  const double s0 = theta * mc.P_p + rho_T * tp;
  d(0, 0) = s0;
  for (int b = 0; b < 3; ++b) d(1 + b, 0) = s0 * u[b] + rho * mc.U_p * n[b];
  d(4, 0) = s0 * H - mc.P_p + rho * mc.U_p * un + rho_cp * tp;
  // du_a columns: Gamma of (P_n n_a, (U_n - f0) n_a n + f0 e_a, phi P_n n_a).
  const double sigma = mc.P_n * (theta + rho_T * mc.phi);
  const double e4 = sigma * H - mc.P_n + rho * (mc.U_n - f0) * un + rho_cp * mc.phi * mc.P_n;
  for (int a = 0; a < 3; ++a) {
    d(0, 1 + a) = n[a] * sigma;
    for (int b = 0; b < 3; ++b)
      d(1 + b, 1 + a) = n[a] * (sigma * u[b] + rho * (mc.U_n - f0) * n[b]);
    d(1 + a, 1 + a) += rho * f0;
    d(4, 1 + a) = n[a] * e4 + rho * f0 * u[a];
  }
  // dT column: Gamma of f0 e_T.
  d(0, 4) = rho_T * f0;
  for (int b = 0; b < 3; ++b) d(1 + b, 4) = rho_T * f0 * u[b];
  d(4, 4) = (rho_T * H + rho_cp) * f0;
  return area * d;
}

struct SplitJacobians {
  Mat5 plus;   // A+ = (A + D)/2
  Mat5 minus;  // A- = (A - D)/2
};

inline SplitJacobians split_flux_jacobians(const GasModel& gas, const Vec5& q, const Vec3& S,
                                           double vgn, double ur, double entropy_fix = 0.0,
                                           double entropy_fix_convective = 0.0) {
  const Mat5 a = inviscid_flux_jacobian(gas, q, S, vgn);
  const Mat5 d =
      preconditioned_dissipation_matrix(gas, q, S, vgn, ur, entropy_fix, entropy_fix_convective);
  return {0.5 * (a + d), 0.5 * (a - d)};
}

// Convenience: split Jacobians consistent with a PreconditionedRoe flux (same precondition switch
// and entropy fix, Ur from face_reference_velocity at q).
inline SplitJacobians split_flux_jacobians(const PreconditionedRoe& roe, const Vec5& q,
                                           const Vec3& S, double vgn, double ur_floor) {
  const double area = S.norm();
  const double u_rel = velocity(q).dot(S) / area - vgn / area;
  const double ur =
      face_reference_velocity(roe.gas(), q, u_rel, ur_floor, roe.settings().precondition);
  return split_flux_jacobians(roe.gas(), q, S, vgn, ur, roe.settings().entropy_fix,
                              roe.settings().entropy_fix_convective);
}

}  // namespace flapwing::solver

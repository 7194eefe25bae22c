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
// face_reference_velocity or the cell's Ur), built column by column from the analytic
// eigen-system (no numerical diagonalisation).
inline Mat5 preconditioned_dissipation_matrix(const GasModel& gas, const Vec5& q, const Vec3& S,
                                              double vgn, double ur, double entropy_fix = 0.0,
                                              double entropy_fix_convective = 0.0) {
  const double area = S.norm();
  const Vec3 n = S / area;
  const WeissSmithEigensystem es(gas, q, n, velocity(q).dot(n) - vgn / area, ur);
  return area * (weiss_smith_matrix(gas, q, ur) *
                 es.abs_matrix(entropy_fix, entropy_fix_convective));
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

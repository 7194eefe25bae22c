#pragma once
// Characteristic far field for the preconditioned system (non-reflecting at low Mach).
//
// The jump to the free stream is split into the characteristic waves of the *preconditioned*
// operator Gamma^{-1} A_n (WeissSmithEigensystem, frozen at the interior state, relative normal
// velocity U = u.n - vgn/|S| of the moving boundary): waves entering the domain (eigenvalue < 0
// for the outward normal n) take the free-stream value, waves leaving keep the interior value,
//   Q_g = Q_i + sum_{lambda_k < 0} r_k l_k (Q_inf - Q_i) / (l_k r_k).
// Because the eigenvalues are u'+-c' = O(U) instead of u+-c, the acoustic split is the one the
// preconditioned pseudo-time iteration sees, which keeps the boundary transparent at low Mach
// (cf. Turkel, Ann. Rev. Fluid Mech. 1999; Venkateswaran & Merkle 1995). With precondition =
// false the split is the classical Riemann-invariant-like linear characteristic condition.
#include "solver/roe.hpp"
#include "solver/weiss_smith.hpp"

namespace flapwing::solver {

// The waves of the boundary face: the eigen-system of Gamma^-1 A_n frozen at the interior state
// qi, for the outward area vector S, the grid volume flux vgn = x_t . S and the Ur floor.
inline WeissSmithEigensystem far_field_waves(const GasModel& gas, const Vec5& qi, const Vec3& S,
                                             double vgn, double ur_floor, bool precondition) {
  const double area = S.norm();
  const Vec3 n = S / area;
  const double u_rel = velocity(qi).dot(n) - vgn / area;
  const double ur = face_reference_velocity(gas, qi, u_rel, ur_floor, precondition);
  return WeissSmithEigensystem(gas, qi, n, u_rel, ur);
}

// 1 for a wave that enters the domain (eigenvalue < 0 for the outward normal), else 0.
inline double incoming(double lambda) {
  return lambda < 0.0 ? 1.0 : 0.0;
}

// qi: interior state, q_inf: free-stream state (absolute velocity), S: outward area vector,
// vgn: grid volume flux x_t . S of the face, ur_floor: as for the Roe flux.
inline Vec5 ghost_far_field(const GasModel& gas, const Vec5& qi, const Vec5& q_inf, const Vec3& S,
                            double vgn, double ur_floor, bool precondition) {
  const WeissSmithEigensystem es = far_field_waves(gas, qi, S, vgn, ur_floor, precondition);
  return qi +
         es.apply(q_inf - qi, incoming(es.convective()), incoming(es.plus()), incoming(es.minus()));
}

// Same, with the preconditioning switch of the Roe flux that will see the ghost state.
inline Vec5 ghost_far_field(const PreconditionedRoe& roe, const Vec5& qi, const Vec5& q_inf,
                            const Vec3& S, double vgn, double ur_floor) {
  return ghost_far_field(roe.gas(), qi, q_inf, S, vgn, ur_floor, roe.settings().precondition);
}

}  // namespace flapwing::solver

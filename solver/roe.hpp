#pragma once
// Preconditioned Roe flux (Roe, J. Comput. Phys. 43:357-372, 1981, with the Weiss-Smith
// preconditioned dissipation of Weiss & Smith 1995, see solver/weiss_smith.hpp):
//   F = 1/2 (F(Q_L) + F(Q_R)) - 1/2 |S| Gamma |Gamma^{-1} A_n| dQ,
// all frozen at the Roe-averaged state (u~, H~ sqrt(rho)-weighted, rho~ = sqrt(rho_L rho_R),
// T~ = (H~ - |u~|^2/2)/c_p, p~ = rho~ R T~) and dQ = (dW/dQ)~^{-1} (W_R - W_L). With Ur = c (no
// preconditioning, or supersonic) this is exactly Roe's flux |A~_W| (W_R - W_L), so the Roe
// property and exact upwinding hold; the moving face uses the relative normal velocity (ALE) and F
// includes the grid flux terms.
#include "solver/inviscid_flux.hpp"
#include "solver/weiss_smith.hpp"

namespace flapwing::solver {

struct RoeSettings {
  bool precondition = true;             // false: standard Roe (Ur = c)
  double entropy_fix = 0.05;            // Harten delta / (|u'|+c') on the acoustic waves u' +- c'
  double entropy_fix_convective = 0.0;  // same on the convective/shear waves (0: off)
};

// Density and total enthalpy of one side of a face, computed once for its flux, its W and the
// Roe average.
struct SideScalars {
  double rho, H;
};
inline SideScalars side_scalars(const GasModel& gas, const Vec5& q) {
  return {density(gas, q), total_enthalpy(gas, q)};
}

// Roe-averaged primitive state of two primitive states.
inline Vec5 roe_average(const GasModel& gas, const Vec5& qL, const Vec5& qR, const SideScalars& l,
                        const SideScalars& r) {
  const double sl = std::sqrt(l.rho), sr = std::sqrt(r.rho);
  const double wl = sl / (sl + sr), wr = 1.0 - wl;
  const Vec3 u = wl * velocity(qL) + wr * velocity(qR);
  const double H = wl * l.H + wr * r.H;
  const double T = (H - 0.5 * u.squaredNorm()) / gas.cp();
  return primitive(sl * sr * gas.gas_constant() * T, u, T);
}
inline Vec5 roe_average(const GasModel& gas, const Vec5& qL, const Vec5& qR) {
  return roe_average(gas, qL, qR, side_scalars(gas, qL), side_scalars(gas, qR));
}

class PreconditionedRoe {
 public:
  PreconditionedRoe(const GasModel& gas, const RoeSettings& settings)
      : gas_(gas), settings_(settings) {}

  const GasModel& gas() const { return gas_; }
  const RoeSettings& settings() const { return settings_; }

  // Numerical flux through the face with area vector S (pointing from L to R) and grid volume
  // flux vgn = x_t . S; ur_floor = reference_velocity_floor(...) of the face (ignored without
  // preconditioning).
  Vec5 flux(const Vec5& qL, const Vec5& qR, const Vec3& S, double vgn, double ur_floor) const {
    const SideScalars l = side_scalars(gas_, qL), r = side_scalars(gas_, qR);
    const Vec5 central =
        0.5 * (inviscid_flux(qL, l.rho, l.H, S, vgn) + inviscid_flux(qR, r.rho, r.H, S, vgn));
    return central - 0.5 * dissipation(qL, qR, l, r, S, vgn, ur_floor);
  }

  // |S| Gamma |Gamma^{-1} A| dQ at the Roe state (the upwind part, flux = central - 1/2 this).
  Vec5 dissipation(const Vec5& qL, const Vec5& qR, const Vec3& S, double vgn,
                   double ur_floor) const {
    return dissipation(qL, qR, side_scalars(gas_, qL), side_scalars(gas_, qR), S, vgn, ur_floor);
  }
  // The same with the sides' density and total enthalpy given.
  Vec5 dissipation(const Vec5& qL, const Vec5& qR, const SideScalars& l, const SideScalars& r,
                   const Vec3& S, double vgn, double ur_floor) const {
    const Vec5 qa = roe_average(gas_, qL, qR, l, r);
    const Vec5 dq =
        dq_from_dw(gas_, qa, to_conservative(qR, r.rho, r.H) - to_conservative(qL, l.rho, l.H));
    const double area = S.norm();
    const Vec3 n = S / area;
    const double u_rel = velocity(qa).dot(n) - vgn / area;
    const double ur = face_reference_velocity(gas_, qa, u_rel, ur_floor, settings_.precondition);
    const WeissSmithEigensystem es(gas_, qa, n, u_rel, ur);
    const Vec5 d = es.apply_abs(dq, settings_.entropy_fix, settings_.entropy_fix_convective);
    return area * weiss_smith_apply(gas_, qa, ur, d);
  }

 private:
  GasModel gas_;
  RoeSettings settings_;
};

}  // namespace flapwing::solver

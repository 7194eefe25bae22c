#pragma once
// The preconditioned Roe flux (Roe, J. Comput. Phys. 43:357-372, 1981, with the Weiss-Smith
// preconditioned dissipation of Weiss & Smith 1995, see solver/weiss_smith.hpp):
//   F = 1/2 (F(Q_L) + F(Q_R)) - 1/2 |S| Gamma |Gamma^{-1} A_n| dQ,
// all frozen at the Roe-averaged state (u~, H~ sqrt(rho)-weighted, rho~ = sqrt(rho_L rho_R),
// T~ = (H~ - |u~|^2/2)/c_p, p~ = rho~ R T~) and dQ = (dW/dQ)~^{-1} (W_R - W_L). With Ur = c (no
// preconditioning, or supersonic) this is exactly Roe's flux |A~_W| (W_R - W_L), so the Roe
// property and exact upwinding hold; the moving face uses the relative normal velocity (ALE) and F
// includes the grid flux terms. Ur = min(c~, max(|u~|, |U|, floor)), kept squared (it enters
// Gamma and |Gamma^-1 A| only through Ur^2); Harten's fix on |u' +- c'| and (optionally) |U|.
//
// The one implementation is kernels::roe_flux_parts<V>, a template on the lane type V (lanes.hpp):
// the residual sweep (solver/residual.cpp) runs it on two faces per packet (roe_flux2), the
// point-function interface PreconditionedRoe (boundary code, tests) on one face. The reference it
// is tested against, the same flux through WeissSmithEigensystem and weiss_smith_apply, is in
// tests/solver/test_residual_kernels.cpp.
#include "solver/inviscid_flux.hpp"
#include "solver/lanes.hpp"
#include "solver/weiss_smith.hpp"

namespace flapwing::solver {

struct RoeSettings {
  bool precondition = true;             // false: standard Roe (Ur = c)
  double entropy_fix = 0.05;            // Harten delta / (|u'|+c') on the acoustic waves u' +- c'
  double entropy_fix_convective = 0.0;  // same on the convective/shear waves (0: off)
};

// Roe-averaged primitive state of two primitive states.
inline Vec5 roe_average(const GasModel& gas, const Vec5& qL, const Vec5& qR) {
  const double sl = std::sqrt(density(gas, qL)), sr = std::sqrt(density(gas, qR));
  const double wl = sl / (sl + sr), wr = 1.0 - wl;
  const Vec3 u = wl * velocity(qL) + wr * velocity(qR);
  const double H = wl * total_enthalpy(gas, qL) + wr * total_enthalpy(gas, qR);
  const double T = (H - 0.5 * u.squaredNorm()) / gas.cp();
  return primitive(sl * sr * gas.gas_constant() * T, u, T);
}

namespace kernels {

// The Roe flux of one face per lane, in two parts: the central flux 1/2 (F_L + F_R) and the
// upwind vector w with |S| Gamma |Gamma^-1 A| dQ = |S| w, so that F = central - (|S|/2) w.
// qL, qR: primitive face states; S: area vector with |S| = area; vgn: grid volume flux;
// floor2: the squared Ur floor of the face.
template <class V>
inline void roe_flux_parts(const GasConstants& k, const RoeSettings& rs, const V (&qL)[5],
                           const V (&qR)[5], const V (&S)[3], V area, V vgn, V floor2,
                           V (&central)[5], V (&upwind)[5]) {
  auto dot = [](const V* a, const V* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const V pL = qL[kP], pR = qR[kP], TL = qL[kT], TR = qR[kT];
  const V* uL = qL + kU;
  const V* uR = qR + kU;
  const V rhoL = pL / (k.R * TL), rhoR = pR / (k.R * TR);
  const V HL = k.cp * TL + 0.5 * dot(uL, uL);
  const V HR = k.cp * TR + 0.5 * dot(uR, uR);
  const V mL = rhoL * (dot(uL, S) - vgn), mR = rhoR * (dot(uR, S) - vgn);
  // Central part 1/2 (F_L + F_R) (solver/inviscid_flux.hpp).
  central[kRho] = 0.5 * (mL + mR);
  for (int a = 0; a < 3; ++a)
    central[kMomX + a] = 0.5 * ((mL * uL[a] + pL * S[a]) + (mR * uR[a] + pR * S[a]));
  central[kRhoE] = 0.5 * ((mL * HL + pL * vgn) + (mR * HR + pR * vgn));
  // Roe average; rho~ = sqrt(rho_L rho_R).
  const V sl = lane_sqrt(rhoL), sr = lane_sqrt(rhoR);
  const V wl = sl / (sl + sr), wr = 1.0 - wl;
  V u[3];
  for (int a = 0; a < 3; ++a) u[a] = wl * uL[a] + wr * uR[a];
  const V H = wl * HL + wr * HR;
  const V u2 = dot(u, u);
  const V T = (H - 0.5 * u2) * k.inv_cp;
  const V rho = sl * sr, inv_rho = 1.0 / rho, inv_T = 1.0 / T;
  // dQ = (dW/dQ)^-1 (W_R - W_L) (dq_from_dw).
  const V drho = rhoR - rhoL;
  V dm[3];
  for (int a = 0; a < 3; ++a) dm[a] = rhoR * uR[a] - rhoL * uL[a];
  const V dE = (rhoR * HR - pR) - (rhoL * HL - pL);
  const V dp = k.gm1 * (dE - dot(u, dm) + 0.5 * u2 * drho);
  V du[3];
  for (int a = 0; a < 3; ++a) du[a] = (dm[a] - u[a] * drho) * inv_rho;
  const V dT = (dp - k.R * T * drho) * inv_rho * k.inv_R;
  // Eigen-system of Gamma^-1 A (WeissSmithEigensystem) with Ur^2 (face_reference_velocity).
  const V inv_area = 1.0 / area;
  V n[3];
  for (int a = 0; a < 3; ++a) n[a] = S[a] * inv_area;
  const V U = dot(u, n) - vgn * inv_area;
  const V c2 = k.gamma * k.R * T, inv_c2 = k.inv_gR * inv_T;
  const V ur_2 = rs.precondition ? lane_min(c2, lane_max(lane_max(u2, U * U), floor2)) : c2;
  const V b = lane_min(splat<V>(1.0), ur_2 * inv_c2);
  const V alpha = 0.5 * (1.0 - b);
  const V up = U * (1.0 - alpha);
  const V cpr = lane_sqrt(alpha * alpha * U * U + b * c2);
  const V phi = k.gm1 * T * inv_rho * inv_c2;
  const V lp = up + cpr, lm = up - cpr;
  // |.| with Harten's fix (abs_eigenvalues).
  const V sr_ = lane_abs(up) + cpr;
  const V f0 = rs.entropy_fix_convective > 0.0 ? lane_harten_abs(U, rs.entropy_fix_convective * sr_)
                                               : lane_abs(U);
  const V dac = rs.entropy_fix * sr_;
  const V fp = rs.entropy_fix > 0.0 ? lane_harten_abs(lp, dac) : lane_abs(lp);
  const V fm = rs.entropy_fix > 0.0 ? lane_harten_abs(lm, dac) : lane_abs(lm);
  // |Gamma^-1 A| dQ (WeissSmithEigensystem::apply).
  const V dun = dot(n, du);
  V dut[3];
  for (int a = 0; a < 3; ++a) dut[a] = du[a] - dun * n[a];
  const V ds = dT - phi * dp;
  const V inv2 = 0.5 * inv_rho / cpr;
  const V ap = (dp + rho * (lp - b * U) * dun) * inv2;
  const V am = -(dp + rho * (lm - b * U) * dun) * inv2;
  const V pp = rho * (fp * ap * (lp - U) + fm * am * (lm - U));
  const V un = fp * ap + fm * am;
  V xu[3];
  for (int a = 0; a < 3; ++a) xu[a] = f0 * dut[a] + un * n[a];
  const V xT = f0 * ds + phi * pp;
  // Gamma x (weiss_smith_apply), Theta = max(1/Ur^2, 1/c^2) + 1/(c_p T).
  const V theta = lane_max(1.0 / ur_2, inv_c2) + k.inv_cp * inv_T;
  const V s = theta * pp - rho * inv_T * xT;
  upwind[kRho] = s;
  for (int a = 0; a < 3; ++a) upwind[kMomX + a] = s * u[a] + rho * xu[a];
  upwind[kRhoE] = s * H - pp + rho * (dot(u, xu) + k.cp * xT);
}

// F = central - (|S|/2) w of one face per lane.
template <class V>
inline void roe_flux(const GasConstants& k, const RoeSettings& rs, const V (&qL)[5],
                     const V (&qR)[5], const V (&S)[3], V area, V vgn, V floor2, V (&f)[5]) {
  V w[5];
  roe_flux_parts(k, rs, qL, qR, S, area, vgn, floor2, f, w);
  const V h = 0.5 * area;
  for (int v = 0; v < 5; ++v) f[v] -= h * w[v];
}

// One face: states qL, qR, area vector S with |S| = area, grid flux vgn, squared Ur floor.
inline Vec5 roe_flux(const GasConstants& k, const RoeSettings& rs, const Vec5& qL, const Vec5& qR,
                     const Vec3& S, double area, double vgn, double floor2) {
  double l[5], r[5], s[3], f[5];
  for (int v = 0; v < 5; ++v) l[v] = qL[v], r[v] = qR[v];
  for (int a = 0; a < 3; ++a) s[a] = S[a];
  roe_flux(k, rs, l, r, s, area, vgn, floor2, f);
  return Vec5(f[0], f[1], f[2], f[3], f[4]);
}

// Two faces l = 0, 1 in the lanes of a v2d packet: states qL[l], qR[l], area vector S[l] with
// |S| = area[l], grid flux vgn[l], squared Ur floor floor2[l]; the fluxes to f[l]. Two
// independent faces overlap the flux's chain of divisions and square roots (Roe average, 1/T,
// c', 1/(rho c')), which one face at a time leaves the core waiting on.
inline void roe_flux2(const GasConstants& k, const RoeSettings& rs, const Vec5* qL, const Vec5* qR,
                      const double* const* S, const double* area, const double* vgn,
                      const double* floor2, Vec5* f) {
  v2d l[5], r[5], s[3], out[5];
  for (int v = 0; v < 5; ++v) {
    l[v] = v2d{qL[0][v], qL[1][v]};
    r[v] = v2d{qR[0][v], qR[1][v]};
  }
  for (int a = 0; a < 3; ++a) s[a] = v2d{S[0][a], S[1][a]};
  roe_flux(k, rs, l, r, s, v2d{area[0], area[1]}, v2d{vgn[0], vgn[1]}, v2d{floor2[0], floor2[1]},
           out);
  for (int lane = 0; lane < 2; ++lane)
    for (int v = 0; v < 5; ++v) f[lane][v] = out[v][lane];
}

}  // namespace kernels

// The Roe flux as a point function of one face (kernels::roe_flux with the gas constants of
// `gas`): S the area vector (pointing from L to R), vgn = x_t . S the grid volume flux, ur_floor
// the face's Ur floor (reference_velocity_floor(...); ignored without preconditioning).
class PreconditionedRoe {
 public:
  PreconditionedRoe(const GasModel& gas, const RoeSettings& settings)
      : gas_(gas), settings_(settings), k_(gas) {}

  const GasModel& gas() const { return gas_; }
  const RoeSettings& settings() const { return settings_; }

  Vec5 flux(const Vec5& qL, const Vec5& qR, const Vec3& S, double vgn, double ur_floor) const {
    return kernels::roe_flux(k_, settings_, qL, qR, S, S.norm(), vgn, ur_floor * ur_floor);
  }

  // |S| Gamma |Gamma^{-1} A| dQ at the Roe state (the upwind part: flux = central - 1/2 this).
  Vec5 dissipation(const Vec5& qL, const Vec5& qR, const Vec3& S, double vgn,
                   double ur_floor) const {
    double l[5], r[5], s[3], c[5], w[5];
    for (int v = 0; v < 5; ++v) l[v] = qL[v], r[v] = qR[v];
    for (int a = 0; a < 3; ++a) s[a] = S[a];
    const double area = S.norm();
    kernels::roe_flux_parts(k_, settings_, l, r, s, area, vgn, ur_floor * ur_floor, c, w);
    return area * Vec5(w[0], w[1], w[2], w[3], w[4]);
  }

 private:
  GasModel gas_;
  RoeSettings settings_;
  kernels::GasConstants k_;
};

}  // namespace flapwing::solver

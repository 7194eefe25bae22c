#pragma once
// Closed-form point kernels of the residual sweeps (solver/residual.cpp): the Ur floors squared,
// the preconditioned spectral radius and the viscous flux, with the gas constants computed once
// per sweep, each reciprocal taken once and Ur kept squared (Ur enters Gamma and |Gamma^-1 A|
// only through Ur^2). The Roe flux of the sweeps is kernels::roe_flux in solver/roe.hpp. The
// layer-1 point functions they agree with to round-off (solver/weiss_smith.hpp,
// solver/viscous_flux.hpp, solver/residual.hpp) remain the reference
// (tests/solver/test_residual_kernels.cpp).
#include <algorithm>
#include <cmath>

#include "solver/flow_config.hpp"
#include "solver/lanes.hpp"

namespace flapwing::solver::kernels {

// Constants of the gas model (GasConstants) and of the Ur floors for one sweep.
struct Constants : GasConstants {
  bool sutherland;
  double mu_const;      // mu* of the constant viscosity law
  double visc_radius;   // max(4/3, gamma/Pr) of viscous_spectral_radius
  double eps2;          // (eps U_inf)^2
  double stag2, p_inf;  // 2 K^2 and p_inf of the stagnation floor K^2 2 |p - p_inf|/rho
  double unsteady2;     // (L/(pi dt))^2 of the pseudo-time floor, 0 if steady
  double cp_pr;         // c_p / Pr: conductivity k* = mu* c_p / Pr
  GasModel gas;
  explicit Constants(const FlowConfig& cfg)
      : GasConstants(cfg.gas),
        sutherland(cfg.gas.viscosity_law == ViscosityLaw::Sutherland),
        mu_const(viscosity(cfg.gas, 1.0)),
        visc_radius(std::max(4.0 / 3.0, cfg.gas.gamma / cfg.gas.prandtl)),
        eps2(cfg.ur_epsilon * cfg.ur_epsilon),
        stag2(2.0 * cfg.ur_stagnation * cfg.ur_stagnation),
        p_inf(cfg.gas.free_stream_pressure()),
        unsteady2(cfg.unsteady && cfg.dt > 0.0 ? 1.0 / (M_PI * cfg.dt * M_PI * cfg.dt) : 0.0),
        cp_pr(cp / cfg.gas.prandtl),
        gas(cfg.gas) {}
  double mu(double T) const { return sutherland ? viscosity(gas, T) : mu_const; }
};

// The larger of |dp| and the stagnation term 2 K^2 |p - p_inf| (FlowConfig::ur_stagnation): the
// pressure difference of the floor |dp|/rho.
inline double floor_pressure(const Constants& k, double p, double dp) {
  return std::max(std::abs(dp), k.stag2 * std::abs(p - k.p_inf));
}

// Square of the Ur floor of a face (solver/residual.hpp: dissipation_ur_floor with
// pseudo = false, face_ur_floor with pseudo = true) at state q with |S| = area, volume V and
// pressure jump dp:
//   max(eps^2, max(|dp|, 2 K^2 |p - p_inf|)/rho, (nu |S|/V)^2 [viscous],
//       (L/(pi dt))^2 [pseudo, unsteady]).
// With one division: 1/rho = R T/p and nu = mu/rho.
inline double ur_floor2(const Constants& k, const FlowConfig& cfg, const Vec5& q, double area,
                        double volume, double dp, bool pseudo) {
  const double inv = 1.0 / (q[kP] * volume);
  const double rt = k.R * q[kT];
  double f2 = std::max(k.eps2, floor_pressure(k, q[kP], dp) * rt * volume * inv);
  const bool visc =
      cfg.viscous && (pseudo || cfg.dissipation_floors != DissipationFloors::Inviscid);
  if (visc) {
    const double nu_dx = k.mu(q[kT]) * rt * area * inv;
    f2 = std::max(f2, nu_dx * nu_dx);
  }
  if (pseudo || cfg.dissipation_floors == DissipationFloors::Preconditioner)
    f2 = std::max(f2, k.unsteady2);
  return f2;
}

// Ur^2 of a face: min(c^2, max(|u|^2, U^2, floor^2)), c^2 without preconditioning
// (face_reference_velocity squared).
inline double ur2(bool precondition, double c2, double u2, double U, double floor2) {
  if (!precondition) return c2;
  return std::min(c2, std::max(std::max(u2, U * U), floor2));
}

// Preconditioned spectral radius |S| (|u'| + c') of one direction of a cell
// (preconditioned_spectral_radius): U the relative normal velocity, ur_2 = Ur^2, c2 = c^2.
inline double spectral_radius(double area, double U, double ur_2, double c2, double inv_c2) {
  const double b = std::min(1.0, ur_2 * inv_c2);
  const double alpha = 0.5 * (1.0 - b);
  return area * (std::abs(U * (1.0 - alpha)) + std::sqrt(alpha * alpha * U * U + b * c2));
}

// Viscous flux of viscous_flux() (solver/viscous_flux.hpp) with the face gradient of
// corrected_face_gradient() (solver/face_gradient.hpp), written out, one face per lane: gl, gr
// the 12 cell gradients (grad u, v, w, T) of the two cells, ql, qr their states, dr = x_R - x_L,
// S the face area vector, mu the viscosity at the face state, the mean of ql and qr.
template <class V>
inline void viscous_flux(const Constants& k, const V (&gl)[12], const V (&gr)[12], const V (&ql)[5],
                         const V (&qr)[5], const V (&dr)[3], const V (&S)[3], V mu, V (&f)[5]) {
  const V inv_len = 1.0 / lane_sqrt(dr[0] * dr[0] + dr[1] * dr[1] + dr[2] * dr[2]);
  V t[3];
  for (int a = 0; a < 3; ++a) t[a] = dr[a] * inv_len;
  V g[4][3];  // g[a][b] = d q_a / d x_b at the face
  for (int a = 0; a < 4; ++a) {
    V avg[3];
    for (int b = 0; b < 3; ++b) avg[b] = 0.5 * (gl[3 * a + b] + gr[3 * a + b]);
    const V jump = qr[kU + a] - ql[kU + a];
    const V corr = (avg[0] * t[0] + avg[1] * t[1] + avg[2] * t[2]) - jump * inv_len;
    for (int b = 0; b < 3; ++b) g[a][b] = avg[b] - corr * t[b];
  }
  const V div = g[0][0] + g[1][1] + g[2][2];
  // tau S = mu (g + g^T) S - 2/3 mu div S (Stokes hypothesis).
  V tS[3];
  for (int a = 0; a < 3; ++a)
    tS[a] = mu * ((g[a][0] + g[0][a]) * S[0] + (g[a][1] + g[1][a]) * S[1] +
                  (g[a][2] + g[2][a]) * S[2] - (2.0 / 3.0) * div * S[a]);
  V uf[3];
  for (int a = 0; a < 3; ++a) uf[a] = 0.5 * (ql[kU + a] + qr[kU + a]);
  f[kRho] = splat<V>(0.0);
  for (int a = 0; a < 3; ++a) f[kMomX + a] = tS[a];
  f[kRhoE] = (uf[0] * tS[0] + uf[1] * tS[1] + uf[2] * tS[2]) +
             mu * k.cp_pr * (g[3][0] * S[0] + g[3][1] * S[1] + g[3][2] * S[2]);
}

// One face (arguments as above; mu = k.mu of the mean temperature).
inline Vec5 viscous_flux(const Constants& k, const double* gl, const double* gr, const Vec5& ql,
                         const Vec5& qr, const Vec3& dr, const Vec3& S) {
  double l[12], r[12], a[5], b[5], d[3], s[3], f[5];
  for (int c = 0; c < 12; ++c) l[c] = gl[c], r[c] = gr[c];
  for (int v = 0; v < 5; ++v) a[v] = ql[v], b[v] = qr[v];
  for (int c = 0; c < 3; ++c) d[c] = dr[c], s[c] = S[c];
  viscous_flux(k, l, r, a, b, d, s, k.mu(0.5 * (ql[kT] + qr[kT])), f);
  return Vec5(f[0], f[1], f[2], f[3], f[4]);
}

// Two faces l = 0, 1 in the lanes of a v2d packet: gradients gl[l], gr[l] of the two cells,
// their states ql[l], qr[l], dr[l] = x_R - x_L and the area vector S[l]; the fluxes to f[l].
inline void viscous_flux2(const Constants& k, const double* const* gl, const double* const* gr,
                          const Vec5* ql, const Vec5* qr, const Vec3* dr, const double* const* S,
                          Vec5* f) {
  v2d l[12], r[12], a[5], b[5], d[3], s[3], out[5];
  for (int c = 0; c < 12; ++c) {
    l[c] = v2d{gl[0][c], gl[1][c]};
    r[c] = v2d{gr[0][c], gr[1][c]};
  }
  for (int v = 0; v < 5; ++v) {
    a[v] = v2d{ql[0][v], ql[1][v]};
    b[v] = v2d{qr[0][v], qr[1][v]};
  }
  for (int c = 0; c < 3; ++c) {
    d[c] = v2d{dr[0][c], dr[1][c]};
    s[c] = v2d{S[0][c], S[1][c]};
  }
  const v2d mu{k.mu(0.5 * (ql[0][kT] + qr[0][kT])), k.mu(0.5 * (ql[1][kT] + qr[1][kT]))};
  viscous_flux(k, l, r, a, b, d, s, mu, out);
  for (int lane = 0; lane < 2; ++lane)
    for (int v = 0; v < 5; ++v) f[lane][v] = out[v][lane];
}

}  // namespace flapwing::solver::kernels

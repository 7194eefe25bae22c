#pragma once
// Closed-form point kernels of the AF-ADI block operator (solver/af_adi.cpp): the face flux
// Jacobians J_L = A+(Q_L) + N_v, J_R = A-(Q_R) - N_v and the time term N, written straight into
// row-major 5x5 arrays. The same formulas as the layer-1 functions (inviscid_flux_jacobian in
// solver/inviscid_flux.hpp, preconditioned_dissipation_matrix in solver/flux_jacobian.hpp,
// viscous_jacobian_thin_layer in solver/viscous_flux.hpp, face_reference_velocity and
// dissipation_ur_floor), with the gas constants of kernels::Constants (no divisions per call
// for R and c_p), the per-cell thermodynamics computed once per cell and Ur kept squared as in
// solver/residual_kernels.hpp. Results agree with those functions to round-off (tested in
// tests/solver/test_jacobian_kernels.cpp); they remain the reference implementation.
#include "solver/lanes.hpp"
#include "solver/residual_kernels.hpp"

namespace flapwing::solver::kernels {

// Row-major 5x5 block.
struct Block5 {
  double a[5][5];
};

// A cell state with the thermodynamic quantities the Jacobians need: rho = p/(R T),
// rho_p = rho/p = 1/(R T), rho_T = -rho/T, H = c_p T + |u|^2/2.
struct CellState {
  double p, u[3], T, rho, rho_p, rho_T, H;
};
inline CellState cell_state(const Constants& k, const double* q) {
  CellState s;
  s.p = q[kP];
  for (int a = 0; a < 3; ++a) s.u[a] = q[kU + a];
  s.T = q[kT];
  const double inv_T = 1.0 / s.T;  // one division
  s.rho_p = k.inv_R * inv_T;
  s.rho = s.p * s.rho_p;
  s.rho_T = -s.rho * inv_T;
  s.H = k.cp * s.T + 0.5 * (s.u[0] * s.u[0] + s.u[1] * s.u[1] + s.u[2] * s.u[2]);
  return s;
}

// The constants of the face Jacobians in the scalar type S of the lanes (double at the line
// ends, float in the single-precision factorisation): those of kernels::Constants and the Roe
// settings' entropy fixes, each rounded once.
template <class S>
struct FaceConstants {
  S R, cp, gamma, gm1, inv_cp, inv_R, inv_gR, eps2, stag2, unsteady2, cp_pr;
  S entropy_fix, entropy_fix_convective;
  FaceConstants(const Constants& k, const RoeSettings& rs)
      : R(S(k.R)),
        cp(S(k.cp)),
        gamma(S(k.gamma)),
        gm1(S(k.gm1)),
        inv_cp(S(k.inv_cp)),
        inv_R(S(k.inv_R)),
        inv_gR(S(k.inv_gR)),
        eps2(S(k.eps2)),
        stag2(S(k.stag2)),
        unsteady2(S(k.unsteady2)),
        cp_pr(S(k.cp_pr)),
        entropy_fix(S(rs.entropy_fix)),
        entropy_fix_convective(S(rs.entropy_fix_convective)) {}
};

// The inputs of the face dissipation of one face per lane: the face state qf (the mean of the
// two cell states), the pressure jump dp = p_R - p_L, |p_f - p_inf| (stagnation floor), S, vgn,
// the mean cell volume and mu(T_f), all formed in double by the caller and rounded once.
template <class V>
struct FaceInput {
  V qf[5], dp, dp_inf, S[3], vgn, vol, mu;
};

// A/2 = (dF/dQ)/2 of inviscid_flux_jacobian at state s (CellState, or its lane form) for the
// face S, vgn, one face per lane.
template <class V, class K, class State>
inline void half_flux_jacobian(const K& k, const State& s, const V* S, V vgn, V (&a)[5][5]) {
  using Sc = lane_scalar_t<V>;
  const V theta = s.u[0] * S[0] + s.u[1] * S[1] + s.u[2] * S[2] - vgn;
  const V hr = Sc(0.5) * s.rho, ht = Sc(0.5) * theta;
  const V rpt = s.rho_p * ht, rtt = s.rho_T * ht, rth = hr * theta;
  a[0][0] = rpt;
  a[0][4] = rtt;
  a[4][0] = rpt * s.H + Sc(0.5) * vgn;
  a[4][4] = (s.rho_T * s.H + s.rho * k.cp) * ht;
  for (int j = 0; j < 3; ++j) {
    a[0][1 + j] = hr * S[j];
    a[4][1 + j] = hr * (s.u[j] * theta + s.H * S[j]);
  }
  for (int m = 0; m < 3; ++m) {
    a[1 + m][0] = rpt * s.u[m] + Sc(0.5) * S[m];
    a[1 + m][4] = rtt * s.u[m];
    for (int j = 0; j < 3; ++j) a[1 + m][1 + j] = hr * s.u[m] * S[j];
    a[1 + m][1 + m] += rth;
  }
}

// The face part shared by J_L and J_R: P = D/2 + N_v with D = |S| Gamma |Gamma^-1 A| at the face
// state qf and the Roe dissipation's Ur,
//   Ur^2 = min(c^2, max(|u|^2, U^2, floor^2)),  floor2 = ur_floor2(qf, |S|, V, dp, false),
// (preconditioned_dissipation_matrix: |Gamma^-1 A| from the analytic eigen-system of
// solver/weiss_smith.hpp, multiplied by Gamma column by column), and the thin-layer viscous
// Jacobian N_v = |S|^2/V [0 0 0; 0 mu (I + n n^T/3) 0; 0 u^T mu (I + n n^T/3) k] when viscous.
// One face per lane; the one implementation of the block operator's dissipation Jacobian.
template <class V, class K>
inline void face_dissipation(const K& k, const FlowConfig& cfg, const FaceInput<V>& in,
                             bool viscous, V (&d)[5][5]) {
  using Sc = lane_scalar_t<V>;
  const V* u = in.qf + kU;
  const V p = in.qf[kP], T = in.qf[kT];
  const V* S = in.S;
  const V s2 = S[0] * S[0] + S[1] * S[1] + S[2] * S[2];
  const V area = lane_sqrt(s2), inv_area = Sc(1) / area;
  const V n[3] = {S[0] * inv_area, S[1] * inv_area, S[2] * inv_area};
  const V un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
  const V U = un - in.vgn * inv_area;
  const V u2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  // One division for 1/p, 1/T and 1/V.
  const V inv_pTV = Sc(1) / (p * T * in.vol);
  const V inv_p = T * in.vol * inv_pTV, inv_T = p * in.vol * inv_pTV, inv_vol = p * T * inv_pTV;
  const V rho = p * inv_T * k.inv_R, inv_rho = k.R * T * inv_p;
  const V rho_T = -rho * inv_T, rho_cp = rho * k.cp;
  const V H = k.cp * T + Sc(0.5) * u2;
  const V c2 = k.gamma * k.R * T, inv_c2 = k.inv_gR * inv_T;
  // The squared Ur floor of ur_floor2(qf, |S|, V, dp, false): max(eps^2, floor_pressure/rho,
  // (nu |S|/V)^2 [viscous floors], (L/(pi dt))^2 [preconditioner floors, unsteady]).
  V floor2 = lane_max(splat<V>(k.eps2), lane_max(lane_abs(in.dp), k.stag2 * in.dp_inf) * inv_rho);
  if (cfg.viscous && cfg.dissipation_floors != DissipationFloors::Inviscid) {
    const V nu_dx = in.mu * inv_rho * area * inv_vol;
    floor2 = lane_max(floor2, nu_dx * nu_dx);
  }
  if (cfg.dissipation_floors == DissipationFloors::Preconditioner)
    floor2 = lane_max(floor2, splat<V>(k.unsteady2));
  const V ur_2 = cfg.roe.precondition ? lane_min(c2, lane_max(lane_max(u2, U * U), floor2)) : c2;
  // Eigen-system of Gamma^-1 A (WeissSmithEigensystem) and |.| with Harten's fix.
  const V b = lane_min(splat<V>(1), ur_2 * inv_c2);
  const V alpha = Sc(0.5) * (Sc(1) - b);
  const V up = U * (Sc(1) - alpha);
  const V cpr = lane_sqrt(alpha * alpha * U * U + b * c2);
  const V phi = k.gm1 * k.inv_gR * inv_rho;  // (gamma - 1) T/(rho c^2)
  const V lp = up + cpr, lm = up - cpr;
  const V sr = lane_abs(up) + cpr;
  const V f0 = k.entropy_fix_convective > Sc(0) ? lane_harten_abs(U, k.entropy_fix_convective * sr)
                                                : lane_abs(U);
  const V dac = k.entropy_fix * sr;
  const V fp = k.entropy_fix > Sc(0) ? lane_harten_abs(lp, dac) : lane_abs(lp);
  const V fm = k.entropy_fix > Sc(0) ? lane_harten_abs(lm, dac) : lane_abs(lm);
  // WeissSmithEigensystem::matrix_coefficients.
  const V inv = Sc(1) / (Sc(2) * rho * cpr);
  const V ap_n = rho * (lp - b * U) * inv, am_n = -rho * (lm - b * U) * inv;
  const V P_p = rho * (fp * inv * (lp - U) - fm * inv * (lm - U));
  const V P_n = rho * (fp * ap_n * (lp - U) + fm * am_n * (lm - U));
  const V U_p = fp * inv - fm * inv, U_n = fp * ap_n + fm * am_n;
  // Gamma x column by column (preconditioned_dissipation_matrix), times |S|/2.
  const V theta = lane_max(Sc(1) / ur_2, inv_c2) + k.inv_cp * inv_T;
  const V h = Sc(0.5) * area;
  const V tp = phi * (P_p - f0);
  const V s0 = theta * P_p + rho_T * tp;
  d[0][0] = h * s0;
  for (int r = 0; r < 3; ++r) d[1 + r][0] = h * (s0 * u[r] + rho * U_p * n[r]);
  d[4][0] = h * (s0 * H - P_p + rho * U_p * un + rho_cp * tp);
  const V sigma = P_n * (theta + rho_T * phi);
  const V e4 = sigma * H - P_n + rho * (U_n - f0) * un + rho_cp * phi * P_n;
  const V rf0 = rho * f0;
  for (int a = 0; a < 3; ++a) {
    d[0][1 + a] = h * (n[a] * sigma);
    for (int r = 0; r < 3; ++r)
      d[1 + r][1 + a] = h * (n[a] * (sigma * u[r] + rho * (U_n - f0) * n[r]));
    d[1 + a][1 + a] += h * rf0;
    d[4][1 + a] = h * (n[a] * e4 + rf0 * u[a]);
  }
  d[0][4] = h * (rho_T * f0);
  for (int r = 0; r < 3; ++r) d[1 + r][4] = h * (rho_T * f0 * u[r]);
  d[4][4] = h * ((rho_T * H + rho_cp) * f0);
  if (!viscous) return;
  // Thin-layer N_v (viscous_jacobian_thin_layer): (s2/V) mu I + (mu/(3V)) S S^T.
  const V mu = in.mu;
  const V diag = s2 * mu * inv_vol, outer = mu * (Sc(1) / Sc(3)) * inv_vol;
  const V uS = u[0] * S[0] + u[1] * S[1] + u[2] * S[2];
  for (int a = 0; a < 3; ++a) {
    for (int r = 0; r < 3; ++r) d[1 + r][1 + a] += outer * S[r] * S[a];
    d[1 + a][1 + a] += diag;
    d[4][1 + a] += diag * u[a] + outer * uS * S[a];
  }
  d[4][4] += s2 * inv_vol * mu * k.cp_pr;
}

// J_L = A(Q_L)/2 + P and J_R = A(Q_R)/2 - P (P of face_dissipation), one face per lane: the
// derivatives dF/dQ_L, dF/dQ_R of the face's first-order Roe flux (linearised at the face) minus
// its thin-layer viscous flux. sl, sr: the cell states of the two sides.
template <class V, class K, class State>
inline void face_jacobians(const K& k, const FlowConfig& cfg, const FaceInput<V>& in,
                           const State& sl, const State& sr, bool viscous, V (&jl)[5][5],
                           V (&jr)[5][5]) {
  V pd[5][5];
  face_dissipation(k, cfg, in, viscous, pd);
  half_flux_jacobian(k, sl, in.S, in.vgn, jl);
  half_flux_jacobian(k, sr, in.S, in.vgn, jr);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      jl[i][j] += pd[i][j];
      jr[i][j] -= pd[i][j];
    }
}

// One face in double (the ends of the AF-ADI lines): cell states ql, qr (sl, sr), area vector
// S, grid flux vgn, mean volume vol.
inline void face_jacobians(const Constants& k, const FlowConfig& cfg, const double* ql,
                           const double* qr, const CellState& sl, const CellState& sr,
                           const double* S, double vgn, double vol, bool viscous, Block5& jl,
                           Block5& jr) {
  FaceInput<double> in;
  for (int v = 0; v < 5; ++v) in.qf[v] = 0.5 * (ql[v] + qr[v]);
  in.dp = qr[kP] - ql[kP];
  in.dp_inf = std::abs(in.qf[kP] - k.p_inf);
  for (int a = 0; a < 3; ++a) in.S[a] = S[a];
  in.vgn = vgn;
  in.vol = vol;
  in.mu = k.mu(in.qf[kT]);
  face_jacobians(FaceConstants<double>(k, cfg.roe), cfg, in, sl, sr, viscous, jl.a, jr.a);
}

// A/2 of one face in double (as half_flux_jacobian above).
inline void half_flux_jacobian(const Constants& k, const CellState& s, const double* S, double vgn,
                               Block5& out) {
  half_flux_jacobian(FaceConstants<double>(k, RoeSettings{}), s, S, vgn, out.a);
}

// N = c_tau Gamma + c_t dW/dQ in closed form (c_tau = V/dtau, c_t = a0 V/dt; theta: Theta of
// Gamma): Gamma and dW/dQ differ only in their first column, (Theta or rho_p) (1, u, v, w, H)
// - e_4 (solver/weiss_smith.hpp, solver/gas_model.hpp).
inline void pseudo_time_matrix(const Constants& k, const CellState& s, double theta, double c_tau,
                               double c_t, Block5& out) {
  const double c = c_tau + c_t;
  const double s0 = c_tau * theta + c_t * s.rho_p, sr = c * s.rho, sT = c * s.rho_T;
  double(&m)[5][5] = out.a;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) m[i][j] = 0.0;
  m[0][0] = s0;
  m[0][4] = sT;
  for (int i = 0; i < 3; ++i) {
    m[1 + i][0] = s0 * s.u[i];
    m[1 + i][1 + i] = sr;
    m[1 + i][4] = sT * s.u[i];
    m[4][1 + i] = sr * s.u[i];
  }
  m[4][0] = s0 * s.H - c;
  m[4][4] = sT * s.H + sr * k.cp;
}

}  // namespace flapwing::solver::kernels

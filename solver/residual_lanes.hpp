#pragma once
// kernels::roe_flux and kernels::viscous_flux (solver/residual_kernels.hpp) for two faces at once,
// one face per lane of an SSE2 packet of doubles (GCC/Clang vector extensions): the same operations
// in the same order per lane, so each lane is bitwise roe_flux (tested in
// tests/solver/test_residual_kernels.cpp); two independent faces overlap the flux's chain of
// divisions and square roots (Roe average, 1/T, c', 1/(rho c')), which one face at a time leaves
// the core waiting on.
#include "solver/residual_kernels.hpp"

namespace flapwing::solver::kernels {

using v2d = double __attribute__((vector_size(16)));

inline v2d v2abs(v2d x) {  // std::abs: the sign bit cleared
  using v2l = long long __attribute__((vector_size(16)));
  return (v2d)((v2l)x & ~(v2l)v2d{-0.0, -0.0});
}
inline v2d v2min(v2d a, v2d b) {  // std::min(a, b) = b < a ? b : a
  return b < a ? b : a;
}
inline v2d v2max(v2d a, v2d b) {  // std::max(a, b) = a < b ? b : a
  return a < b ? b : a;
}
inline v2d v2sqrt(v2d x) {
#if defined(__SSE2__)
  return __builtin_ia32_sqrtpd(x);
#else
  for (int l = 0; l < 2; ++l) x[l] = std::sqrt(x[l]);
  return x;
#endif
}
inline v2d v2harten_abs(v2d lambda, v2d delta) {  // harten_abs (solver/weiss_smith.hpp)
  const v2d a = v2abs(lambda);
  return a < delta ? 0.5 * (lambda * lambda + delta * delta) / delta : a;
}

// roe_flux of face l = 0, 1: states qL[l], qR[l], area vector S[l] with |S| = area[l], grid
// flux vgn[l], squared Ur floor floor2[l]; the fluxes to f[l].
inline void roe_flux2(const Constants& k, const RoeSettings& rs, const Vec5* qL, const Vec5* qR,
                      const double* const* S_, const double* area_, const double* vgn_,
                      const double* floor2_, Vec5* f) {
  auto pk = [](double a, double b) { return v2d{a, b}; };
  const v2d pL = pk(qL[0][kP], qL[1][kP]), pR = pk(qR[0][kP], qR[1][kP]);
  const v2d TL = pk(qL[0][kT], qL[1][kT]), TR = pk(qR[0][kT], qR[1][kT]);
  v2d uL[3], uR[3], S[3];
  for (int a = 0; a < 3; ++a) {
    uL[a] = pk(qL[0][kU + a], qL[1][kU + a]);
    uR[a] = pk(qR[0][kU + a], qR[1][kU + a]);
    S[a] = pk(S_[0][a], S_[1][a]);
  }
  const v2d area = pk(area_[0], area_[1]), vgn = pk(vgn_[0], vgn_[1]);
  const v2d floor2 = pk(floor2_[0], floor2_[1]);
  auto dot = [](const v2d* a, const v2d* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const v2d rhoL = pL / (k.R * TL), rhoR = pR / (k.R * TR);
  const v2d HL = k.cp * TL + 0.5 * dot(uL, uL);
  const v2d HR = k.cp * TR + 0.5 * dot(uR, uR);
  const v2d mL = rhoL * (dot(uL, S) - vgn), mR = rhoR * (dot(uR, S) - vgn);
  // Central part 1/2 (F_L + F_R).
  v2d fo[5];
  fo[kRho] = 0.5 * (mL + mR);
  for (int a = 0; a < 3; ++a)
    fo[kMomX + a] = 0.5 * ((mL * uL[a] + pL * S[a]) + (mR * uR[a] + pR * S[a]));
  fo[kRhoE] = 0.5 * ((mL * HL + pL * vgn) + (mR * HR + pR * vgn));
  // Roe average.
  const v2d sl = v2sqrt(rhoL), sr = v2sqrt(rhoR);
  const v2d wl = sl / (sl + sr), wr = 1.0 - wl;
  v2d u[3];
  for (int a = 0; a < 3; ++a) u[a] = wl * uL[a] + wr * uR[a];
  const v2d H = wl * HL + wr * HR;
  const v2d u2 = dot(u, u);
  const v2d T = (H - 0.5 * u2) * k.inv_cp;
  const v2d rho = sl * sr, inv_rho = 1.0 / rho, inv_T = 1.0 / T;
  // dQ = (dW/dQ)^-1 (W_R - W_L).
  const v2d drho = rhoR - rhoL;
  v2d dm[3];
  for (int a = 0; a < 3; ++a) dm[a] = rhoR * uR[a] - rhoL * uL[a];
  const v2d dE = (rhoR * HR - pR) - (rhoL * HL - pL);
  const v2d dp = k.gm1 * (dE - dot(u, dm) + 0.5 * u2 * drho);
  v2d du[3];
  for (int a = 0; a < 3; ++a) du[a] = (dm[a] - u[a] * drho) * inv_rho;
  const v2d dT = (dp - k.R * T * drho) * inv_rho * k.inv_R;
  // Eigen-system of Gamma^-1 A with Ur^2.
  const v2d inv_area = 1.0 / area;
  v2d n[3];
  for (int a = 0; a < 3; ++a) n[a] = S[a] * inv_area;
  const v2d U = dot(u, n) - vgn * inv_area;
  const v2d c2 = k.gamma * k.R * T, inv_c2 = k.inv_gR * inv_T;
  const v2d ur_2 = rs.precondition ? v2min(c2, v2max(v2max(u2, U * U), floor2)) : c2;
  const v2d b = v2min(v2d{1.0, 1.0}, ur_2 * inv_c2);
  const v2d alpha = 0.5 * (1.0 - b);
  const v2d up = U * (1.0 - alpha);
  const v2d cpr = v2sqrt(alpha * alpha * U * U + b * c2);
  const v2d phi = k.gm1 * T * inv_rho * inv_c2;
  const v2d lp = up + cpr, lm = up - cpr;
  // |.| with Harten's fix.
  const v2d sr_ = v2abs(up) + cpr;
  const v2d f0 =
      rs.entropy_fix_convective > 0.0 ? v2harten_abs(U, rs.entropy_fix_convective * sr_) : v2abs(U);
  const v2d dac = rs.entropy_fix * sr_;
  const v2d fp = rs.entropy_fix > 0.0 ? v2harten_abs(lp, dac) : v2abs(lp);
  const v2d fm = rs.entropy_fix > 0.0 ? v2harten_abs(lm, dac) : v2abs(lm);
  // |Gamma^-1 A| dQ.
  const v2d dun = dot(n, du);
  v2d dut[3];
  for (int a = 0; a < 3; ++a) dut[a] = du[a] - dun * n[a];
  const v2d ds = dT - phi * dp;
  const v2d inv2 = 0.5 * inv_rho / cpr;
  const v2d ap = (dp + rho * (lp - b * U) * dun) * inv2;
  const v2d am = -(dp + rho * (lm - b * U) * dun) * inv2;
  const v2d pp = rho * (fp * ap * (lp - U) + fm * am * (lm - U));
  const v2d un = fp * ap + fm * am;
  v2d xu[3];
  for (int a = 0; a < 3; ++a) xu[a] = f0 * dut[a] + un * n[a];
  const v2d xT = f0 * ds + phi * pp;
  // Gamma x, Theta = max(1/Ur^2, 1/c^2) + 1/(c_p T).
  const v2d theta = v2max(1.0 / ur_2, inv_c2) + k.inv_cp * inv_T;
  const v2d s = theta * pp - rho * inv_T * xT;
  const v2d h = 0.5 * area;
  fo[kRho] -= h * s;
  for (int a = 0; a < 3; ++a) fo[kMomX + a] -= h * (s * u[a] + rho * xu[a]);
  fo[kRhoE] -= h * (s * H - pp + rho * (dot(u, xu) + k.cp * xT));
  for (int l = 0; l < 2; ++l)
    for (int v = 0; v < 5; ++v) f[l][v] = fo[v][l];
}

// viscous_flux of face l = 0, 1: gradients gl[l], gr[l] of the two cells, their states ql[l],
// qr[l], dr[l] = x_R - x_L and the area vector S[l]; the fluxes to f[l].
inline void viscous_flux2(const Constants& k, const double* const* gl, const double* const* gr,
                          const Vec5* ql, const Vec5* qr, const Vec3* dr_, const double* const* S_,
                          Vec5* f) {
  auto pk = [](double a, double b) { return v2d{a, b}; };
  v2d dr[3], S[3];
  for (int a = 0; a < 3; ++a) {
    dr[a] = pk(dr_[0][a], dr_[1][a]);
    S[a] = pk(S_[0][a], S_[1][a]);
  }
  const v2d inv_len = 1.0 / v2sqrt(dr[0] * dr[0] + dr[1] * dr[1] + dr[2] * dr[2]);
  v2d t[3];
  for (int a = 0; a < 3; ++a) t[a] = dr[a] * inv_len;
  v2d g[4][3];  // g[a][b] = d q_a / d x_b at the face
  for (int a = 0; a < 4; ++a) {
    v2d avg[3];
    for (int b = 0; b < 3; ++b)
      avg[b] =
          0.5 * (pk(gl[0][3 * a + b], gl[1][3 * a + b]) + pk(gr[0][3 * a + b], gr[1][3 * a + b]));
    const v2d jump = pk(qr[0][kU + a] - ql[0][kU + a], qr[1][kU + a] - ql[1][kU + a]);
    const v2d corr = (avg[0] * t[0] + avg[1] * t[1] + avg[2] * t[2]) - jump * inv_len;
    for (int b = 0; b < 3; ++b) g[a][b] = avg[b] - corr * t[b];
  }
  const v2d mu = pk(k.mu(0.5 * (ql[0][kT] + qr[0][kT])), k.mu(0.5 * (ql[1][kT] + qr[1][kT])));
  const v2d div = g[0][0] + g[1][1] + g[2][2];
  v2d tS[3];
  for (int a = 0; a < 3; ++a)
    tS[a] = mu * ((g[a][0] + g[0][a]) * S[0] + (g[a][1] + g[1][a]) * S[1] +
                  (g[a][2] + g[2][a]) * S[2] - (2.0 / 3.0) * div * S[a]);
  v2d uf[3];
  for (int a = 0; a < 3; ++a)
    uf[a] = 0.5 * (pk(ql[0][kU + a], ql[1][kU + a]) + pk(qr[0][kU + a], qr[1][kU + a]));
  const v2d e = (uf[0] * tS[0] + uf[1] * tS[1] + uf[2] * tS[2]) +
                mu * k.cp_pr * (g[3][0] * S[0] + g[3][1] * S[1] + g[3][2] * S[2]);
  for (int l = 0; l < 2; ++l) {
    f[l][kRho] = 0.0;
    for (int a = 0; a < 3; ++a) f[l][kMomX + a] = tS[a][l];
    f[l][kRhoE] = e[l];
  }
}

}  // namespace flapwing::solver::kernels

// Verification: compressible Couette flow between an adiabatic wall at rest (y = 0) and an
// isothermal wall moving with U = 1 (y = 1), solved to steady state on a 1D column of cells with
// the preconditioned Roe flux, the viscous flux, the wall ghost states and an implicit operator
// built from A+/A-, the thin-layer viscous Jacobian and the ghost Jacobians. Exact solution
// (constant p, tau = mu U, k T' + u tau = 0 with T'(0) = 0):
//   u = U y,  T = T_w + Pr U^2 / (2 c_p) (1 - y^2).
// The velocity is linear and reproduced to round-off; the temperature (viscous heating) checks
// the sign of the viscous work in the energy flux and the adiabatic/isothermal ghost states.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/bc/ghost_jacobian.hpp"
#include "solver/bc/wall.hpp"
#include "solver/flux_jacobian.hpp"
#include "solver/roe.hpp"
#include "solver/viscous_flux.hpp"
#include "tests/solver/block_tridiagonal.hpp"

using namespace flapwing::solver;

namespace {

using flapwing::solver::test::block_tridiagonal_solve;

struct CouetteResult {
  int iterations;
  double u_error;  // max |u - y|
  double t_error;  // max |T - T_exact| / heating amplitude
  double v_max;    // max |v|
};

CouetteResult couette(int n) {
  GasModel gas;
  gas.mach = 0.2;
  gas.reynolds = 10.0;
  RoeSettings rs;
  const PreconditionedRoe roe(gas, rs);
  const double dy = 1.0 / n, T_wall = 1.0;
  const Vec3 S(0, 1, 0), top_velocity(1, 0, 0);
  const double ur_floor = reference_velocity_floor(1e-3, viscosity(gas, 1.0), dy);
  std::vector<Vec5> q(n, free_stream(gas, Vec3(1, 0, 0)));
  for (auto& x : q) x[kU] = 0.5;
  const Mat5 j_bottom = ghost_no_slip_adiabatic_wall_jacobian();
  const Mat5 j_top = ghost_no_slip_isothermal_wall_jacobian();
  std::vector<Mat5> lower(n, Mat5::Zero()), diag(n), upper(n, Mat5::Zero());
  std::vector<Vec5> rhs(n);
  int it = 0;
  for (; it < 200; ++it) {
    const Vec5 gb = ghost_no_slip_adiabatic_wall(q[0], Vec3::Zero());
    const Vec5 gt = ghost_no_slip_isothermal_wall(q[n - 1], top_velocity, T_wall);
    auto left = [&](int f) -> const Vec5& { return f == 0 ? gb : q[f - 1]; };
    auto right = [&](int f) -> const Vec5& { return f == n ? gt : q[f]; };
    std::vector<Mat5> nv(n + 1);
    double res_max = 0;
    for (auto& r : rhs) r.setZero();
    for (int f = 0; f <= n; ++f) {
      const Vec5& ql = left(f);
      const Vec5& qr = right(f);
      const Vec5 qf = 0.5 * (ql + qr);
      PrimitiveGradient g;
      for (int k = 0; k < 4; ++k) g[k] = Vec3(0, (qr[kU + k] - ql[kU + k]) / dy, 0);
      const Vec5 flux = roe.flux(ql, qr, S, 0.0, ur_floor) - viscous_flux(gas, qf, g, S);
      nv[f] = viscous_jacobian_thin_layer(gas, qf, S, dy);
      if (f > 0) rhs[f - 1] -= flux;
      if (f < n) rhs[f] += flux;
    }
    for (const auto& r : rhs) res_max = std::max(res_max, r.cwiseAbs().maxCoeff());
    if (res_max < 1e-12) break;  // round-off floor ~2e-13 (fluxes ~ p = 17.9)
    std::vector<SplitJacobians> jac(n);
    for (int i = 0; i < n; ++i) jac[i] = split_flux_jacobians(roe, q[i], S, 0.0, ur_floor);
    for (int i = 0; i < n; ++i) {
      const double c = sound_speed(gas, q[i][kT]);
      const double ur = reference_velocity(velocity(q[i]).norm(), c, ur_floor);
      const double dtau = 1e4 * dy / preconditioned_spectral_radius(gas, q[i], S, 0.0, ur);
      diag[i] = dy / dtau * weiss_smith_matrix(gas, q[i], ur) + jac[i].plus - jac[i].minus + nv[i] +
                nv[i + 1];
      if (i > 0) lower[i] = -jac[i - 1].plus - nv[i];
      if (i < n - 1) upper[i] = jac[i + 1].minus - nv[i + 1];
    }
    diag[0] +=
        -split_flux_jacobians(roe, gb, S, 0.0, ur_floor).plus * j_bottom + nv[0] * (-j_bottom);
    diag[n - 1] += split_flux_jacobians(roe, gt, S, 0.0, ur_floor).minus * j_top - nv[n] * j_top;
    const std::vector<Vec5> dq = block_tridiagonal_solve(lower, diag, upper, rhs);
    for (int i = 0; i < n; ++i) q[i] += dq[i];
  }
  CouetteResult r{it, 0, 0, 0};
  const double heating = gas.prandtl / (2.0 * gas.cp());
  for (int i = 0; i < n; ++i) {
    const double y = (i + 0.5) * dy;
    r.u_error = std::max(r.u_error, std::abs(q[i][kU] - y));
    r.v_max = std::max(r.v_max, std::abs(q[i][kV]));
    const double T_exact = T_wall + heating * (1.0 - y * y);
    r.t_error = std::max(r.t_error, std::abs(q[i][kT] - T_exact) / heating);
  }
  return r;
}

}  // namespace

TEST_CASE("Couette flow with viscous heating", "[solver][verification]") {
  const CouetteResult c16 = couette(16);
  const CouetteResult c32 = couette(32);
  std::printf(
      "[couette] n=16: %d its, |u-y| %.2e, T err/heating %.2e; n=32: %d its, |u-y| %.2e, "
      "T err/heating %.2e, |v| %.1e\n",
      c16.iterations, c16.u_error, c16.t_error, c32.iterations, c32.u_error, c32.t_error,
      c32.v_max);
  CHECK(c16.iterations < 20);
  CHECK(c32.iterations < 20);
  CHECK(c32.u_error < 1e-10);
  CHECK(c32.v_max < 1e-10);
  CHECK(c32.t_error < 0.02);
  CHECK(c32.t_error < 0.6 * c16.t_error);  // converges with the grid
}

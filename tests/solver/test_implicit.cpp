// Verification: implicit (backward-Euler) pseudo-time iteration of a low-Mach 1D flow built from
// the split flux Jacobians A+/A-, the Weiss-Smith time term and the far-field ghost Jacobian --
// the 1D analogue of one AF-ADI sweep (a block-tridiagonal solve per line). With the Jacobians
// consistent with the first-order Roe residual, large pseudo-time steps converge in a few
// iterations; wrong signs (e.g. A+ + A- on the diagonal) stall. For the characteristic far field
// the boundary term A+(Q_g) dQ_g/dQ_i nearly vanishes (it is zero at the free stream, see
// test_boundary.cpp): a non-reflecting boundary adds nothing to the implicit operator.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/bc/farfield.hpp"
#include "solver/bc/ghost_jacobian.hpp"
#include "solver/flux_jacobian.hpp"
#include "solver/roe.hpp"
#include "solver/weiss_smith.hpp"
#include "tests/solver/block_tridiagonal.hpp"

using namespace flapwing::solver;

namespace {

using flapwing::solver::test::block_tridiagonal_solve;

// Iterations until max |Q - Q_inf| < 1e-10 (plus round-off in p) from a 5e-2 perturbation.
int implicit_iterations(double mach, bool precondition, double cfl, int max_iter) {
  GasModel gas;
  gas.mach = mach;
  RoeSettings rs;
  rs.precondition = precondition;
  const PreconditionedRoe roe(gas, rs);
  const int n = 64;
  const double dx = 1.0 / n, ur_floor = 1e-3;
  const Vec5 qinf = free_stream(gas, Vec3(1, 0, 0));
  const Vec3 ex(1, 0, 0);
  std::vector<Vec5> q(n);
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * dx;
    const double g = 0.05 * std::exp(-std::pow((x - 0.5) / 0.1, 2));
    q[i] = qinf + primitive(g, Vec3(g, 0.5 * g, 0), g);
  }
  std::vector<Mat5> lower(n, Mat5::Zero()), diag(n), upper(n, Mat5::Zero());
  std::vector<Vec5> rhs(n);
  for (int it = 0; it < max_iter; ++it) {
    double dev = 0;
    for (int i = 0; i < n; ++i) {
      if (!q[i].allFinite()) return max_iter;
      Vec5 d = (q[i] - qinf).cwiseAbs();
      // absolute pressure p_inf = 1/(gamma M^2) carries round-off of a few ulps (1.2e-10 at
      // M = 0.001): allow 1e-15 p_inf on top of the tolerance
      d[kP] = std::max(0.0, d[kP] - 1e-15 * qinf[kP]);
      dev = std::max(dev, d.maxCoeff());
    }
    if (dev < 1e-10) return it;
    const Vec5 gl = ghost_far_field(roe, q[0], qinf, -ex, 0.0, ur_floor);
    const Vec5 gr = ghost_far_field(roe, q[n - 1], qinf, ex, 0.0, ur_floor);
    for (auto& r : rhs) r.setZero();
    for (int f = 0; f <= n; ++f) {  // residual R_i = F_{i+1/2} - F_{i-1/2}; rhs = -R
      const Vec5 flux = roe.flux(f == 0 ? gl : q[f - 1], f == n ? gr : q[f], ex, 0.0, ur_floor);
      if (f > 0) rhs[f - 1] -= flux;
      if (f < n) rhs[f] += flux;
    }
    std::vector<SplitJacobians> jac(n);
    for (int i = 0; i < n; ++i) jac[i] = split_flux_jacobians(roe, q[i], ex, 0.0, ur_floor);
    for (int i = 0; i < n; ++i) {
      const double ur = face_reference_velocity(gas, q[i], q[i][kU], ur_floor, precondition);
      const double dtau = cfl * dx / preconditioned_spectral_radius(gas, q[i], ex, 0.0, ur);
      diag[i] = dx / dtau * weiss_smith_matrix(gas, q[i], ur) + jac[i].plus - jac[i].minus;
      if (i > 0) lower[i] = -jac[i - 1].plus;
      if (i < n - 1) upper[i] = jac[i + 1].minus;
    }
    // boundary faces: F(Q_g(Q_0), Q_0) and F(Q_{n-1}, Q_g(Q_{n-1}))
    const SplitJacobians jl = split_flux_jacobians(roe, gl, ex, 0.0, ur_floor);
    const SplitJacobians jr = split_flux_jacobians(roe, gr, ex, 0.0, ur_floor);
    diag[0] -= jl.plus * ghost_far_field_jacobian(gas, q[0], -ex, 0.0, ur_floor, precondition);
    diag[n - 1] +=
        jr.minus * ghost_far_field_jacobian(gas, q[n - 1], ex, 0.0, ur_floor, precondition);
    const std::vector<Vec5> dq = block_tridiagonal_solve(lower, diag, upper, rhs);
    for (int i = 0; i < n; ++i) q[i] += dq[i];
  }
  return max_iter;
}

}  // namespace

TEST_CASE("implicit pseudo-time iteration with A+/A- and ghost Jacobians converges fast",
          "[solver][verification]") {
  const int p2 = implicit_iterations(1e-2, true, 1e3, 200);
  const int p3 = implicit_iterations(1e-3, true, 1e3, 200);
  const int p2_cfl10 = implicit_iterations(1e-2, true, 10.0, 400);
  const int s1 = implicit_iterations(1e-1, false, 1e3, 200);
  std::printf(
      "[implicit] iterations to 1e-10: preconditioned CFL 1e3 M=0.01 %d, M=0.001 %d; "
      "CFL 10 M=0.01 %d; standard Roe CFL 1e3 M=0.1 %d\n",
      p2, p3, p2_cfl10, s1);
  CHECK(p2 < 40);
  CHECK(p3 < 40);
  CHECK(p2_cfl10 < 200);
  CHECK(p2 < p2_cfl10);
  CHECK(s1 < 40);
}

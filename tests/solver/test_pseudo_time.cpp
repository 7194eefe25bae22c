// Verification: pseudo-time convergence of a low-Mach 1D flow with the preconditioned Roe flux,
// the Weiss-Smith time term and the characteristic far field at both ends. A perturbation of
// pressure, velocity and temperature in a uniform stream must leave the domain; with
// preconditioning the number of pseudo-iterations is independent of the Mach number (WS95),
// without it the entropy wave needs O(1/M) iterations. The far field has to let every wave out
// (with the Mach-independent count at 0.001 the acoustic waves leave as fast as at 0.1).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/bc/farfield.hpp"
#include "solver/roe.hpp"
#include "solver/weiss_smith.hpp"

using namespace flapwing::solver;

namespace {

// Returns the number of explicit local-pseudo-time steps until max |Q - Q_inf| (pressure scaled
// by rho U^2) drops from 5e-2 to 1e-8, or max_iter.
int iterations_to_converge(double mach, bool precondition, int max_iter) {
  GasModel gas;
  gas.mach = mach;
  RoeSettings rs;
  rs.precondition = precondition;
  const PreconditionedRoe roe(gas, rs);
  const int n = 64;
  const double dx = 1.0 / n, cfl = 0.9, ur_floor = 1e-3;
  const Vec5 qinf = free_stream(gas, Vec3(1, 0, 0));
  std::vector<Vec5> q(n), res(n);
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * dx;
    const double g = 0.05 * std::exp(-std::pow((x - 0.5) / 0.1, 2));
    q[i] = qinf + primitive(g, Vec3(g, 0.5 * g, 0), g);
  }
  const Vec3 ex(1, 0, 0);
  for (int it = 0; it < max_iter; ++it) {
    double dev = 0;
    for (int i = 0; i < n; ++i) {
      if (!q[i].allFinite()) return max_iter;
      dev = std::max(dev, (q[i] - qinf).cwiseAbs().maxCoeff());
    }
    if (dev < 1e-8) return it;
    const Vec5 gl = ghost_far_field(roe, q[0], qinf, -ex, 0.0, ur_floor);
    const Vec5 gr = ghost_far_field(roe, q[n - 1], qinf, ex, 0.0, ur_floor);
    for (auto& r : res) r.setZero();
    for (int f = 0; f <= n; ++f) {
      const Vec5& ql = f == 0 ? gl : q[f - 1];
      const Vec5& qr = f == n ? gr : q[f];
      const Vec5 flux = roe.flux(ql, qr, ex, 0.0, ur_floor);
      if (f > 0) res[f - 1] += flux;
      if (f < n) res[f] -= flux;
    }
    for (int i = 0; i < n; ++i) {
      const double ur = face_reference_velocity(gas, q[i], q[i][kU], ur_floor, precondition);
      const double dtau = cfl * dx / preconditioned_spectral_radius(gas, q[i], ex, 0.0, ur);
      q[i] -= dtau / dx * weiss_smith_solve(gas, q[i], ur, res[i]);
    }
  }
  return max_iter;
}

}  // namespace

TEST_CASE("preconditioned pseudo-time convergence is independent of the Mach number",
          "[solver][verification]") {
  const int p2 = iterations_to_converge(1e-2, true, 20000);
  const int p3 = iterations_to_converge(1e-3, true, 20000);
  const int p1 = iterations_to_converge(1e-1, true, 20000);
  const int s1 = iterations_to_converge(1e-1, false, 20000);
  const int s2 = iterations_to_converge(1e-2, false, 20000);
  std::printf(
      "[pseudo-time] iterations: preconditioned M=0.1 %d, 0.01 %d, 0.001 %d; "
      "standard Roe M=0.1 %d, 0.01 %d\n",
      p1, p2, p3, s1, s2);
  CHECK(p2 < 2000);
  CHECK(std::abs(p3 - p2) <= 0.1 * p2);
  CHECK(std::abs(p1 - p2) <= 0.2 * p2);
  CHECK(s2 > 5 * p2);
  CHECK(s2 > 5 * s1);  // O(1/M)
}

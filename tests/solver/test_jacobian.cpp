// Analytic Jacobians against central finite differences.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cstdio>
#include <random>

#include "solver/flux_jacobian.hpp"
#include "solver/gas_model.hpp"
#include "solver/inviscid_flux.hpp"
#include "solver/roe.hpp"
#include "tests/solver/random_states.hpp"

using namespace flapwing::solver;
using flapwing::solver::test::gas_at;
using flapwing::solver::test::random_state;
using flapwing::solver::test::random_vector;
using flapwing::solver::test::rel_err;

namespace {

// Central-difference Jacobian of f at q, steps relative to each component (1e-4: the
// truncation error is ~1e-8 while the round-off of rho E ~ 1/M^2 stays below 1e-7 at M = 0.01).
template <class F>
Mat5 fd_jacobian(F&& f, const Vec5& q) {
  Mat5 j;
  for (int k = 0; k < 5; ++k) {
    const double h = 1e-4 * std::max(std::abs(q[k]), 1.0);
    Vec5 qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    j.col(k) = (f(qp) - f(qm)) / (2 * h);
  }
  return j;
}

}  // namespace

TEST_CASE("dW/dQ: analytic vs finite differences, and its analytic inverse", "[solver][jacobian]") {
  std::mt19937 rng(21);
  double worst = 0, worst_inv = 0;
  for (double mach : {0.01, 0.2, 1.2}) {
    const GasModel gas = gas_at(mach);
    for (int k = 0; k < 50; ++k) {
      const Vec5 q = random_state(rng, gas);
      const Mat5 m = dw_dq(gas, q);
      const Mat5 fd = fd_jacobian([&](const Vec5& x) { return to_conservative(gas, x); }, q);
      worst = std::max(worst, rel_err(m, fd));
      Mat5 inv;
      for (int j = 0; j < 5; ++j) inv.col(j) = dq_from_dw(gas, q, Vec5::Unit(j));
      worst_inv = std::max(worst_inv, rel_err(Mat5(inv * m), Mat5(Mat5::Identity())));
    }
  }
  std::printf("[jacobian] dW/dQ vs FD max rel %.2e; inverse %.2e\n", worst, worst_inv);
  CHECK(worst < 1e-6);
  CHECK(worst_inv < 1e-11);
}

TEST_CASE("dF/dQ: analytic vs finite differences (moving face)", "[solver][jacobian]") {
  std::mt19937 rng(22);
  double worst = 0;
  for (double mach : {0.01, 0.2, 1.2}) {
    const GasModel gas = gas_at(mach);
    for (int k = 0; k < 50; ++k) {
      const Vec5 q = random_state(rng, gas);
      const Vec3 S = random_vector(rng, 2.0);
      const double vgn = random_vector(rng).dot(S);
      const Mat5 a = inviscid_flux_jacobian(gas, q, S, vgn);
      const Mat5 fd = fd_jacobian([&](const Vec5& x) { return inviscid_flux(gas, x, S, vgn); }, q);
      worst = std::max(worst, rel_err(a, fd));
    }
  }
  std::printf("[jacobian] dF/dQ vs FD max rel %.2e\n", worst);
  CHECK(worst < 1e-6);
}

TEST_CASE("A+ and A- are the derivatives of the Roe flux at equal states", "[solver][jacobian]") {
  // d Roe(qL, qR)/d qL = (A + D)/2 and d/d qR = (A - D)/2 at qL = qR (the derivative of the
  // frozen dissipation matrix multiplies a zero jump).
  std::mt19937 rng(23);
  double worst = 0;
  for (double mach : {0.02, 0.4}) {
    const GasModel gas = gas_at(mach);
    for (bool pre : {true, false}) {
      RoeSettings rs;
      rs.precondition = pre;
      rs.entropy_fix = 0.1;
      rs.entropy_fix_convective = 0.05;
      const PreconditionedRoe roe(gas, rs);
      for (int k = 0; k < 30; ++k) {
        const Vec5 q = random_state(rng, gas);
        const Vec3 S = random_vector(rng, 2.0);
        const double vgn = random_vector(rng, 0.3).dot(S);
        const double floor = 1e-2;
        const SplitJacobians j = split_flux_jacobians(roe, q, S, vgn, floor);
        const Mat5 dl =
            fd_jacobian([&](const Vec5& x) { return roe.flux(x, q, S, vgn, floor); }, q);
        const Mat5 dr =
            fd_jacobian([&](const Vec5& x) { return roe.flux(q, x, S, vgn, floor); }, q);
        const double scale = inviscid_flux_jacobian(gas, q, S, vgn).cwiseAbs().maxCoeff();
        worst = std::max(worst, (j.plus - dl).cwiseAbs().maxCoeff() / scale);
        worst = std::max(worst, (j.minus - dr).cwiseAbs().maxCoeff() / scale);
      }
    }
  }
  std::printf("[jacobian] A+/A- vs FD of the Roe flux max rel %.2e\n", worst);
  CHECK(worst < 1e-6);
}

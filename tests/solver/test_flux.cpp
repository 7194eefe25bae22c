// Gas model conversions, physical inviscid flux and the (preconditioned) Roe flux.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>

#include "solver/inviscid_flux.hpp"
#include "solver/roe.hpp"
#include "tests/solver/random_states.hpp"

using namespace flapwing::solver;
using flapwing::solver::test::gas_at;
using flapwing::solver::test::random_state;
using flapwing::solver::test::random_vector;
using flapwing::solver::test::rel_err;

TEST_CASE("gas model: non-dimensional free stream and conversions", "[solver][gas]") {
  const GasModel gas = gas_at(0.05);
  const Vec5 qinf = free_stream(gas, Vec3(1, 0, 0));
  CHECK(density(gas, qinf) == Approx(1.0).epsilon(1e-15));
  CHECK(sound_speed(gas, 1.0) == Approx(1.0 / gas.mach).epsilon(1e-14));
  CHECK(gas.cp() - gas.cv() == Approx(gas.gas_constant()).epsilon(1e-14));
  CHECK(viscosity(gas, 1.0) == Approx(1.0 / gas.reynolds).epsilon(1e-15));
  CHECK(conductivity(gas, 1.0) == Approx(gas.cp() / (gas.prandtl * gas.reynolds)).epsilon(1e-15));

  GasModel suth = gas;
  suth.viscosity_law = ViscosityLaw::Sutherland;
  CHECK(viscosity(suth, 1.0) == Approx(1.0 / gas.reynolds).epsilon(1e-15));
  // Sutherland at 2 T_inf for air (S = 110.4 K, T_inf = 288.15 K): mu/mu_inf = 1.6311...
  const double S = suth.sutherland_ratio;
  CHECK(viscosity_ratio(suth, 2.0) == Approx(std::pow(2.0, 1.5) * (1 + S) / (2 + S)));
  CHECK(viscosity_ratio(suth, 2.0) > 1.5);

  std::mt19937 rng(1);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    const Vec5 q = random_state(rng, gas);
    worst = std::max(worst, rel_err(to_primitive(gas, to_conservative(gas, q)), q));
    // rho E = p/(gamma-1) + rho |u|^2 / 2
    const Vec5 w = to_conservative(gas, q);
    CHECK(
        w[kRhoE] ==
        Approx(q[kP] / (gas.gamma - 1) + 0.5 * w[kRho] * velocity(q).squaredNorm()).epsilon(1e-13));
  }
  std::printf("[gas] primitive<->conservative round trip max rel err %.2e\n", worst);
  CHECK(worst < 1e-13);

  CHECK(is_physical(qinf));
  CHECK_FALSE(is_physical(primitive(-1.0, Vec3::Zero(), 1.0)));
  CHECK_FALSE(is_physical(primitive(1.0, Vec3::Zero(), 0.0)));
  CHECK_FALSE(is_physical(primitive(1.0, Vec3(std::nan(""), 0, 0), 1.0)));

  GasModel bad = gas;
  bad.mach = 0.0;
  CHECK_THROWS_AS(bad.validate(), flapwing::InputError);
  CHECK_NOTHROW(gas.validate());
}

TEST_CASE("inviscid flux: moving face equals flux relative to the face plus pressure work",
          "[solver][flux]") {
  const GasModel gas = gas_at(0.3);
  const Vec5 q = primitive(gas.free_stream_pressure(), Vec3(0.3, -0.2, 0.1), 1.1);
  const Vec3 S(0.2, 0.5, -0.1);
  const Vec3 xt(0.4, 0.1, 0.7);
  const double vgn = xt.dot(S);
  const Vec5 f = inviscid_flux(gas, q, S, vgn);
  const Vec5 w = to_conservative(gas, q);
  // F = W (u - x_t).S + p (0, S, u.S)
  Vec5 expect = w * (velocity(q) - xt).dot(S);
  expect.segment<3>(1) += q[kP] * S;
  expect[4] += q[kP] * velocity(q).dot(S);
  CHECK(rel_err(f, expect) < 1e-14);
  // A face moving with the fluid carries no mass.
  CHECK(std::abs(inviscid_flux(gas, q, S, velocity(q).dot(S))[0]) < 1e-15);
}

TEST_CASE("Roe flux is consistent: Roe(q, q) = F(q)", "[solver][roe]") {
  std::mt19937 rng(2);
  double worst = 0;
  for (double mach : {0.01, 0.1, 0.8}) {
    const GasModel gas = gas_at(mach);
    for (bool pre : {true, false}) {
      RoeSettings rs;
      rs.precondition = pre;
      rs.entropy_fix_convective = 0.05;
      const PreconditionedRoe roe(gas, rs);
      for (int k = 0; k < 50; ++k) {
        const Vec5 q = random_state(rng, gas);
        const Vec3 S = random_vector(rng, 2.0);
        const double vgn = random_vector(rng).dot(S);
        const Vec5 f = inviscid_flux(gas, q, S, vgn);
        const double e = rel_err(roe.flux(q, q, S, vgn, 1e-3), f);
        worst = std::max(worst, e);
      }
    }
  }
  std::printf("[roe] consistency max rel err %.2e\n", worst);
  CHECK(worst < 1e-13);
}

TEST_CASE("Roe flux is rotationally invariant", "[solver][roe]") {
  std::mt19937 rng(3);
  double worst = 0;
  for (double mach : {0.02, 0.5}) {
    const GasModel gas = gas_at(mach);
    for (bool pre : {true, false}) {
      RoeSettings rs;
      rs.precondition = pre;
      const PreconditionedRoe roe(gas, rs);
      for (int k = 0; k < 50; ++k) {
        const Vec5 qL = random_state(rng, gas);
        const Vec5 qR = random_state(rng, gas);
        const Vec3 S = random_vector(rng, 1.5);
        const Vec3 xt = random_vector(rng, 0.5);
        const Eigen::Matrix3d R =
            Eigen::AngleAxisd(3.0 * rng() / double(rng.max()), random_vector(rng).normalized())
                .toRotationMatrix();
        auto rot = [&](const Vec5& q) { return primitive(q[kP], R * velocity(q), q[kT]); };
        const Vec5 f = roe.flux(qL, qR, S, xt.dot(S), 1e-2);
        const Vec5 fr = roe.flux(rot(qL), rot(qR), R * S, (R * xt).dot(R * S), 1e-2);
        Vec5 expect = f;
        expect.segment<3>(1) = R * f.segment<3>(1);
        worst = std::max(worst, rel_err(fr, expect));
      }
    }
  }
  std::printf("[roe] rotational invariance max rel err %.2e\n", worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("Roe flux upwinds supersonic flow exactly", "[solver][roe]") {
  const GasModel gas = gas_at(2.0);  // c_inf = 0.5, |u| ~ 1 .. 2
  std::mt19937 rng(4);
  double worst = 0;
  int count = 0;
  for (bool pre : {false, true}) {
    RoeSettings rs;
    rs.precondition = pre;
    rs.entropy_fix = 0.1;
    const PreconditionedRoe roe(gas, rs);
    for (int k = 0; k < 200; ++k) {
      const Vec5 qL = random_state(rng, gas, 3.0);
      const Vec5 qR = random_state(rng, gas, 3.0);
      const Vec3 S = random_vector(rng);
      const Vec3 xt = random_vector(rng, 0.3);
      const double vgn = xt.dot(S);
      const Vec3 n = S.normalized();
      // all eigenvalues of the Roe state and of both sides of one sign (relative velocity)
      const Vec5 qa = roe_average(gas, qL, qR);
      auto mach_n = [&](const Vec5& q) {
        return (velocity(q) - xt).dot(n) / sound_speed(gas, q[kT]);
      };
      const double m = mach_n(qa);
      if (std::abs(m) < 1.5) continue;
      if (mach_n(qL) * m < 1.0 || mach_n(qR) * m < 1.0) continue;
      const Vec5 f = roe.flux(qL, qR, S, vgn, 1e-3);
      const Vec5 up = inviscid_flux(gas, m > 0 ? qL : qR, S, vgn);
      worst = std::max(worst, rel_err(f, up));
      ++count;
    }
  }
  std::printf("[roe] supersonic upwinding: %d samples, max rel err %.2e\n", count, worst);
  CHECK(count > 20);
  CHECK(worst < 1e-12);
}

TEST_CASE("Roe property: unpreconditioned Roe-state matrix maps dW to dF", "[solver][roe]") {
  std::mt19937 rng(5);
  double worst = 0;
  for (double mach : {0.05, 0.7}) {
    const GasModel gas = gas_at(mach);
    for (int k = 0; k < 100; ++k) {
      const Vec5 qL = random_state(rng, gas);
      const Vec5 qR = random_state(rng, gas);
      const Vec3 S = random_vector(rng);
      const double vgn = random_vector(rng).dot(S);
      const Vec5 qa = roe_average(gas, qL, qR);
      const Vec5 dq = dq_from_dw(gas, qa, to_conservative(gas, qR) - to_conservative(gas, qL));
      const double area = S.norm();
      const Vec3 n = S / area;
      const double c = sound_speed(gas, qa[kT]);
      const WeissSmithEigensystem es(gas, qa, n, velocity(qa).dot(n) - vgn / area, c);
      const Vec5 adw = area * weiss_smith_apply(
                                  gas, qa, c, es.apply(dq, es.convective(), es.plus(), es.minus()));
      const Vec5 df = inviscid_flux(gas, qR, S, vgn) - inviscid_flux(gas, qL, S, vgn);
      worst = std::max(worst, (adw - df).cwiseAbs().maxCoeff() /
                                  inviscid_flux(gas, qL, S, vgn).cwiseAbs().maxCoeff());
    }
  }
  std::printf("[roe] Roe property max err %.2e (relative to |F|)\n", worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("preconditioned dissipation scales with the flow speed at low Mach", "[solver][roe]") {
  // A velocity jump du across a face of a flow at speed 1: with preconditioning the momentum
  // dissipation is O(rho Ur du) independent of M; standard Roe gives O(rho c du) = O(du / M).
  auto momentum_dissipation = [](double mach, bool pre) {
    const GasModel gas = gas_at(mach);
    RoeSettings rs;
    rs.precondition = pre;
    const PreconditionedRoe roe(gas, rs);
    const Vec5 qL = free_stream(gas, Vec3(1, 0, 0));
    Vec5 qR = qL;
    qR[kU] += 1e-3;
    return roe.dissipation(qL, qR, Vec3(1, 0, 0), 0.0, 1e-3)[1];
  };
  const double p1 = momentum_dissipation(0.01, true), p2 = momentum_dissipation(0.001, true);
  const double s1 = momentum_dissipation(0.01, false), s2 = momentum_dissipation(0.001, false);
  std::printf("[roe] momentum dissipation: precond %.3e %.3e  standard %.3e %.3e\n", p1, p2, s1,
              s2);
  CHECK(p2 / p1 == Approx(1.0).epsilon(1e-3));
  CHECK(s2 / s1 == Approx(10.0).epsilon(1e-2));
  CHECK(s1 / p1 > 50.0);
}

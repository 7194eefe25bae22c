// Point functions of the scalar-diagonal AF-ADI operator (solver/diagonal_adi.hpp): the
// dual-time preconditioner G = (c_tau Gamma + c_t dW/dQ)/(c_tau + c_t) and the characteristic
// decomposition G^-1 A = T Lambda T^-1, checked against matrices built from the block
// operator's routines (weiss_smith_matrix, dw_dq, inviscid_flux_jacobian) and Eigen's LU.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <random>

#include "solver/diagonal_adi.hpp"
#include "solver/inviscid_flux.hpp"
#include "solver/weiss_smith.hpp"
#include "tests/solver/random_states.hpp"

using namespace flapwing::solver;
using flapwing::solver::test::gas_at;
using flapwing::solver::test::random_state;
using flapwing::solver::test::random_vector;
using flapwing::solver::test::rel_err;

namespace {

using Mat56 = Eigen::Matrix<double, 5, 6>;
using Mat65 = Eigen::Matrix<double, 6, 5>;

Mat65 to_characteristic_matrix(const PreconditionedCharacteristics& ch) {
  Mat65 m;
  for (int j = 0; j < 5; ++j) {
    const Char6 w = ch.to_characteristic(Vec5::Unit(j));
    for (int i = 0; i < 6; ++i) m(i, j) = w[i];
  }
  return m;
}

Mat56 from_characteristic_matrix(const PreconditionedCharacteristics& ch) {
  Mat56 m;
  for (int j = 0; j < 6; ++j) {
    Char6 w{};
    w[j] = 1.0;
    m.col(j) = ch.from_characteristic(w);
  }
  return m;
}

struct Case {
  GasModel gas;
  Vec5 q;
  Vec3 S;
  double vgn, ur, c_tau, c_t;
};

Case random_case(std::mt19937& rng, double mach, double ratio) {
  Case s{gas_at(mach), {}, {}, 0, 0, 0, 0};
  s.q = random_state(rng, s.gas);
  s.S = random_vector(rng, 2.0);
  s.vgn = random_vector(rng, 0.5).dot(s.S);
  std::uniform_real_distribution<double> d(0.0, 1.0);
  // Ur from 1e-3 to beyond c (weiss_smith_theta caps it at c).
  s.ur = std::pow(10.0, -3.0 + 4.0 * d(rng)) * (1.0 + velocity(s.q).norm());
  s.c_tau = std::pow(10.0, -2.0 + 4.0 * d(rng));
  s.c_t = ratio * s.c_tau;  // ratio = a0 dtau / dt
  return s;
}

}  // namespace

TEST_CASE("diagonal AF-ADI: G = N/(c_tau + c_t) is Weiss-Smith with the dual-time Ur",
          "[solver][diagonal]") {
  std::mt19937 rng(41);
  double worst_g = 0.0, worst_solve = 0.0;
  for (double mach : {0.01, 0.2, 1.5})
    for (double ratio : {0.0, 1e-3, 0.1, 1.0, 10.0, 1e3})
      for (int k = 0; k < 50; ++k) {
        const Case s = random_case(rng, mach, ratio);
        const Mat5 n = s.c_tau * weiss_smith_matrix(s.gas, s.q, s.ur) + s.c_t * dw_dq(s.gas, s.q);
        const Mat5 g = n / (s.c_tau + s.c_t);
        const double theta = weiss_smith_theta(s.gas, s.q, s.ur);
        const double b = dual_time_ur_ratio(s.gas, s.q, theta, s.c_tau, s.c_t);
        REQUIRE(b > 0.0);
        REQUIRE(b <= 1.0);
        // b = Ur'^2/c^2: the Weiss-Smith matrix at Ur' is G.
        const double ur_eff = std::sqrt(b) * sound_speed(s.gas, s.q[kT]);
        worst_g = std::max(worst_g, rel_err(weiss_smith_matrix(s.gas, s.q, ur_eff), g));
        const Vec5 x = random_vector(rng).norm() * Vec5::Random();
        const Vec5 ref = g.partialPivLu().solve(x);
        worst_solve =
            std::max(worst_solve, rel_err(weiss_smith_solve_ratio(s.gas, s.q, b, x), ref));
      }
  std::printf("G vs Weiss-Smith(Ur'): %.2e, G^-1 x: %.2e\n", worst_g, worst_solve);
  CHECK(worst_g < 1e-12);
  CHECK(worst_solve < 1e-11);
}

TEST_CASE("diagonal AF-ADI: T Lambda T^-1 = G^-1 A and T T^-1 = I", "[solver][diagonal]") {
  std::mt19937 rng(42);
  double worst_a = 0.0, worst_i = 0.0, worst_left = 0.0;
  for (double mach : {0.01, 0.2, 1.5})
    for (double ratio : {0.0, 1e-3, 0.1, 1.0, 10.0, 1e3})
      for (int k = 0; k < 50; ++k) {
        const Case s = random_case(rng, mach, ratio);
        const Mat5 g =
            (s.c_tau * weiss_smith_matrix(s.gas, s.q, s.ur) + s.c_t * dw_dq(s.gas, s.q)) /
            (s.c_tau + s.c_t);
        const double area = s.S.norm();
        const Vec3 n = s.S / area;
        const Mat5 a = inviscid_flux_jacobian(s.gas, s.q, s.S, s.vgn) / area;  // per unit area
        const Mat5 ga = g.partialPivLu().solve(a);
        const double b =
            dual_time_ur_ratio(s.gas, s.q, weiss_smith_theta(s.gas, s.q, s.ur), s.c_tau, s.c_t);
        const PreconditionedCharacteristics ch(s.gas, s.q, n, velocity(s.q).dot(n) - s.vgn / area,
                                               b);
        const Mat65 tinv = to_characteristic_matrix(ch);
        const Mat56 t = from_characteristic_matrix(ch);
        Eigen::Matrix<double, 6, 6> lambda = Eigen::Matrix<double, 6, 6>::Zero();
        for (int v = 0; v < 6; ++v) lambda(v, v) = ch.eigenvalue(v);
        const Mat5 tlt = t * lambda * tinv;
        // Scale: the largest eigenvalue times the identity (the entries of G^-1 A mix units).
        worst_a = std::max(
            worst_a, (tlt - ga).cwiseAbs().maxCoeff() / std::max(ga.cwiseAbs().maxCoeff(), 1e-300));
        worst_i = std::max(worst_i, (t * tinv - Mat5::Identity()).cwiseAbs().maxCoeff());
        // Left eigenvectors: T^-1 (G^-1 A) = Lambda T^-1 on the rows.
        worst_left =
            std::max(worst_left, (tinv * ga - lambda * tinv).cwiseAbs().maxCoeff() /
                                     std::max((lambda * tinv).cwiseAbs().maxCoeff(), 1e-300));
        // The eigenvalues are those of WeissSmithEigensystem at Ur'.
        const WeissSmithEigensystem es(s.gas, s.q, n, velocity(s.q).dot(n) - s.vgn / area,
                                       std::sqrt(b) * sound_speed(s.gas, s.q[kT]));
        REQUIRE(ch.plus() == Approx(es.plus()).epsilon(1e-12).margin(1e-12));
        REQUIRE(ch.minus() == Approx(es.minus()).epsilon(1e-12).margin(1e-12));
      }
  std::printf("T Lambda T^-1 vs G^-1 A: %.2e, T T^-1 - I: %.2e, left: %.2e\n", worst_a, worst_i,
              worst_left);
  CHECK(worst_a < 1e-12);
  CHECK(worst_i < 1e-12);
  CHECK(worst_left < 1e-12);
}

TEST_CASE("diagonal AF-ADI: Gamma_d^-1 G is a rank-one update along the acoustic waves",
          "[solver][diagonal]") {
  // Gamma_d^-1 G x = x + (b_d/b_G - 1) x_p (1, 0, 0, 0, phi), the closed form of the time term
  // C = T^-1 Gamma_d^-1 N T of solve_diagonal (solver/af_adi.cpp).
  std::mt19937 rng(44);
  double worst = 0.0;
  for (double mach : {0.01, 0.2, 1.5})
    for (int k = 0; k < 100; ++k) {
      const GasModel gas = gas_at(mach);
      const Vec5 q = random_state(rng, gas);
      std::uniform_real_distribution<double> d(0.0, 1.0);
      const double bd = std::pow(10.0, -4.0 * d(rng)), bg = std::pow(10.0, -4.0 * d(rng));
      const double c = sound_speed(gas, q[kT]);
      const Mat5 gd = weiss_smith_matrix(gas, q, std::sqrt(bd) * c);
      const Mat5 gg = weiss_smith_matrix(gas, q, std::sqrt(bg) * c);
      const Vec5 x = Vec5::Random();
      const Vec5 ref = gd.partialPivLu().solve(gg * x);
      const double phi = (gas.gamma - 1.0) * q[kT] / (density(gas, q) * c * c);
      Vec5 y = x;
      y[kP] += (bd / bg - 1.0) * x[kP];
      y[kT] += (bd / bg - 1.0) * x[kP] * phi;
      // Compare in the scale of each component of x (the p entries span 1/b).
      worst = std::max(worst, rel_err(y, ref, x.cwiseAbs().maxCoeff()));
      // and G x by weiss_smith_apply_ratio.
      worst = std::max(worst, rel_err(weiss_smith_apply_ratio(gas, q, bg, x), Vec5(gg * x)));
    }
  std::printf("Gamma_d^-1 G rank-one form, G x: %.2e\n", worst);
  CHECK(worst < 1e-10);
}

TEST_CASE("diagonal AF-ADI: upwind split eigenvalues", "[solver][diagonal]") {
  std::mt19937 rng(43);
  for (int k = 0; k < 200; ++k) {
    const Case s = random_case(rng, 0.05, 1.0);
    const double area = s.S.norm();
    const Vec3 n = s.S / area;
    const double b =
        dual_time_ur_ratio(s.gas, s.q, weiss_smith_theta(s.gas, s.q, s.ur), s.c_tau, s.c_t);
    const PreconditionedCharacteristics ch(s.gas, s.q, n, velocity(s.q).dot(n) - s.vgn / area, b);
    for (double eps : {0.0, 0.05}) {
      const SplitEigenvalues ev = split_eigenvalues(ch, area, eps, eps);
      const double l[3] = {ch.convective(), ch.plus(), ch.minus()};
      for (int f = 0; f < 3; ++f) {
        CHECK(ev.plus[f] >= 0.0);
        CHECK(ev.minus[f] <= 0.0);
        CHECK(ev.plus[f] + ev.minus[f] == Approx(area * l[f]).margin(1e-12 * area));
        // |lambda| with the fix is at least |lambda|.
        CHECK(ev.plus[f] - ev.minus[f] >= area * std::abs(l[f]) * (1.0 - 1e-14));
      }
    }
  }
}

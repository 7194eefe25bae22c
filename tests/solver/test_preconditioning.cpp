// Weiss-Smith preconditioner and the analytic eigen-system of Gamma^{-1} A.
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <random>

#include "solver/flux_jacobian.hpp"
#include "solver/inviscid_flux.hpp"
#include "solver/weiss_smith.hpp"
#include "tests/solver/random_states.hpp"

using namespace flapwing::solver;
using flapwing::solver::test::gas_at;
using flapwing::solver::test::random_state;
using flapwing::solver::test::random_vector;
using flapwing::solver::test::rel_err;

namespace {

std::array<double, 5> sorted_real_eigenvalues(const Mat5& m, double* max_imag) {
  Eigen::EigenSolver<Mat5> es(m, false);
  std::array<double, 5> ev;
  double im = 0;
  for (int i = 0; i < 5; ++i) {
    ev[i] = es.eigenvalues()[i].real();
    im = std::max(im, std::abs(es.eigenvalues()[i].imag()));
  }
  std::sort(ev.begin(), ev.end());
  if (max_imag) *max_imag = im;
  return ev;
}

struct Sample {
  GasModel gas;
  Vec5 q;
  Vec3 S;
  double vgn;
  double ur;
};

Sample sample(std::mt19937& rng, double mach) {
  Sample s{gas_at(mach), {}, {}, 0, 0};
  s.q = random_state(rng, s.gas);
  s.S = random_vector(rng, 2.0);
  s.vgn = random_vector(rng, 0.5).dot(s.S);
  const double c = sound_speed(s.gas, s.q[kT]);
  std::uniform_real_distribution<double> d(0.0, 1.0);
  s.ur = std::min(c, velocity(s.q).norm() * (0.2 + d(rng)) + 1e-2);
  return s;
}

}  // namespace

TEST_CASE("Weiss-Smith Gamma reduces to dW/dQ when Ur = c", "[solver][weiss-smith]") {
  std::mt19937 rng(11);
  double worst = 0;
  for (double mach : {0.01, 0.3, 1.5}) {
    const GasModel gas = gas_at(mach);
    for (int k = 0; k < 50; ++k) {
      const Vec5 q = random_state(rng, gas);
      const double c = sound_speed(gas, q[kT]);
      worst = std::max(worst, rel_err(weiss_smith_matrix(gas, q, c), dw_dq(gas, q)));
      // Ur above c is capped at c
      worst = std::max(worst, rel_err(weiss_smith_matrix(gas, q, 3.0 * c), dw_dq(gas, q)));
      // Theta = rho_p exactly at Ur = c
      CHECK(weiss_smith_theta(gas, q, c) == Approx(density(gas, q) / q[kP]).epsilon(1e-13));
    }
  }
  std::printf("[weiss-smith] |Gamma(Ur=c) - dW/dQ| max rel %.2e\n", worst);
  CHECK(worst < 1e-13);
}

TEST_CASE("Weiss-Smith apply equals the matrix product", "[solver][weiss-smith]") {
  std::mt19937 rng(12);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    const Sample s = sample(rng, 0.05);
    Vec5 x;
    for (int i = 0; i < 5; ++i) x[i] = random_vector(rng)[0];
    const Vec5 ref = weiss_smith_matrix(s.gas, s.q, s.ur) * x;
    worst = std::max(worst, rel_err(weiss_smith_apply(s.gas, s.q, s.ur, x), ref));
    worst = std::max(worst, rel_err(WeissSmith(s.gas, s.q, s.ur).apply(x), ref));
  }
  CHECK(worst < 1e-12);
}

TEST_CASE("Weiss-Smith solve inverts Gamma", "[solver][weiss-smith]") {
  std::mt19937 rng(16);
  double worst = 0;
  for (double mach : {0.001, 0.05, 0.8}) {
    for (int k = 0; k < 50; ++k) {
      const Sample s = sample(rng, mach);
      Vec5 x;
      for (int i = 0; i < 5; ++i) x[i] = random_vector(rng)[0];
      const Vec5 y = weiss_smith_solve(s.gas, s.q, s.ur, x);
      // backward error |Gamma y - x| / (|Gamma| |y|) (Gamma is ill-conditioned at low Mach)
      const Mat5 g = weiss_smith_matrix(s.gas, s.q, s.ur);
      const double norm_g = g.cwiseAbs().rowwise().sum().maxCoeff();
      worst =
          std::max(worst, (g * y - x).cwiseAbs().maxCoeff() / (norm_g * y.cwiseAbs().maxCoeff()));
    }
  }
  std::printf("[weiss-smith] Gamma^-1: backward error max %.2e\n", worst);
  CHECK(worst < 1e-14);
}

TEST_CASE("reference velocity", "[solver][weiss-smith]") {
  CHECK(reference_velocity(0.3, 10.0, 1e-3, 1e-4, 1e-2) == 0.3);
  CHECK(reference_velocity(1e-5, 10.0, 1e-3, 1e-4, 1e-2) == Approx(1e-2));  // viscous limit
  CHECK(reference_velocity(1e-5, 10.0, 1e-3, 1e-6, 1e-2) == Approx(1e-3));  // eps U_inf
  CHECK(reference_velocity(50.0, 10.0, 1e-3, 1e-4, 1e-2) == 10.0);          // capped by c
  const GasModel gas = gas_at(0.1);
  const Vec5 q = free_stream(gas, Vec3(1, 0, 0));
  CHECK(face_reference_velocity(gas, q, 0.2, 1e-3, false) == Approx(10.0));
  CHECK(face_reference_velocity(gas, q, 3.0, 1e-3, true) == Approx(3.0));  // relative speed
  CHECK(face_reference_velocity(gas, q, 0.2, 1e-3, true) == Approx(1.0));
}

TEST_CASE("eigenvalues of Gamma^-1 A are the Weiss-Smith preconditioned ones",
          "[solver][weiss-smith]") {
  std::mt19937 rng(13);
  double worst = 0, worst_c = 0, worst_imag = 0;
  for (double mach : {0.01, 0.1, 0.6}) {
    for (int k = 0; k < 60; ++k) {
      const Sample s = sample(rng, mach);
      const Mat5 a = inviscid_flux_jacobian(s.gas, s.q, s.S, s.vgn);
      const double area = s.S.norm();
      const Vec3 n = s.S / area;
      const double U = velocity(s.q).dot(n) - s.vgn / area;
      const double c2 = sound_speed_squared(s.gas, s.q[kT]);
      // WS95: alpha = (1 - beta Ur^2)/2, beta = 1/c^2, u' = U(1-alpha), c' = sqrt(a^2U^2 + Ur^2)
      const double alpha = 0.5 * (1.0 - s.ur * s.ur / c2);
      const double up = U * (1.0 - alpha);
      const double cp = std::sqrt(alpha * alpha * U * U + s.ur * s.ur);
      std::array<double, 5> expect = {U, U, U, up + cp, up - cp};
      for (double& e : expect) e *= area;
      std::sort(expect.begin(), expect.end());
      double imag = 0;
      const Mat5 b = weiss_smith_matrix(s.gas, s.q, s.ur).partialPivLu().solve(a);
      const auto ev = sorted_real_eigenvalues(b, &imag);
      const double scale = area * (std::abs(up) + cp);
      worst_imag = std::max(worst_imag, imag / scale);
      for (int i = 0; i < 5; ++i) worst = std::max(worst, std::abs(ev[i] - expect[i]) / scale);
      // the class reports the same numbers
      const WeissSmithEigensystem es(s.gas, s.q, n, U, s.ur);
      CHECK(es.plus() == Approx(up + cp).epsilon(1e-12));
      CHECK(es.minus() == Approx(up - cp).epsilon(1e-12).margin(1e-12 * cp));
      // Ur = c: u_n, u_n, u_n, u_n + c, u_n - c
      const double c = std::sqrt(c2);
      const Mat5 b0 = dw_dq(s.gas, s.q).partialPivLu().solve(a);
      const auto ev0 = sorted_real_eigenvalues(b0, nullptr);
      std::array<double, 5> e0 = {U, U, U, U + c, U - c};
      for (double& e : e0) e *= area;
      std::sort(e0.begin(), e0.end());
      for (int i = 0; i < 5; ++i)
        worst_c = std::max(worst_c, std::abs(ev0[i] - e0[i]) / (area * (std::abs(U) + c)));
    }
  }
  std::printf("[weiss-smith] eigenvalues vs EigenSolver: max rel %.2e (Ur=c: %.2e), imag %.2e\n",
              worst, worst_c, worst_imag);
  // the triple eigenvalue U is defective-sensitive in EigenSolver only at round-off level
  CHECK(worst < 1e-7);
  CHECK(worst_c < 1e-7);
  CHECK(worst_imag < 1e-7);
}

TEST_CASE("analytic eigen-system reproduces Gamma^-1 A and |Gamma^-1 A|", "[solver][weiss-smith]") {
  std::mt19937 rng(14);
  double worst = 0, worst_abs = 0, worst_r = 0;
  for (double mach : {0.01, 0.2, 0.9}) {
    for (int k = 0; k < 60; ++k) {
      const Sample s = sample(rng, mach);
      const double area = s.S.norm();
      const Vec3 n = s.S / area;
      const double U = velocity(s.q).dot(n) - s.vgn / area;
      const WeissSmithEigensystem es(s.gas, s.q, n, U, s.ur);
      const Mat5 gamma = weiss_smith_matrix(s.gas, s.q, s.ur);
      const Mat5 b = gamma.partialPivLu().solve(inviscid_flux_jacobian(s.gas, s.q, s.S, s.vgn));
      Mat5 b_es, abs_es;
      for (int j = 0; j < 5; ++j) {
        b_es.col(j) = area * es.apply(Vec5::Unit(j), es.convective(), es.plus(), es.minus());
        abs_es.col(j) = area * es.apply_abs(Vec5::Unit(j), 0.0, 0.0);
      }
      worst = std::max(worst, rel_err(b_es, b));
      // |B|^2 = B^2
      worst_abs = std::max(worst_abs, rel_err(abs_es * abs_es, b * b));
      // acoustic right eigenvectors
      for (int sign : {+1, -1}) {
        const Vec5 r = es.acoustic_eigenvector(sign);
        const double l = area * (sign > 0 ? es.plus() : es.minus());
        worst_r = std::max(worst_r, rel_err(b * r, l * r, std::abs(l) * r.cwiseAbs().maxCoeff()));
      }
    }
  }
  std::printf("[weiss-smith] eigen-system: B %.2e, |B|^2 %.2e, eigenvectors %.2e\n", worst,
              worst_abs, worst_r);
  CHECK(worst < 1e-11);
  CHECK(worst_abs < 1e-10);
  CHECK(worst_r < 1e-10);
}

TEST_CASE("split Jacobians: A+ >= 0, A- <= 0, A+ + A- = A", "[solver][jacobian]") {
  std::mt19937 rng(15);
  double worst_sum = 0, min_plus = 1e300, max_minus = -1e300, worst_abs = 0;
  for (double mach : {0.01, 0.3, 1.4}) {
    for (int k = 0; k < 60; ++k) {
      const Sample s = sample(rng, mach);
      for (double fix : {0.0, 0.1}) {
        const SplitJacobians j = split_flux_jacobians(s.gas, s.q, s.S, s.vgn, s.ur, fix, fix);
        const Mat5 a = inviscid_flux_jacobian(s.gas, s.q, s.S, s.vgn);
        worst_sum = std::max(worst_sum, rel_err(Mat5(j.plus + j.minus), a));
        const auto lu = weiss_smith_matrix(s.gas, s.q, s.ur).partialPivLu();
        const double scale = preconditioned_spectral_radius(s.gas, s.q, s.S, s.vgn, s.ur);
        const auto ep = sorted_real_eigenvalues(lu.solve(j.plus), nullptr);
        const auto em = sorted_real_eigenvalues(lu.solve(j.minus), nullptr);
        min_plus = std::min(min_plus, ep.front() / scale);
        max_minus = std::max(max_minus, em.back() / scale);
        if (fix == 0.0) {
          // eigenvalues of Gamma^-1 (A+ - A-) = |eigenvalues of Gamma^-1 A|
          const auto ed = sorted_real_eigenvalues(lu.solve(Mat5(j.plus - j.minus)), nullptr);
          auto eb = sorted_real_eigenvalues(lu.solve(a), nullptr);
          for (double& e : eb) e = std::abs(e);
          std::sort(eb.begin(), eb.end());
          for (int i = 0; i < 5; ++i)
            worst_abs = std::max(worst_abs, std::abs(ed[i] - eb[i]) / scale);
        }
      }
    }
  }
  std::printf(
      "[jacobian] A+ + A- vs A %.2e; min eig(G^-1 A+) %.2e, max eig(G^-1 A-) %.2e, "
      "|eig| %.2e\n",
      worst_sum, min_plus, max_minus, worst_abs);
  CHECK(worst_sum < 1e-13);
  CHECK(min_plus > -1e-7);
  CHECK(max_minus < 1e-7);
  CHECK(worst_abs < 1e-7);
}

TEST_CASE("preconditioning removes the low-Mach stiffness of the wave speeds",
          "[solver][weiss-smith]") {
  // condition number max|lambda| / |U| of Gamma^-1 A along the flow: O(1) with Ur = |u|,
  // O(1/M) without preconditioning
  for (double mach : {1e-1, 1e-2, 1e-3}) {
    const GasModel gas = gas_at(mach);
    const Vec5 q = free_stream(gas, Vec3(1, 0, 0));
    const double c = sound_speed(gas, 1.0);
    const WeissSmithEigensystem pre(gas, q, Vec3(1, 0, 0), 1.0, reference_velocity(1.0, c, 1e-3));
    const WeissSmithEigensystem std_roe(gas, q, Vec3(1, 0, 0), 1.0, c);
    const double kp = pre.spectral_radius() / 1.0, ks = std_roe.spectral_radius() / 1.0;
    std::printf("[weiss-smith] M %.0e: max eigenvalue / U: preconditioned %.3f, standard %.1f\n",
                mach, kp, ks);
    CHECK(kp < 2.0);  // u' + c' = (1+b)/2 + sqrt(((1-b)/2)^2 + 1), b = M^2 -> 1.618 as M -> 0
    CHECK(ks == Approx(1.0 + 1.0 / mach).epsilon(1e-12));
  }
}

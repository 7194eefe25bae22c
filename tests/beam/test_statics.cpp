// Static verification: large-rotation benchmarks with published or closed-form answers.
#include <catch2/catch.hpp>
#include <cmath>

#include "beam/statics.hpp"

using namespace flapwing::beam;

namespace {
Section square_section() {  // Bathe & Bolourchi (1979): 1 x 1, E = 1e7, nu = 0, GJ = EI
  Section s;
  s.E = 1e7;
  s.set_poisson(0.0);
  s.A = 1.0;
  s.Iy = s.Iz = 1.0 / 12.0;
  s.J = 1.0 / 6.0;  // GJ = 8.333e5 as in the benchmark
  return s;
}

Structure straight_cantilever(const Section& s, double L, int n) {
  Structure st;
  for (int i = 0; i <= n; ++i) st.add_node(Vec3(L * i / n, 0.0, 0.0));
  for (int i = 0; i < n; ++i) st.add_element(i, i + 1, s, Vec3(0.0, 1.0, 0.0));
  st.fix_all(0);
  return st;
}
}  // namespace

TEST_CASE("end moment 2 pi EI / L rolls a cantilever into a full circle", "[beam][verification]") {
  // Reference: Euler elastica under pure moment, tip at ((EI/M) sin(ML/EI), (EI/M)(1 - cos)),
  // i.e. back at the root for M = 2 pi EI / L (beam_benchmarks.md item 2). 20 elements.
  const Section s = square_section();
  const double L = 10.0, EI = s.E * s.Iz;
  const int n = 20;
  const Structure st = straight_cantilever(s, L, n);
  BeamState state = st.initial_state();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  f[kNodeDofs * n + 5] = 2.0 * M_PI * EI / L;  // moment about z at the tip
  const StaticResult r = solve_static(st, state, f, 10);
  REQUIRE(r.converged);
  const double closure = (state.x[n] - state.x[0]).norm();
  INFO("tip distance from root / L = " << closure / L);
  CHECK(closure / L < 1e-4);
  // Half load: tip at (EI/M) (sin pi, 1 - cos pi) = (0, 2 EI/M) = (0, 2 L/pi).
  BeamState half = st.initial_state();
  REQUIRE(solve_static(st, half, 0.5 * f, 5).converged);
  INFO("half-load tip " << half.x[n].transpose());
  CHECK(std::abs(half.x[n].x()) / L < 1e-4);
  CHECK(std::abs(half.x[n].y() - 2.0 * L / M_PI) / L < 1e-4);
  // The tip rotation is 2 pi: the tip frame is back to the identity.
  CHECK((state.R[n] - Mat3::Identity()).norm() < 1e-4);
}

TEST_CASE("Newton on the consistent tangent converges quadratically", "[beam][verification]") {
  const Section s = square_section();
  const Structure st = straight_cantilever(s, 10.0, 10);
  BeamState state = st.initial_state();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  f[kNodeDofs * 10 + 1] = 2e4;  // transverse tip load (large deflection)
  f[kNodeDofs * 10 + 3] = 5e4;  // and a torque
  NewtonOptions opt;
  opt.tolerance = 2e-12;
  const StaticResult r = solve_static(st, state, f, 4, opt);
  for (const auto& step : r.steps)
    for (double x : step.residuals) UNSCOPED_INFO("lambda " << step.lambda << " residual " << x);
  REQUIRE(r.converged);
  const auto& res = r.steps.back().residuals;
  for (double x : res) UNSCOPED_INFO("residual " << x);
  // Quadratic: once in the asymptotic range the number of correct digits (nearly) doubles,
  // log r_{k+1} / log r_k >= 1.6; a tangent with relative error e would give r_{k+1} ~ e r_k.
  int checked = 0;
  for (size_t k = 1; k + 1 < res.size(); ++k) {
    INFO("residuals " << res[k] << " -> " << res[k + 1]);
    if (res[k] < 1e-2 && res[k + 1] > 1e-11) {
      CHECK(std::log(res[k + 1]) / std::log(res[k]) > 1.6);
      ++checked;
    }
  }
  CHECK(checked >= 1);
}

TEST_CASE("Bathe-Bolourchi 45-degree bend under an out-of-plane tip load", "[beam][verification]") {
  // Bathe & Bolourchi (1979); reference tip positions of Simo & Vu-Quoc (1986):
  // P = 300: (22.33, 58.84, 40.08); P = 600: (15.79, 47.23, 53.37). 8 elements.
  const Section s = square_section();
  const double R = 100.0;
  const int n = 8;
  Structure st;
  for (int i = 0; i <= n; ++i) {
    const double phi = M_PI / 4.0 * i / n;
    st.add_node(Vec3(R - R * std::cos(phi), R * std::sin(phi), 0.0));
  }
  for (int i = 0; i < n; ++i) st.add_element(i, i + 1, s, Vec3(0.0, 0.0, 1.0));
  st.fix_all(0);
  BeamState state = st.initial_state();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  f[kNodeDofs * n + 2] = 300.0;
  REQUIRE(solve_static(st, state, f, 3).converged);
  const Vec3 ref300(22.33, 58.84, 40.08);
  INFO("P = 300 tip " << state.x[n].transpose());
  for (int d = 0; d < 3; ++d)
    CHECK(std::abs(state.x[n][d] - ref300[d]) / std::abs(ref300[d]) < 5e-3);
  // Continue to P = 600 in two more steps (the benchmark's 300 + 150 + 150).
  f[kNodeDofs * n + 2] = 600.0;
  Eigen::VectorXd f450 = f * 0.75;
  REQUIRE(solve_static(st, state, f450, 1).converged);
  REQUIRE(solve_static(st, state, f, 1).converged);
  const Vec3 ref600(15.79, 47.23, 53.37);
  INFO("P = 600 tip " << state.x[n].transpose());
  for (int d = 0; d < 3; ++d)
    CHECK(std::abs(state.x[n][d] - ref600[d]) / std::abs(ref600[d]) < 5e-3);
}

TEST_CASE("displacement control passes the limit point of a deep arch", "[beam][verification]") {
  // DaDeppo & Schmidt (1975) clamped-hinged deep circular arch, R = 100, opening 215 degrees,
  // apex point load, EI = 1e6, EA = 1e8 (planar): limit load P_cr R^2 / EI = 8.97
  // (Simo & Vu-Quoc 1986 obtain 9.058). 40 elements, apex deflection controlled in steps of
  // 0.5; tolerance 1 % on the peak, and the load must drop after it (limit point passed).
  Section s;
  s.E = 1e8;
  s.set_poisson(0.3);
  s.A = 1.0;
  s.Iy = s.Iz = 0.01;
  s.J = 0.02;
  const double R = 100.0, half = 107.5 * M_PI / 180.0;
  const int n = 40, apex = n / 2;
  Structure st;
  for (int i = 0; i <= n; ++i) {
    const double p = -half + 2.0 * half * i / n;
    st.add_node(Vec3(R * std::sin(p), R * std::cos(p), 0.0));
  }
  for (int i = 0; i < n; ++i) st.add_element(i, i + 1, s, Vec3(0.0, 0.0, 1.0));
  for (int i = 0; i <= n; ++i)
    for (int d : {2, 3, 4, 6}) st.fix(i, d);  // in-plane problem
  st.fix_all(0);                              // clamped
  st.fix(n, 0);                               // hinged
  st.fix(n, 1);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  f[kNodeDofs * apex + 1] = -1.0;
  BeamState state = st.initial_state();
  const StaticResult r =
      solve_displacement_control(st, state, f, kNodeDofs * apex + 1, -119.0, 238);
  REQUIRE(r.converged);
  double peak = 0.0;
  size_t at = 0;
  for (size_t k = 0; k < r.steps.size(); ++k)
    if (r.steps[k].lambda > peak) {
      peak = r.steps[k].lambda;
      at = k;
    }
  const double pcr = peak * R * R / (s.E * s.Iz);
  INFO("P_cr R^2/EI = " << pcr << " at step " << at << ", final "
                        << r.steps.back().lambda * R * R / 1e6);
  CHECK(std::abs(pcr - 8.97) / 8.97 < 0.01);
  CHECK(r.steps.back().lambda < 0.95 * peak);
}

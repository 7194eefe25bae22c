// Lid-driven square cavity (2D slab, isothermal walls, lid u = 1 at y = 1, M = 0.05) against
// Ghia, Ghia & Shin (1982), "High-Re solutions for incompressible flow using the Navier-Stokes
// equations and a multigrid method", J. Comput. Phys. 48:387-411, Tables I and II (copied from
// /work/shared/reference/ghia1982_cavity.csv): u(x = 0.5, y) and v(x, y = 0.5) at their tabulated
// points, the solution interpolated linearly between cell centres (and the wall values), within
// 0.02 of the lid speed. A wrong viscous scaling (mu off by 10 %), a lid boundary at the wrong
// velocity or a first-order scheme on these grids miss this by several hundredths.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "solver/residual.hpp"
#include "solver/roe.hpp"
#include "tests/solver_flow/fixture.hpp"
#include "tests/solver_flow/slab_grid.hpp"
#include "tests/test_params.hpp"

using namespace flapwing;

namespace {

// Ghia et al. (1982) Table I (u on the vertical centreline) and Table II (v on the horizontal
// centreline); columns: coordinate, Re = 100, Re = 1000.
constexpr double kGhiaU[][3] = {
    {1.0000, 1.00000, 1.00000},   {0.9766, 0.84123, 0.65928},   {0.9688, 0.78871, 0.57492},
    {0.9609, 0.73722, 0.51117},   {0.9531, 0.68717, 0.46604},   {0.8516, 0.23151, 0.33304},
    {0.7344, 0.00332, 0.18719},   {0.6172, -0.13641, 0.05702},  {0.5000, -0.20581, -0.06080},
    {0.4531, -0.21090, -0.10648}, {0.2813, -0.15662, -0.27805}, {0.1719, -0.10150, -0.38289},
    {0.1016, -0.06434, -0.29730}, {0.0703, -0.04775, -0.22220}, {0.0625, -0.04192, -0.20196},
    {0.0547, -0.03717, -0.18109}, {0.0000, 0.00000, 0.00000}};
constexpr double kGhiaV[][3] = {
    {1.0000, 0.00000, 0.00000},   {0.9688, -0.05906, -0.21388}, {0.9609, -0.07391, -0.27669},
    {0.9531, -0.08864, -0.33714}, {0.9453, -0.10313, -0.39188}, {0.9063, -0.16914, -0.51550},
    {0.8594, -0.22445, -0.42665}, {0.8047, -0.24533, -0.31966}, {0.5000, 0.05454, 0.02526},
    {0.2344, 0.17527, 0.32235},   {0.2266, 0.17507, 0.33075},   {0.1563, 0.16077, 0.37095},
    {0.0938, 0.12317, 0.32627},   {0.0781, 0.10890, 0.30353},   {0.0703, 0.10091, 0.29012},
    {0.0625, 0.09233, 0.27485},   {0.0000, 0.00000, 0.00000}};

// Diagnostic switches (--param, tests/test_params.hpp; none set = the CI cases): CAV_MAXIT /
// CAV_DROP override the iteration limit and the target drop, CAV_CFL the CFL, CAV_LIMITER = none /
// vanalbada / minmod, CAV_FIRST = 1 first order, CAV_FIX / CAV_FIXC the acoustic / convective
// entropy fix, CAV_EPS ur_epsilon, CAV_IMPERMEABLE = 0 the wall mass flux of the ghost states (the
// leak: a residual floor of 1.150e-4 at Re 100), CAV_ADIABATIC = 1 adiabatic walls (no steady
// state: the lid heats the fluid), CAV_ANDERSON = m Anderson depth, CAV_LOCATE = 1 prints every 50
// iterations the mean pressure, the mass, the walls' mass outflow and per equation the rms, the sum
// and the largest |R/V| cells.

void apply_diagnostic_switches(solver::FlowConfig& cfg) {
  cfg.cfl = flapwing::test::param_or("CAV_CFL", cfg.cfl);
  if (const char* l = flapwing::test::param("CAV_LIMITER")) {
    const std::string s(l);
    cfg.muscl.limiter = s == "vanalbada" ? solver::Limiter::VanAlbada
                        : s == "minmod"  ? solver::Limiter::Minmod
                                         : solver::Limiter::None;
  }
  if (flapwing::test::param_or("CAV_FIRST", 0.0) > 0.0) cfg.second_order = false;
  cfg.roe.entropy_fix = flapwing::test::param_or("CAV_FIX", cfg.roe.entropy_fix);
  cfg.roe.entropy_fix_convective =
      flapwing::test::param_or("CAV_FIXC", cfg.roe.entropy_fix_convective);
  cfg.ur_epsilon = flapwing::test::param_or("CAV_EPS", cfg.ur_epsilon);
  if (const char* w = flapwing::test::param("CAV_IMPERMEABLE"))
    cfg.impermeable_walls = std::atoi(w) != 0;
  cfg.anderson_depth = int(flapwing::test::param_or("CAV_ANDERSON", cfg.anderson_depth));
}

// Net mass flux out of the domain through the four walls (i min, i max, j min, j max): the Roe
// flux of the residual (MUSCL states from the ghost layers of the last residual evaluation) at
// every wall face, outward positive.
std::array<double, 4> wall_mass_outflow(const test::FlowFixture& fx) {
  const auto& m = fx.metrics[0];
  const auto& cfg = fx.flow->config();
  const auto q = fx.flow->blocks()[0].q.view();
  const solver::PreconditionedRoe roe(cfg.gas, cfg.roe);
  const mesh::Ijk n = m.cells;
  std::array<double, 4> out{0, 0, 0, 0};
  for (int d = 0; d < 2; ++d)
    for (int side = 0; side < 2; ++side)
      for (int t = 0; t < n[1 - d]; ++t) {
        const int f = side ? n[d] : 0;  // face index along d
        const int i = d == 0 ? f : t, j = d == 0 ? t : f;
        const long s = q.stride(d), cr = q.cell(i, j, 0), cl = cr - s;
        using CMap5 = Eigen::Map<const solver::Vec5>;
        const CMap5 q0(q.data + 5 * cl), q1(q.data + 5 * cr);
        const auto lr = solver::muscl(CMap5(q.data + 5 * (cl - s)), q0, q1,
                                      CMap5(q.data + 5 * (cr + s)), cfg.muscl);
        const Eigen::Map<const solver::Vec3> S(m.face(d, i, j, 0));
        const double vol = 0.5 * (m.volume.raw()[cl] + m.volume.raw()[cr]);
        const double floor = solver::dissipation_ur_floor(cfg, 0.5 * (q0 + q1), S.norm(), vol,
                                                          q1[solver::kP] - q0[solver::kP]);
        const double fm = roe.flux(lr.first, lr.second, S, 0.0, floor)[solver::kRho];
        out[2 * d + side] += side ? fm : -fm;
      }
  return out;
}

// Per equation: rms of R/V and the three largest |R/V| cells (i, j).
void print_locate(const test::FlowFixture& fx, const solver::ResidualNorms& r) {
  const auto& m = fx.metrics[0];
  const auto& b = fx.flow->blocks()[0];
  const mesh::Ijk n = m.cells;
  double p_mean = 0.0, mass = 0.0;
  for (int j = 0; j < n[1]; ++j)
    for (int i = 0; i < n[0]; ++i) {
      p_mean += b.q(i, j, 0)[solver::kP] / (n[0] * n[1]);
      mass += m.volume(i, j, 0, 0) *
              solver::density(fx.flow->config().gas, Eigen::Map<const solver::Vec5>(b.q(i, j, 0)));
    }
  const auto w = wall_mass_outflow(fx);
  std::printf(
      "    mean p %.15e mass %.15e; wall mass outflow i0 %.3e i1 %.3e j0 %.3e j1 (lid) "
      "%.3e\n",
      p_mean, mass, w[0], w[1], w[2], w[3]);
  for (int e = 0; e < 5; ++e) {
    std::vector<std::pair<double, std::array<int, 2>>> v;
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        v.push_back({std::abs(b.res(i, j, 0)[e]) / m.volume(i, j, 0, 0), {i, j}});
    std::partial_sort(v.begin(), v.begin() + 3, v.end(),
                      [](const auto& a, const auto& c) { return a.first > c.first; });
    double sum = 0.0;
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) sum += b.res(i, j, 0)[e];
    std::printf("    eq %d rms %.3e sum R %.3e max", e, r.rms[e], sum);
    for (int t = 0; t < 3; ++t)
      std::printf(" %.3e (%d, %d)", v[t].first, v[t].second[0], v[t].second[1]);
    std::printf("\n");
  }
}

struct CavityResult {
  double max_err_u = 0, max_err_v = 0;
  int iterations = 0;
  double drop = 0, seconds = 0;
};

// n x n cells (n even), symmetric tanh clustering beta towards all four walls; the slab is one
// cell thick with depth = the mean cell width by default (see the depth-0.1 case below). Iterates
// until the residual is `drop` decades below its peak (the start from rest has a tiny first
// residual).
CavityResult run_cavity(double re, int n, double beta, int max_iter, double drop, double cfl,
                        int column, double depth = 0.0) {
  const auto zones = test::cavity_slab(n, beta, depth);
  auto cfg = test::basic_config(0.05, re, true);
  cfg.wall_temperature = {{"lid", 1.0}, {"wall", 1.0}};
  if (flapwing::test::param_or("CAV_ADIABATIC", 0.0) > 0.0) cfg.wall_temperature.clear();
  cfg.wall_velocity = {{"lid", solver::Vec3(1, 0, 0)}};
  cfg.muscl.limiter = solver::Limiter::None;
  cfg.cfl = cfl;
  cfg.impermeable_walls = true;  // a closed domain: no mass through the walls (see above)
  apply_diagnostic_switches(cfg);
  max_iter = int(flapwing::test::param_or("CAV_MAXIT", max_iter));
  drop = flapwing::test::param_or("CAV_DROP", drop);
  test::FlowFixture fx(zones, cfg);
  REQUIRE(fx.metrics.size() == 1);
  REQUIRE(fx.piece(0).cells == mesh::Ijk{n, n, 1});
  fx.flow->set_uniform_state(
      solver::primitive(cfg.gas.free_stream_pressure(), solver::Vec3::Zero(), 1.0));
  test::Stopwatch sw;
  CavityResult out;
  double peak = 0.0, last = 0.0;
  const bool verbose = flapwing::test::param("verbose") != nullptr;
  while (out.iterations < max_iter) {
    const auto r = fx.flow->solve(50, 99.0);
    out.iterations += r.iterations;
    peak = std::max({peak, r.first.total(), r.last.total()});
    last = r.last.total();
    if (verbose) std::printf("  it %d residual %.3e\n", out.iterations, last);
    if (flapwing::test::param("CAV_LOCATE")) print_locate(fx, r.last);
    if (std::log10(peak / last) >= drop) break;
  }
  out.seconds = sw.seconds();
  out.drop = std::log10(peak / last);
  // Centrelines: x = 0.5 and y = 0.5 are the faces between cells n/2 - 1 and n/2.
  const auto& m = fx.metrics[0];
  const auto& q = fx.flow->blocks()[0].q;
  std::vector<double> ys{0.0}, us{0.0}, xs{0.0}, vs{0.0};
  for (int j = 0; j < n; ++j) {
    ys.push_back(m.centre(n / 2, j, 0, 1));
    us.push_back(0.5 * (q(n / 2 - 1, j, 0, solver::kU) + q(n / 2, j, 0, solver::kU)));
  }
  for (int i = 0; i < n; ++i) {
    xs.push_back(m.centre(i, n / 2, 0, 0));
    vs.push_back(0.5 * (q(i, n / 2 - 1, 0, solver::kV) + q(i, n / 2, 0, solver::kV)));
  }
  ys.push_back(1.0);
  us.push_back(1.0);
  xs.push_back(1.0);
  vs.push_back(0.0);
  for (const auto& r : kGhiaU) {
    const double e = std::abs(test::interp(ys, us, r[0]) - r[column]);
    out.max_err_u = std::max(out.max_err_u, e);
  }
  for (const auto& r : kGhiaV) {
    const double e = std::abs(test::interp(xs, vs, r[0]) - r[column]);
    out.max_err_v = std::max(out.max_err_v, e);
  }
  std::printf(
      "cavity Re %g %dx%d beta %g: %d iterations, drop %.2f decades, %.1f s; max |u - "
      "Ghia| %.4f, max |v - Ghia| %.4f\n",
      re, n, n, beta, out.iterations, out.drop, out.seconds, out.max_err_u, out.max_err_v);
  return out;
}

}  // namespace

TEST_CASE("flow: lid-driven cavity at Re = 100 matches Ghia et al. (1982)", "[flow][cavity]") {
  // 32 x 32 uniform cells; converges 5 decades below the peak in 350 iterations (500 before
  // numerics.viscous_time_step_weight = 0.5), 9 decades in 600 (~1.4 s) and stops at round-off
  // 10.0 decades below it (the energy residual, H times that of the mass equation, whose
  // pressure dissipation sees the absolute pressure's round-off). Without impermeable walls it
  // stalled at 5.75 decades (a residual of 1.150e-4 from iteration 450 on: the isothermal
  // ghosts leak 3.5e-9 of mass). Measured max |u - Ghia| 0.0033,
  // max |v - Ghia| 0.0071 (the same with and without).
  const auto r = run_cavity(100.0, 32, 0.0, 2000, 9.0, 10.0, 1);
  CHECK(r.drop >= 9.0);
  CHECK(r.max_err_u < 0.02);
  CHECK(r.max_err_v < 0.02);
}

// 64 x 64 cells clustered to all walls (tanh, beta = 1.2). Measured: 3650 iterations to 5.05
// decades below the peak, 141 s on a shared core (viscous time-step weight 0.5; with the full
// viscous radius, w = 1: 6000 iterations, the limit, 4.49 decades); max |u - Ghia| 0.0045,
// max |v - Ghia| 0.0122. Impermeable walls: the same 3650 iterations (5.06
// decades) and Ghia errors; in 8000 iterations 9.67 decades (0.0026 per iteration, still
// falling) against a floor of 7.5e-5 at 6.53 decades with the ghost-state wall flux.
TEST_CASE("flow: lid-driven cavity at Re = 1000 matches Ghia et al. (1982)",
          "[.long][flow][cavity]") {
  const auto r = run_cavity(1000.0, 64, 1.2, 6000, 5.0, 10.0, 2);
  CHECK(r.drop >= 4.0);
  CHECK(r.max_err_u < 0.02);
  CHECK(r.max_err_v < 0.02);
}

// Regression case for the issue-4 report: the same Re = 100 case with slab depth 0.1 (cells
// 1/32 x 1/32 x 0.1) diverged at the 2nd iteration at CFL 10 with the solver of 21373b6-e64420a
// (residual 5.1 -> 2.4e3, then a non-physical state near the lid corner; also at CFL 2-3, with
// van Albada, first order, without implicit viscous terms and with ur_epsilon = 1; stable with
// depth 1/32 or 1 or unpreconditioned). Converges since 314f7dc (pressure-difference floor of
// Ur): 450 iterations to 5 decades (300 with the viscous time-step weight 0.5), same Ghia errors
// (0.0033, 0.0071). With impermeable walls 9.8 decades in 550 (5.67 in 2000 without).
TEST_CASE("flow: lid-driven cavity with slab depth 0.1", "[flow][cavity]") {
  const auto r = run_cavity(100.0, 32, 0.0, 2000, 5.0, 10.0, 1, 0.1);
  CHECK(r.drop >= 5.0);
  CHECK(r.max_err_u < 0.02);
  CHECK(r.max_err_v < 0.02);
}

// FlowConfig::impermeable_walls: the interior faces' mass fluxes cancel in the sum over the
// cells, so sum R_mass is the net mass flux through the walls. A closed 8 x 8 box with
// isothermal walls and a sliding lid, at a non-uniform state (T != T_w and normal velocity at
// the walls): the ghost-state fluxes leak mass; with the switch the sum is round-off.
TEST_CASE("flow: impermeable walls close the mass balance of a cavity", "[flow][cavity]") {
  const int n = 8;
  const auto zones = test::cavity_slab(n);
  auto cfg = test::basic_config(0.05, 100.0, true);
  cfg.wall_temperature = {{"lid", 1.0}, {"wall", 1.0}};
  cfg.wall_velocity = {{"lid", solver::Vec3(1, 0, 0)}};
  test::FlowFixture fx(zones, cfg);
  auto& q = fx.flow->blocks()[0].q;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      q(i, j, 0, solver::kP) = cfg.gas.free_stream_pressure() + 0.1 * std::cos(M_PI * x * y);
      q(i, j, 0, solver::kU) = 0.3 * std::sin(M_PI * x) * y;
      q(i, j, 0, solver::kV) = 0.2 * std::sin(2.0 * M_PI * x) * std::sin(M_PI * y);
      q(i, j, 0, solver::kW) = 0.0;
      q(i, j, 0, solver::kT) = 1.0 + 0.01 * std::sin(M_PI * x) * std::sin(M_PI * y) + 0.003 * y;
    }
  auto mass_sums = [&](bool impermeable) {
    fx.flow->config().impermeable_walls = impermeable;
    fx.flow->residual();
    const auto& res = fx.flow->blocks()[0].res;
    double sum = 0.0, abs_sum = 0.0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        sum += res(i, j, 0)[solver::kRho];
        abs_sum += std::abs(res(i, j, 0)[solver::kRho]);
      }
    return std::pair<double, double>{sum, abs_sum};
  };
  const auto leaky = mass_sums(false), closed = mass_sums(true);
  std::printf(
      "cavity mass balance: sum R_mass %.3e of sum |R_mass| %.3e (ghost fluxes), %.3e of "
      "%.3e (impermeable walls)\n",
      leaky.first, leaky.second, closed.first, closed.second);
  CHECK(std::abs(leaky.first) > 1e-8 * leaky.second);     // measured 1.0e-7
  CHECK(std::abs(closed.first) < 1e-14 * closed.second);  // measured 3e-17
}

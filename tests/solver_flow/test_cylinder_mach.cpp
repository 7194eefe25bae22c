// Mach independence of the preconditioned scheme: inviscid flow past a circular cylinder
// (radius 1, 2D slab, O-grid with a periodic seam, far field at 20 radii) at M = 0.1, 0.01 and
// 0.001. References: for an incompressible (M -> 0) limit the preconditioned solution and its
// convergence must not depend on M (Weiss & Smith, AIAA J. 33(11), 1995; Turkel, Ann. Rev. Fluid
// Mech. 31, 1999): surface C_p equal to 1e-3 between the three Mach numbers and iterations to
// the same residual drop within 20 %. Without preconditioning the Roe dissipation scales with c
// and both the convergence and C_p degrade as M -> 0 (measured and printed, not tested); the
// potential-flow value is C_p = 1 - 4 sin^2(theta).
//
// Two CI cases: ur_epsilon = 1 (Ur >= U_inf, the FlowConfig default) and the 1e-3 with
// the stagnation floor FlowConfig::ur_stagnation = 1 and a CFL ramp (below). With 1e-3 alone the
// AF-ADI diverges at CFL 10: at M = 0.1 the first update raises
// the residual 581 -> 2.75e4, non-physical at cell (1, 3, 1) in iteration 2; CFL 5 converges at
// M 0.1 / 0.01 (2446 / 1714 iterations to 8 decades; M 0.001: 7.62 decades in 3000); CFL 10
// needs eps >= 0.7. Measured with eps = 1, CFL 10: 625 / 618 / 618 iterations to 8 decades;
// max |Cp(0.01) - Cp(0.001)| 2.4e-4, max |Cp(0.1) - Cp(0.01)| 2.4e-2 (compressibility); ~9 s;
// eps = 1e-3 with the floor: 676 / 671 / 671, the same C_p differences; ~12 s. Knobs for
// reproductions: CYL_CFL, CYL_DROP, CYL_FIRST=1, CYL_STAG (ur_stagnation),
// CYL_NOPREC=1, CYL_EPS, CYL_EFIX, CYL_EFIXC, CYL_LIM, CYL_DEPTH, CYL_RAMP=<iterations> (CFL
// ramp from 1), CYL_DIAG=1 (diagonal operator), CYL_SWEEP=102 (FlowConfig::sweep_order j, i, k),
// CYL_ITER (iterations), CYL_HISTORY=n (residuals every n iterations), CYL_MODES=i0,i1,j0,n with
// CYL_MODES_CFL (eigenvalues of the linearised iteration map on cells i0..i1 x j0..j0+n-1 at the
// final state, tests/solver_flow/iteration_map.hpp), --param verbose (C_p table).
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>

#include "tests/solver_flow/fixture.hpp"
#include "tests/solver_flow/iteration_map.hpp"
#include "tests/solver_flow/slab_grid.hpp"
#include "tests/test_params.hpp"

using namespace flapwing;

namespace {

mesh::MultiBlock cylinder_ogrid(int ni, int nj, double r_far, double ratio) {
  mesh::Block blk;
  blk.id = 0;
  blk.zone = 0;
  blk.name = "cylinder";
  blk.cells = {ni, nj, 1};
  blk.xyz.resize(3 * blk.num_nodes());
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= ni; ++i) {
        const double r = 1.0 + (r_far - 1.0) * test::geometric(i, ni, ratio);
        const double t = 2.0 * M_PI * (j % nj) / nj;
        double* p = blk.node(i, j, k);
        p[0] = r * std::cos(t);
        p[1] = r * std::sin(t);
        p[2] = (flapwing::test::param("CYL_DEPTH") ? std::atof(flapwing::test::param("CYL_DEPTH"))
                                                   : 0.05) *
               k;
      }
  using mesh::BcKind;
  using mesh::Face;
  blk.patches.push_back({"wall", "wall", BcKind::Wall, Face::IMin, {{0, 0, 0}, {0, nj, 1}}});
  blk.patches.push_back(
      {"far", "farfield", BcKind::Farfield, Face::IMax, {{ni, 0, 0}, {ni, nj, 1}}});
  blk.patches.push_back({"s0", "symmetry", BcKind::Symmetry, Face::KMin, {{0, 0, 0}, {ni, nj, 0}}});
  blk.patches.push_back({"s1", "symmetry", BcKind::Symmetry, Face::KMax, {{0, 0, 1}, {ni, nj, 1}}});
  blk.interfaces.push_back({"periodic",
                            0,
                            Face::JMin,
                            {{0, 0, 0}, {ni, 0, 1}},
                            Face::JMax,
                            {{0, nj, 0}, {ni, nj, 1}},
                            {{1, 2, 3}}});
  mesh::MultiBlock mb;
  mb.blocks.push_back(blk);
  mesh::complete_interfaces(mb);
  return mb;
}

struct CylinderResult {
  std::vector<double> cp, theta;
  int iterations = 0;
  double drop = 0, seconds = 0, cp_err_potential = 0, cp_err_front = 0;
};

CylinderResult run_cylinder(double mach, bool precondition, int max_iter, double drop,
                            double cfl = 10.0, double ur_epsilon = 1e-3, double ur_stagnation = 0.0,
                            long ramp = 0) {
  const int ni = 32, nj = 64;
  const auto zones = cylinder_ogrid(ni, nj, 20.0, 1.12);
  auto cfg = test::basic_config(mach, 1e6, false);
  cfg.roe.precondition = precondition;
  cfg.muscl.limiter = solver::Limiter::None;
  cfg.ur_epsilon = ur_epsilon;
  cfg.ur_stagnation = ur_stagnation;
  if (ramp > 0) {
    cfg.cfl_start = 1.0;
    cfg.cfl_ramp = ramp;
  }
  if (flapwing::test::param("CYL_STAG"))
    cfg.ur_stagnation = std::atof(flapwing::test::param("CYL_STAG"));
  if (flapwing::test::param("CYL_FIRST")) cfg.second_order = false;
  if (flapwing::test::param("CYL_RAMP")) {
    cfg.cfl_start = 1.0;
    cfg.cfl_ramp = std::atol(flapwing::test::param("CYL_RAMP"));
  }
  if (flapwing::test::param("CYL_EPS"))
    cfg.ur_epsilon = std::atof(flapwing::test::param("CYL_EPS"));
  if (flapwing::test::param("CYL_NOPREC")) cfg.roe.precondition = false;
  if (flapwing::test::param("CYL_DIAG")) cfg.implicit = solver::ImplicitOperator::Diagonal;
  if (const char* o = flapwing::test::param("CYL_SWEEP"))  // e.g. 102: j, i, k
    cfg.sweep_order = {o[0] - '0', o[1] - '0', o[2] - '0'};
  if (flapwing::test::param("CYL_ITER")) max_iter = std::atoi(flapwing::test::param("CYL_ITER"));
  if (flapwing::test::param("CYL_EFIX"))
    cfg.roe.entropy_fix = std::atof(flapwing::test::param("CYL_EFIX"));
  if (flapwing::test::param("CYL_EFIXC"))
    cfg.roe.entropy_fix_convective = std::atof(flapwing::test::param("CYL_EFIXC"));
  if (flapwing::test::param("CYL_LIM"))
    cfg.muscl.limiter = solver::Limiter(std::atoi(flapwing::test::param("CYL_LIM")));
  cfg.cfl = flapwing::test::param("CYL_CFL") ? std::atof(flapwing::test::param("CYL_CFL")) : cfl;
  test::FlowFixture fx(zones, cfg);
  REQUIRE(fx.metrics.size() == 1);
  test::Stopwatch sw;
  solver::PseudoReport rep;  // FlowSolver::solve, with an optional history (CYL_HISTORY=n)
  const int every =
      flapwing::test::param("CYL_HISTORY") ? std::atoi(flapwing::test::param("CYL_HISTORY")) : 0;
  for (int it = 0; it < max_iter; ++it) {
    const auto r = fx.flow->iterate();
    if (it == 0) rep.first = r;
    rep.last = r;
    rep.iterations = it + 1;
    if (every > 0 && it % every == 0)
      std::printf("  it %5d total %.3e mass %.3e mom %.3e %.3e energy %.3e\n", it, r.total(),
                  r.rms[0], r.rms[1], r.rms[2], r.rms[4]);
    if (rep.drop_decades() >= drop) break;
  }
  if (const char* w =
          flapwing::test::param("CYL_MODES")) {  // "i0,i1,j0,n": cells i0..i1, j0..j0+n-1
    int i0 = 0, i1 = 0, j0 = 0, nw = 0;
    std::sscanf(w, "%d,%d,%d,%d", &i0, &i1, &j0, &nw);  // CYL_ITER=0: the initial state
    std::vector<std::array<int, 2>> cells;
    for (int j = j0; j < j0 + nw; ++j)
      for (int i = i0; i <= i1; ++i) cells.push_back({i, (j + nj) % nj});
    auto c2 = cfg;
    c2.cfl = flapwing::test::param("CYL_MODES_CFL")
                 ? std::atof(flapwing::test::param("CYL_MODES_CFL"))
                 : cfg.cfl;
    c2.cfl_ramp = 0;
    test::FlowFixture f2(zones, c2);
    std::printf("  iteration modes at CFL %g (state after %d iterations):\n", c2.cfl,
                rep.iterations);
    test::print_iteration_modes(f2, fx.flow->blocks()[0].q.raw(), cells, mach);
  }
  CylinderResult out;
  out.seconds = sw.seconds();
  out.iterations = rep.iterations;
  out.drop = rep.drop_decades();
  const auto& m = fx.metrics[0];
  const auto& q = fx.flow->blocks()[0].q;
  for (int j = 0; j < nj; ++j) {
    const double* c = m.centre(0, j, 0);
    const double th = std::atan2(c[1], c[0]);
    const double cp = 2.0 * (q(0, j, 0, solver::kP) - cfg.gas.free_stream_pressure());
    out.theta.push_back(th);
    out.cp.push_back(cp);
    // Potential flow at the cell-centre radius r: u_r = (1 - 1/r^2) cos, u_t = -(1 + 1/r^2) sin.
    const double r2 = c[0] * c[0] + c[1] * c[1];
    const double ur = (1.0 - 1.0 / r2) * std::cos(th), ut = (1.0 + 1.0 / r2) * std::sin(th);
    const double e = std::abs(cp - (1.0 - ur * ur - ut * ut));
    out.cp_err_potential = std::max(out.cp_err_potential, e);
    if (std::abs(th) >= 0.5 * M_PI) out.cp_err_front = std::max(out.cp_err_front, e);
    if (flapwing::test::param("verbose"))
      std::printf("  theta %7.2f r %.4f Cp %+.4f potential %+.4f\n", th * 180 / M_PI, std::sqrt(r2),
                  cp, 1.0 - ur * ur - ut * ut);
  }
  std::printf(
      "cylinder M %g %s: %d iterations, drop %.2f, %.1f s; max |Cp - potential| at "
      "the first cell centres %.4f (front half %.4f)\n",
      mach, precondition ? "preconditioned" : "unpreconditioned", out.iterations, out.drop,
      out.seconds, out.cp_err_potential, out.cp_err_front);
  return out;
}

}  // namespace

// Mach independence with the reference-velocity floor Ur >= eps U_inf at eps = 1 (Ur =
// max(|u|, U_inf), a Mach-independent floor). The issue's criterion "C_p the same to 1e-3 for
// M = 0.1, 0.01, 0.001" cannot hold between 0.1 and 0.01: the flow at M = 0.1 is compressible
// and C_p differs by O(M^2) (Janzen-Rayleigh; 2.4e-2 at the shoulders here, C_p ~ -3), so the
// 1e-3 criterion is applied between 0.01 and 0.001 (O(M^2) = 1e-4) and 0.1 vs 0.01 is bounded
// by 0.05 (and must be above 5e-3: a scheme that lost the physical compressibility would fail).
void mach_independence(double ur_epsilon, double cfl, double ur_stagnation = 0.0, long ramp = 0) {
  const double drop =
      flapwing::test::param("CYL_DROP") ? std::atof(flapwing::test::param("CYL_DROP")) : 8.0;
  std::vector<CylinderResult> r;
  for (double mach : {0.1, 0.01, 0.001})
    r.push_back(run_cylinder(mach, true, 3000, drop, cfl, ur_epsilon, ur_stagnation, ramp));
  auto diff = [&](int a, int b) {
    double d = 0.0;
    for (std::size_t j = 0; j < r[a].cp.size(); ++j)
      d = std::max(d, std::abs(r[a].cp[j] - r[b].cp[j]));
    return d;
  };
  const double d01 = diff(0, 1), d12 = diff(1, 2);
  std::printf("  max |Cp(0.1) - Cp(0.01)| = %.3e, max |Cp(0.01) - Cp(0.001)| = %.3e\n", d01, d12);
  CHECK(d12 < 1e-3);
  CHECK(d01 < 0.05);
  CHECK(d01 > 5e-3);
  for (const auto& x : r) {
    CHECK(x.drop >= drop);
    CHECK(std::abs(x.iterations - r[1].iterations) <= 0.2 * r[1].iterations);
    // Sanity of the solution: first-cell C_p vs potential flow at the cell-centre radius on this
    // 32 x 64 grid: 0.06 on the front half, 0.31 at the rear stagnation point (the usual
    // numerical-entropy wake of a coarse grid: C_p 0.68 instead of 0.99).
    CHECK(x.cp_err_front < 0.1);
    CHECK(x.cp_err_potential < 0.4);
  }
}

TEST_CASE("flow: preconditioned cylinder flow is Mach independent", "[flow][cylinder]") {
  mach_independence(1.0, 10.0);
}

// The floor eps = 1e-3 (FlowConfig::ur_epsilon defaults to 1). Alone, the AF-ADI diverges
// at CFL 10 (M = 0.1, iteration 2; also with entropy_fix_convective = 0.1, first order, a CFL ramp,
// the diagonal operator or the j, i, k factor order; CFL 5 converges at M = 0.1 and 0.01 only):
// an unstable entropy mode at the rear stagnation point, where Ur = |u| -> 0. With the stagnation
// floor Ur >= sqrt(2 |p - p_inf| / rho) (FlowConfig::ur_stagnation = 1) and a CFL ramp 1 -> 10 over
// 100 iterations (the floor is zero in the uniform start) it passes the same criteria as eps = 1
// (CYL_STAG=0 CYL_RAMP=0: the failing set-up).
TEST_CASE("flow: preconditioned cylinder with the default Ur floor", "[flow][cylinder]") {
  mach_independence(1e-3, 10.0, 1.0, 100);
}

TEST_CASE("flow: unpreconditioned cylinder at M = 0.01 (measurement)", "[.long][flow][cylinder]") {
  // Measured: 5000 iterations (CFL 5), drop 6.94 decades (8 not reached), ~20-70 s; max
  // |Cp - potential| 0.289 (front half 0.104; preconditioned 0.310 / 0.043); max |Cp(unprec.) -
  // Cp(prec.)| 0.196.
  const auto u = run_cylinder(0.01, false, 5000, 8.0, 5.0);
  const auto p = run_cylinder(0.01, true, 3000, 8.0, 10.0, 1.0);
  double d = 0.0;
  for (std::size_t j = 0; j < u.cp.size(); ++j) d = std::max(d, std::abs(u.cp[j] - p.cp[j]));
  std::printf("  max |Cp(unpreconditioned) - Cp(preconditioned)| at M = 0.01: %.3e\n", d);
}

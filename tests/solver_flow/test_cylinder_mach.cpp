// Mach independence of the preconditioned scheme: inviscid flow past a circular cylinder
// (radius 1, 2D slab, O-grid with a periodic seam, far field at 20 radii) at M = 0.1, 0.01 and
// 0.001. References: for an incompressible (M -> 0) limit the preconditioned solution and its
// convergence must not depend on M (Weiss & Smith, AIAA J. 33(11), 1995; Turkel, Ann. Rev. Fluid
// Mech. 31, 1999): surface C_p equal to 1e-3 between the three Mach numbers and iterations to
// the same residual drop within 20 %. Without preconditioning the Roe dissipation scales with c
// and both the convergence and C_p degrade as M -> 0 (measured and printed, not tested); the
// potential-flow value is C_p = 1 - 4 sin^2(theta).
//
// HIDDEN ([.solver-bug]) because of a solver bug reported in issue 4: with preconditioning the
// AF-ADI iteration diverges within ~100 iterations at CFL >= 2 (also first order, also with
// ur_epsilon = 0.1-0.3) and stalls at a drop of ~2 decades at CFL 1 (3000 iterations), while
// the unpreconditioned scheme converges 3 decades in ~110 iterations at CFL 5. Knobs for the
// reproduction: CYL_CFL, CYL_DROP, CYL_FIRST=1, CYL_NOPREC=1, CYL_EPS, CYL_LIM (0 None, 2 van
// Albada), CYL_DEPTH (slab depth, default 0.05). C_p = (p - p_inf) / (1/2 rho_inf U_inf^2).
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>

#include "tests/solver_flow/fixture.hpp"
#include "tests/solver_flow/slab_grid.hpp"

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
        p[2] = (std::getenv("CYL_DEPTH") ? std::atof(std::getenv("CYL_DEPTH")) : 0.05) * k;
      }
  using mesh::BcKind;
  using mesh::Face;
  blk.patches.push_back({"wall", "wall", BcKind::Wall, Face::IMin, {{0, 0, 0}, {0, nj, 1}}});
  blk.patches.push_back({"far", "farfield", BcKind::Farfield, Face::IMax, {{ni, 0, 0}, {ni, nj, 1}}});
  blk.patches.push_back({"s0", "symmetry", BcKind::Symmetry, Face::KMin, {{0, 0, 0}, {ni, nj, 0}}});
  blk.patches.push_back({"s1", "symmetry", BcKind::Symmetry, Face::KMax, {{0, 0, 1}, {ni, nj, 1}}});
  blk.interfaces.push_back({"periodic", 0, Face::JMin, {{0, 0, 0}, {ni, 0, 1}}, Face::JMax,
                            {{0, nj, 0}, {ni, nj, 1}}, {{1, 2, 3}}});
  mesh::MultiBlock mb;
  mb.blocks.push_back(blk);
  mesh::complete_interfaces(mb);
  return mb;
}

struct CylinderResult {
  std::vector<double> cp, theta;
  int iterations = 0;
  double drop = 0, seconds = 0, cp_err_potential = 0;
};

CylinderResult run_cylinder(double mach, bool precondition, int max_iter, double drop,
                            double cfl = 10.0) {
  const int ni = 32, nj = 64;
  const auto zones = cylinder_ogrid(ni, nj, 20.0, 1.12);
  auto cfg = test::basic_config(mach, 1e6, false);
  cfg.roe.precondition = precondition;
  cfg.muscl.limiter = solver::Limiter::None;
  if (std::getenv("CYL_FIRST")) cfg.second_order = false;
  if (std::getenv("CYL_EPS")) cfg.ur_epsilon = std::atof(std::getenv("CYL_EPS"));
  if (std::getenv("CYL_NOPREC")) cfg.roe.precondition = false;
  if (std::getenv("CYL_LIM")) cfg.muscl.limiter = solver::Limiter(std::atoi(std::getenv("CYL_LIM")));
  cfg.cfl = std::getenv("CYL_CFL") ? std::atof(std::getenv("CYL_CFL")) : cfl;
  test::FlowFixture fx(zones, cfg);
  REQUIRE(fx.metrics.size() == 1);
  test::Stopwatch sw;
  const auto rep = fx.flow->solve(max_iter, drop);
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
    const double s = std::sin(th);
    out.cp_err_potential = std::max(out.cp_err_potential, std::abs(cp - (1.0 - 4.0 * s * s)));
  }
  std::printf("cylinder M %g %s: %d iterations, drop %.2f, %.1f s; max |Cp - (1 - 4 sin^2)| at "
              "the first cells %.4f\n",
              mach, precondition ? "preconditioned" : "unpreconditioned", out.iterations,
              out.drop, out.seconds, out.cp_err_potential);
  return out;
}

}  // namespace

TEST_CASE("flow: preconditioned cylinder flow is Mach independent",
          "[.solver-bug][flow][cylinder]") {
  const double drop = std::getenv("CYL_DROP") ? std::atof(std::getenv("CYL_DROP")) : 8.0;
  std::vector<CylinderResult> r;
  for (double mach : {0.1, 0.01, 0.001}) r.push_back(run_cylinder(mach, true, 3000, drop));
  for (std::size_t a = 1; a < r.size(); ++a) {
    double dcp = 0.0;
    for (std::size_t j = 0; j < r[0].cp.size(); ++j)
      dcp = std::max(dcp, std::abs(r[a].cp[j] - r[0].cp[j]));
    std::printf("  max |Cp(M) - Cp(0.1)| = %.2e\n", dcp);
    CHECK(dcp < 1e-3);
  }
  for (const auto& x : r) {
    CHECK(x.drop >= drop);
    CHECK(std::abs(x.iterations - r[0].iterations) <= 0.2 * r[0].iterations);
    // Sanity of the solution itself (first-cell C_p vs potential flow on this 32 x 64 grid).
    CHECK(x.cp_err_potential < 0.1);
  }
}

TEST_CASE("flow: unpreconditioned cylinder at M = 0.01 (measurement)", "[.long][flow][cylinder]") {
  // Measured: 5000 iterations (CFL 5), drop 6.94 decades, max |Cp - potential| 0.385 at the
  // first cells (69 s).
  run_cylinder(0.01, false, 5000, 8.0, 5.0);
}

// Laminar flat plate at zero incidence (2D slab, M = 0.2, Re = 2e5 per unit length): skin
// friction against Blasius, c_f = 0.664 / sqrt(Re_x) (Schlichting & Gersten, Boundary-Layer
// Theory, 8th ed., eq. 6.59; 0.664 = 2 f''(0) with f''(0) = 0.33206), within 3 % for
// Re_x in [2e4, 2e5] (x in [0.1, 1]). Inlet (velocity, T) at x = -0.157, pressure outlet at
// x = 1.2, far field at y = 0.5, a symmetry patch upstream of the leading edge and the adiabatic
// no-slip plate for x > 0; geometric clustering to the wall (first cell 1.05e-4, ~14 cells in
// the boundary layer at x = 0.1) and to the leading edge. c_f from the wall-adjacent cell and its
// wall ghost: tau_w = mu (u_1 - u_g) / |x_1 - x_g| (the viscous face gradient of the solver at a
// wall face). A viscosity off by 10 % changes c_f by 5 %; a wall ghost on the wrong side doubles
// it.
//
// Run with ur_epsilon = 1 (Ur >= U_inf). Measured: 1488 iterations to 5 decades (CFL 10,
// ~15 s), max |c_f / Blasius - 1| = 0.0146 (at x = 1; 0.0015 at x = 0.1, growing downstream;
// with the far field at y = 0.25 instead: 0.027). With the ur_epsilon = 1e-3
// (FlowConfig::ur_epsilon defaults to 1) alone the preconditioned AF-ADI does not converge
// (3000 iterations, 1.62 decades, c_f 4.3 % off at CFL 10; CFL 5: 1.98 decades,
// 1.55 %; CFL 2: 1.34 decades, 15 %); with the stagnation floor ur_stagnation = 1: ~3.5 decades
// in 3000 iterations, 4.88 in 6000, c_f 1.14 % (hidden [.long] case). Knobs: PLATE_ITER,
// PLATE_CFL, PLATE_NOPREC=1, PLATE_EPS, PLATE_STAG, PLATE_RAMP=<iterations> (CFL ramp from 1),
// --param verbose (c_f table).
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>

#include "tests/solver_flow/fixture.hpp"
#include "tests/solver_flow/slab_grid.hpp"
#include "tests/test_params.hpp"

using namespace flapwing;

namespace {

void flat_plate(double ur_epsilon, double ur_stagnation = 0.0, int iterations = 3000) {
  const int nu = 12, np = 56, nj = 56;
  const double re = 2e5, plate = 1.2;
  const double height =
      flapwing::test::param("PLATE_H") ? std::atof(flapwing::test::param("PLATE_H")) : 0.5;
  const double rx = 1.06, ry = 1.12, ru = 1.25;
  const double dx1 = plate * (rx - 1) / (std::pow(rx, np) - 1);
  auto xnode = [&](int i) {
    if (i >= nu) return plate * test::geometric(i - nu, np, rx);
    const int k = nu - i;  // upstream: same first spacing, growing by ru
    return -dx1 * (std::pow(ru, k) - 1) / (ru - 1);
  };
  using test::SlabBc;
  auto zones = test::make_slab(
      nu + np, nj,
      [&](int i, int j) {
        return std::array<double, 2>{xnode(i), height * test::geometric(j, nj, ry)};
      },
      {SlabBc{mesh::BcKind::Inlet, "inlet"}, SlabBc{mesh::BcKind::Outlet, "outlet"},
       SlabBc{mesh::BcKind::Wall, "wall"}, SlabBc{mesh::BcKind::Farfield, "farfield"}},
      0.01);
  // Split the jmin face: symmetry upstream of the leading edge (i < nu), the plate behind it.
  auto& blk = zones.blocks[0];
  for (auto& p : blk.patches)
    if (p.face == mesh::Face::JMin) p.range.lo[0] = nu;
  blk.patches.push_back(
      {"upstream", "symmetry", mesh::BcKind::Symmetry, mesh::Face::JMin, {{0, 0, 0}, {nu, 0, 1}}});
  auto cfg = test::basic_config(0.2, re, true);
  cfg.muscl.limiter = solver::Limiter::VanAlbada;
  cfg.cfl =
      flapwing::test::param("PLATE_CFL") ? std::atof(flapwing::test::param("PLATE_CFL")) : 10.0;
  if (flapwing::test::param("PLATE_NOPREC")) cfg.roe.precondition = false;
  cfg.ur_epsilon = ur_epsilon;
  if (flapwing::test::param("PLATE_EPS"))
    cfg.ur_epsilon = std::atof(flapwing::test::param("PLATE_EPS"));
  cfg.ur_stagnation = ur_stagnation;
  if (flapwing::test::param("PLATE_STAG"))
    cfg.ur_stagnation = std::atof(flapwing::test::param("PLATE_STAG"));
  if (flapwing::test::param("PLATE_RAMP")) {
    cfg.cfl_start = 1.0;
    cfg.cfl_ramp = std::atol(flapwing::test::param("PLATE_RAMP"));
  }
  test::FlowFixture fx(zones, cfg);
  REQUIRE(fx.metrics.size() == 1);
  test::Stopwatch sw;
  const int max_iter = flapwing::test::param("PLATE_ITER")
                           ? std::atoi(flapwing::test::param("PLATE_ITER"))
                           : iterations;
  const auto rep = fx.flow->solve(max_iter, 5.0);
  const auto& m = fx.metrics[0];
  const auto& q = fx.flow->blocks()[0].q;
  const double mu = solver::viscosity(cfg.gas, 1.0);
  double worst = 0.0;
  int checked = 0;
  for (int i = nu; i < nu + np; ++i) {
    const double x = m.centre(i, 0, 0, 0);
    if (x < 0.1 || x > 1.0) continue;
    const double* c1 = m.centre(i, 0, 0);
    const double* cg = m.centre(i, -1, 0);
    const double d = std::hypot(c1[0] - cg[0], c1[1] - cg[1]);
    const double cf = 2.0 * mu * (q(i, 0, 0, solver::kU) - q(i, -1, 0, solver::kU)) / d;
    const double blasius = 0.664 / std::sqrt(re * x);
    const double err = cf / blasius - 1.0;
    worst = std::max(worst, std::abs(err));
    ++checked;
    if (flapwing::test::param("verbose"))
      std::printf("  x %.4f Re_x %.3e cf %.5e Blasius %.5e err %+.4f\n", x, re * x, cf, blasius,
                  err);
  }
  std::printf(
      "flat plate %dx%d: %d iterations, drop %.2f, %.1f s; %d stations, max |cf/Blasius "
      "- 1| = %.4f\n",
      nu + np, nj, rep.iterations, rep.drop_decades(), sw.seconds(), checked, worst);
  CHECK(rep.drop_decades() >= 4.0);
  CHECK(checked >= 20);
  CHECK(worst < 0.03);
}

}  // namespace

TEST_CASE("flow: laminar flat plate skin friction matches Blasius", "[flow][plate]") {
  flat_plate(1.0);
}

// eps = 1e-3 with the stagnation floor FlowConfig::ur_stagnation = 1: 6000 iterations, 4.88
// decades, c_f 1.14 % off, ~55 s (hidden: [.long], tools/verify_flow.sh).
TEST_CASE("flow: laminar flat plate with the default Ur floor", "[.long][flow][plate]") {
  flat_plate(1e-3, 1.0, 6000);
}

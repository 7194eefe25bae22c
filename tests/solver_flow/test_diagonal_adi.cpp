// The scalar-diagonal AF-ADI operator (numerics.implicit = "diagonal") converges to the same
// steady solution as the block operator: the implicit operator only changes the path of the
// pseudo-time iteration, not its fixed point R(Q) = 0.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>

#include "tests/solver_flow/fixture.hpp"
#include "tests/solver_flow/slab_grid.hpp"
#include "tests/test_params.hpp"

using namespace flapwing;

namespace {

struct Converged {
  std::vector<double> q;  // interior states of every local block, in order
  int iterations = 0;
  double drop = 0.0, seconds = 0.0;
};

// Iterates until the residual is `drop` decades below its peak (or max_iter).
Converged converge(test::FlowFixture& fx, int max_iter, double drop) {
  test::Stopwatch sw;
  Converged out;
  double peak = 0.0, last = 0.0;
  const bool verbose = flapwing::test::param("verbose") != nullptr;
  while (out.iterations < max_iter) {
    const auto r = fx.flow->solve(50, 99.0);
    out.iterations += r.iterations;
    peak = std::max({peak, r.first.total(), r.last.total()});
    last = r.last.total();
    if (verbose)
      std::printf("  it %d residual %.3e (%.2e %.2e %.2e %.2e %.2e)\n", out.iterations, last,
                  r.last.rms[0], r.last.rms[1], r.last.rms[2], r.last.rms[3], r.last.rms[4]);
    if (std::log10(peak / last) >= drop) break;
  }
  out.drop = std::log10(peak / last);
  out.seconds = sw.seconds();
  for (const auto& b : fx.flow->blocks()) {
    const mesh::Ijk& n = b.q.cells();
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          for (int v = 0; v < 5; ++v) out.q.push_back(b.q(i, j, k, v));
  }
  return out;
}

// max |a - b| of the pressure (each relative to its own mean: in a closed cavity the pressure
// level is not fixed by R = 0 up to a weak dependence, and the iteration path sets it) and of
// the velocity and temperature.
void compare(const Converged& a, const Converged& b, double* dp, double* du, double* dT,
             double* dp_mean) {
  REQUIRE(a.q.size() == b.q.size());
  double pa = 0.0, pb = 0.0;
  for (std::size_t c = 0; c < a.q.size(); c += 5) {
    pa += a.q[c];
    pb += b.q[c];
  }
  pa /= double(a.q.size() / 5);
  pb /= double(b.q.size() / 5);
  *dp_mean = std::abs(pa - pb);
  *dp = *du = *dT = 0.0;
  for (std::size_t c = 0; c < a.q.size(); c += 5) {
    *dp = std::max(*dp, std::abs((a.q[c] - pa) - (b.q[c] - pb)));
    for (int v = 1; v < 4; ++v) *du = std::max(*du, std::abs(a.q[c + v] - b.q[c + v]));
    *dT = std::max(*dT, std::abs(a.q[c + 4] - b.q[c + 4]));
  }
}

}  // namespace

// Lid-driven cavity Re 100 (as tests/solver_flow/test_cavity.cpp, 32 x 32, isothermal
// impermeable walls, M 0.05, CFL 10), 800 iterations with each operator: all three reach the
// round-off floor 10.0 decades below the peak after about 700 (residual 6.1-6.5e-9, the energy
// equation; ~1.6 s each). Without FlowConfig::impermeable_walls (CAV_IMPERMEABLE=0) they stall
// at 5.75-5.8 decades: the isothermal ghosts leak mass.
// Measured differences from the block operator (the same with and without the
// switch): diagonal: velocity 1.3e-6, pressure about its mean 4.1e-6 rho U^2, temperature
// 5.5e-10; the mean pressure itself differs by 2.4e-3 rho U^2 (8e-6 of p): with impermeable
// walls the mass residuals of a closed domain sum to zero, so R = 0 leaves the mass (the
// pressure level) free and the iteration path sets it; the velocity follows it through the
// density. The block operator with its factors in the order k, j, i: velocity 1.2e-7, pressure
// about its mean 3.7e-7, temperature 5e-11 (mean 2.2e-4).
TEST_CASE("flow: diagonal AF-ADI converges to the block operator's cavity solution",
          "[flow][diagonal]") {
  const int n = 32;
  const auto zones = test::cavity_slab(n);
  auto cfg = test::basic_config(0.05, 100.0, true);
  cfg.wall_temperature = {{"lid", 1.0}, {"wall", 1.0}};
  cfg.wall_velocity = {{"lid", solver::Vec3(1, 0, 0)}};
  cfg.muscl.limiter = solver::Limiter::None;
  cfg.cfl = 10.0;
  cfg.impermeable_walls = flapwing::test::param("CAV_IMPERMEABLE")
                              ? std::atoi(flapwing::test::param("CAV_IMPERMEABLE")) != 0
                              : true;
  const double p0 = cfg.gas.free_stream_pressure();
  // op 2: the block operator with its factors in the order k, j, i (FlowConfig::sweep_order):
  // another factorisation error, the same fixed point.
  Converged res[3];
  const char* name[3] = {"block", "diagonal", "block k, j, i"};
  for (int op = 0; op < 3; ++op) {
    cfg.implicit = op == 1 ? solver::ImplicitOperator::Diagonal : solver::ImplicitOperator::Block;
    cfg.sweep_order = op == 2 ? std::array<int, 3>{2, 1, 0} : std::array<int, 3>{0, 1, 2};
    test::FlowFixture fx(zones, cfg);
    fx.flow->set_uniform_state(solver::primitive(p0, solver::Vec3::Zero(), 1.0));
    res[op] = converge(fx, 800, 99.0);
    std::printf("cavity Re 100 %s: %d iterations, drop %.2f decades, %.1f s\n", name[op],
                res[op].iterations, res[op].drop, res[op].seconds);
    CHECK(res[op].drop >= 9.5);
  }
  for (int op = 1; op < 3; ++op) {
    double dp, du, dT, dp_mean;
    compare(res[0], res[op], &dp, &du, &dT, &dp_mean);
    std::printf(
        "%s - block: max |dp - mean| %.2e rho U^2, mean %.2e, max |du| %.2e U, max |dT| %.2e\n",
        name[op], dp, dp_mean, du, dT);
    CHECK(du < 5e-6);
    CHECK(dp < 2e-5);
    CHECK(dT < 1e-8);
  }
}

// The laminar flat plate of tests/solver_flow/test_flat_plate.cpp (2D slab, M 0.2, Re 2e5,
// velocity inlet, pressure outlet, far field, symmetry upstream of the adiabatic plate, first
// cell 1.05e-4, van Albada, ur_epsilon 1, CFL 10): inflow and outflow boundaries and a
// stretched wall grid. Both operators to 7 decades. Measured (shared machine, at 5bdc776):
// block 2550 iterations, 54.5 s; diagonal 2600 iterations, 48.9 s; differences: velocity
// 8.3e-7, pressure about its mean 2.0e-8 rho U^2 (mean 3.6e-9), temperature 9.4e-6 (the mass
// residual converges last). Hidden ([.long], tools/verify_flow.sh runs it): about 2 min.
TEST_CASE("flow: diagonal AF-ADI converges to the block operator's flat-plate solution",
          "[.long][flow][diagonal]") {
  const int nu = 12, np = 56, nj = 56;
  const double plate = 1.2, rx = 1.06, ry = 1.12, ru = 1.25;
  const double dx1 = plate * (rx - 1) / (std::pow(rx, np) - 1);
  auto xnode = [&](int i) {
    if (i >= nu) return plate * test::geometric(i - nu, np, rx);
    const int k = nu - i;
    return -dx1 * (std::pow(ru, k) - 1) / (ru - 1);
  };
  using test::SlabBc;
  auto zones = test::make_slab(
      nu + np, nj,
      [&](int i, int j) {
        return std::array<double, 2>{xnode(i), 0.5 * test::geometric(j, nj, ry)};
      },
      {SlabBc{mesh::BcKind::Inlet, "inlet"}, SlabBc{mesh::BcKind::Outlet, "outlet"},
       SlabBc{mesh::BcKind::Wall, "wall"}, SlabBc{mesh::BcKind::Farfield, "farfield"}},
      0.01);
  auto& blk = zones.blocks[0];
  for (auto& p : blk.patches)
    if (p.face == mesh::Face::JMin) p.range.lo[0] = nu;
  blk.patches.push_back(
      {"upstream", "symmetry", mesh::BcKind::Symmetry, mesh::Face::JMin, {{0, 0, 0}, {nu, 0, 1}}});
  auto cfg = test::basic_config(0.2, 2e5, true);
  cfg.muscl.limiter = solver::Limiter::VanAlbada;
  cfg.cfl = 10.0;
  cfg.ur_epsilon = 1.0;
  const int max_iter =
      flapwing::test::param("PLATE_ITER") ? std::atoi(flapwing::test::param("PLATE_ITER")) : 4000;
  const double drop =
      flapwing::test::param("PLATE_DROP") ? std::atof(flapwing::test::param("PLATE_DROP")) : 7.0;
  Converged res[2];
  for (int op = 0; op < 2; ++op) {
    cfg.implicit = op == 0 ? solver::ImplicitOperator::Block : solver::ImplicitOperator::Diagonal;
    test::FlowFixture fx(zones, cfg);
    res[op] = converge(fx, max_iter, drop);
    std::printf("flat plate %s: %d iterations, drop %.2f decades, %.1f s\n",
                op == 0 ? "block" : "diagonal", res[op].iterations, res[op].drop, res[op].seconds);
    CHECK(res[op].drop >= drop);
  }
  double dp, du, dT, dp_mean;
  compare(res[0], res[1], &dp, &du, &dT, &dp_mean);
  std::printf(
      "diagonal - block: max |dp - mean| %.2e rho U^2, mean %.2e, max |du| %.2e U, "
      "max |dT| %.2e\n",
      dp, dp_mean, du, dT);
  CHECK(du < 2e-6);
  CHECK(dp < 1e-7);
  CHECK(dp_mean < 1e-7);
  CHECK(dT < 5e-5);
}

// The scalar-diagonal AF-ADI operator (numerics.implicit = "diagonal") converges to the same
// steady solution as the block operator: the implicit operator only changes the path of the
// pseudo-time iteration, not its fixed point R(Q) = 0.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "mesh/box_grid.hpp"
#include "tests/mesh/grids.hpp"
#include "tests/solver_flow/fixture.hpp"
#include "tests/solver_flow/slab_grid.hpp"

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
  const bool verbose = std::getenv("FLAPWING_VERBOSE") != nullptr;
  while (out.iterations < max_iter) {
    const auto r = fx.flow->solve(50, 99.0);
    out.iterations += r.iterations;
    peak = std::max({peak, r.first.total(), r.last.total()});
    last = r.last.total();
    if (verbose) std::printf("  it %d residual %.3e\n", out.iterations, last);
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

// max |a - b| of the pressure deviation from p_ref (relative to `dp_scale`) and of the velocity
// and temperature.
void compare(const Converged& a, const Converged& b, double p_ref, double dp_scale, double* dp,
             double* du, double* dT) {
  REQUIRE(a.q.size() == b.q.size());
  *dp = *du = *dT = 0.0;
  for (std::size_t c = 0; c < a.q.size(); c += 5) {
    *dp = std::max(*dp, std::abs((a.q[c] - p_ref) - (b.q[c] - p_ref)) / dp_scale);
    for (int v = 1; v < 4; ++v) *du = std::max(*du, std::abs(a.q[c + v] - b.q[c + v]));
    *dT = std::max(*dT, std::abs(a.q[c + 4] - b.q[c + 4]));
  }
}

}  // namespace

// Lid-driven cavity Re 100 (as tests/solver_flow/test_cavity.cpp, 32 x 32, isothermal walls,
// M 0.05, CFL 10), both operators to 9 decades below the peak residual.
TEST_CASE("flow: diagonal AF-ADI converges to the block operator's cavity solution",
          "[flow][diagonal]") {
  using test::SlabBc;
  const int n = 32;
  const SlabBc wall{mesh::BcKind::Wall, "wall"}, lid{mesh::BcKind::Wall, "lid"};
  const auto zones = test::make_slab(
      n, n, [&](int i, int j) { return std::array<double, 2>{double(i) / n, double(j) / n}; },
      {wall, wall, wall, lid}, 1.0 / n);
  auto cfg = test::basic_config(0.05, 100.0, true);
  cfg.wall_temperature = {{"lid", 1.0}, {"wall", 1.0}};
  cfg.wall_velocity = {{"lid", solver::Vec3(1, 0, 0)}};
  cfg.muscl.limiter = solver::Limiter::None;
  cfg.cfl = 10.0;
  const double p0 = cfg.gas.free_stream_pressure();
  Converged res[2];
  for (int op = 0; op < 2; ++op) {
    cfg.implicit = op == 0 ? solver::ImplicitOperator::Block : solver::ImplicitOperator::Diagonal;
    test::FlowFixture fx(zones, cfg);
    fx.flow->set_uniform_state(solver::primitive(p0, solver::Vec3::Zero(), 1.0));
    res[op] = converge(fx, 6000, 9.0);
    std::printf("cavity Re 100 %s: %d iterations, drop %.2f decades, %.1f s\n",
                op == 0 ? "block" : "diagonal", res[op].iterations, res[op].drop,
                res[op].seconds);
    CHECK(res[op].drop >= 9.0);
  }
  double dp, du, dT;
  compare(res[0], res[1], p0, 1.0, &dp, &du, &dT);  // dp relative to rho U_lid^2
  std::printf("diagonal - block: max |dp| %.2e rho U^2, max |du| %.2e U, max |dT| %.2e\n", dp, du,
              dT);
  CHECK(du < 1e-6);
  CHECK(dp < 1e-6);
  CHECK(dT < 1e-8);
}

// A 3D viscous flow over a wall on the curvilinear, rotated, wiggled 2x2x2-block grid of
// tests/solver_flow/test_parallel.cpp (interfaces, far field, wall), in 11 pieces; M 0.2,
// Re 500, CFL 5.
TEST_CASE("flow: diagonal AF-ADI converges to the block operator's solution on a 3D grid",
          "[flow][diagonal]") {
  auto spec = test::rotated_box_spec(1, true);
  mesh::MultiBlock zones = mesh::make_box_grid(spec);
  test::wiggle(zones, spec.lo, spec.hi, 0.04);
  auto cfg = test::basic_config(0.2, 500.0, true);
  cfg.q_inf = solver::free_stream(cfg.gas, solver::Vec3(0.8, 0.36, 0.48));
  cfg.cfl = 5.0;
  const double p0 = cfg.gas.free_stream_pressure();
  Converged res[2];
  for (int op = 0; op < 2; ++op) {
    cfg.implicit = op == 0 ? solver::ImplicitOperator::Block : solver::ImplicitOperator::Diagonal;
    test::FlowFixture fx(zones, cfg, 11);
    res[op] = converge(fx, 4000, 9.0);
    std::printf("3D wall %s: %d iterations, drop %.2f decades, %.1f s\n",
                op == 0 ? "block" : "diagonal", res[op].iterations, res[op].drop,
                res[op].seconds);
    CHECK(res[op].drop >= 9.0);
  }
  double dp, du, dT;
  compare(res[0], res[1], p0, 1.0, &dp, &du, &dT);
  std::printf("diagonal - block: max |dp| %.2e rho U^2, max |du| %.2e U, max |dT| %.2e\n", dp, du,
              dT);
  CHECK(du < 1e-6);
  CHECK(dp < 1e-6);
  CHECK(dT < 1e-8);
}

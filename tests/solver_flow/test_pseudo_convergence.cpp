// Pseudo-time convergence of the dual-time AF-ADI on the benchmark flat plate
// (tools/bench_plate.hpp: Re = 1e5 per unit length, M = 0.02, deforming grid, dt = 0.01) at half
// size (16 x 48 x 32 cells, first wall spacing 4e-4): the sub-iterations each physical step needs
// for a two-decade drop of the residual, each equation over its free-stream flux scale
// (solver::ResidualNorm::Scaled; the plain total is 6250 x the mass residual at M 0.02).
// Reference: NASA CFL3D on this configuration drops 0.05-0.3 decades per single-grid
// sub-iteration, i.e. it needs at least 2 / 0.3 = 6.7 sub-iterations for two decades. The
// benchmark's pseudo-time settings (wall-normal factor last, CFL 60, unsteady floor length 0.05;
// tools/FIGURES.md) need 3 at full size and here with Anderson depth 3, 4 here without;
// the recorded ones (i-j-k factors, CFL 20, floor length 1) need more than 20, so the test fails if
// the iteration falls back into the anchor's band. On 2 ranks (two pieces, explicit interface)
// the same bounds hold (measured 3 3 3 and 4 4 4, as on 1 rank).
#include <catch2/catch.hpp>

#include <cstdio>
#include <vector>

#include "mesh/moving_grid.hpp"
#include "tests/solver_flow/fixture.hpp"
#include "tools/bench_plate.hpp"

using namespace flapwing;

namespace {

// Iterations to two decades of the scaled residual in each of `steps` physical steps (max_it if
// not within max_it iterations).
std::vector<int> iterations_to_two_decades(solver::FlowConfig cfg, int steps, int max_it) {
  cfg.residual_norm = solver::ResidualNorm::Scaled;
  bench::PlateGrid g;
  g.scale = 2;
  test::FlowFixture fx(bench::plate_zones(g), cfg);
  mesh::MovingGrid grid(fx.part, *fx.halo);
  fx.flow->set_geometry(grid);
  std::vector<std::vector<double>> x0, x;
  for (int p : fx.part.local) x0.push_back(fx.part.pieces.blocks[p].xyz);
  x = x0;
  std::vector<int> out;
  for (int s = 1; s <= steps; ++s) {
    fx.flow->start_time_step();
    for (std::size_t l = 0; l < x.size(); ++l)
      bench::wiggle(x[l], x0[l], bench::wiggle_amplitude(bench::kWiggleAmplitude, s));
    grid.advance(x, cfg.dt);
    double first = 0.0;
    int n = max_it;
    for (int it = 0; it < max_it; ++it) {
      const double r = fx.flow->iterate().total();
      if (it == 0) first = r;
      if (r <= 1e-2 * first) {
        n = it;
        break;
      }
    }
    if (fx.comm.is_root())
      std::printf("  step %d: two decades after %d iterations%s\n", s, n,
                  n == max_it ? " (not reached)" : "");
    out.push_back(n);
  }
  return out;
}

solver::FlowConfig tuned(int anderson_depth) {
  solver::FlowConfig cfg = bench::plate_config();
  cfg.sweep_order = {0, 2, 1};  // i, k, j: the wall-normal factor last
  cfg.cfl = 60.0;
  cfg.unsteady_floor_length = 0.05;
  cfg.anderson_depth = anderson_depth;
  return cfg;
}

}  // namespace

TEST_CASE("flow: benchmark plate drops two decades in fewer sub-iterations than CFL3D",
          "[flow][convergence]") {
  const bool root = mesh::Comm::world().is_root();
  if (root) std::printf("benchmark plate (half size), Anderson depth 3:\n");
  for (int n : iterations_to_two_decades(tuned(3), 3, 12)) CHECK(n <= 4);  // >= 0.5 decades/it
  if (root) std::printf("benchmark plate (half size), plain AF-ADI:\n");
  for (int n : iterations_to_two_decades(tuned(0), 3, 12)) CHECK(n <= 5);  // >= 0.4 decades/it
}

TEST_CASE("flow: the recorded pseudo-time settings stay inside CFL3D's band",
          "[flow][convergence]") {
  // The discriminating case: i-j-k factors, CFL 20, floor length 1, no Anderson mixing.
  if (mesh::Comm::world().is_root())
    std::printf("benchmark plate (half size), recorded settings:\n");
  for (int n : iterations_to_two_decades(bench::plate_config(), 3, 12)) CHECK(n > 6);
}

// Free-stream preservation on an arbitrarily deforming grid (sinusoidal node motion of a
// curvilinear rotated multiblock grid): with the swept-volume face fluxes of the BDF1/BDF2
// geometric conservation law the dual-time residual of the uniform free stream is zero to
// round-off at every step (reference: the discrete GCL, Thomas & Lombard 1979), for np = 1, 3.
// Without GCL-consistent grid fluxes (here: the grid fluxes zeroed) it is not.
#include <catch2/catch.hpp>

#include "mesh/box_grid.hpp"
#include "mesh/moving_grid.hpp"
#include "tests/mesh/grids.hpp"
#include "tests/solver_flow/fixture.hpp"

using namespace flapwing;

namespace {

// Node position at time t: the grid wiggled with an amplitude that varies in time.
std::vector<double> deformed(const std::vector<double>& x0, const mesh::BoxGridSpec& s, double t) {
  std::vector<double> x = x0;
  mesh::MultiBlock one;
  one.blocks.resize(1);
  one.blocks[0].xyz = x0;
  test::wiggle(one, s.lo, s.hi, 0.05 * std::sin(2.0 * t) + 0.02 * std::sin(5.0 * t + 1.0));
  return one.blocks[0].xyz;
}

}  // namespace

TEST_CASE("flow: free stream is preserved on a deforming grid (BDF2 GCL)", "[flow][ale]") {
  auto spec = test::rotated_box_spec(3, true);
  for (auto& bc : spec.bc) bc = {mesh::BcKind::Farfield, "farfield"};
  const mesh::MultiBlock zones = mesh::make_box_grid(spec);
  for (bool viscous : {false, true}) {
    auto cfg = test::basic_config(0.05, 500.0, viscous);
    cfg.unsteady = true;
    cfg.dt = 0.1;
    cfg.q_inf = solver::free_stream(cfg.gas, solver::Vec3(0.6, -0.48, 0.64));
    test::FlowFixture fx(zones, cfg, 9);
    std::vector<std::vector<double>> x0;
    for (int l = 0; l < int(fx.part.local.size()); ++l) x0.push_back(fx.piece(l).xyz);
    mesh::MovingGrid grid(fx.part, *fx.halo);
    fx.flow->set_geometry(grid);
    const double scale = cfg.gas.free_stream_pressure() / (0.6 / 16);
    double worst = 0.0;
    for (int step = 1; step <= 5; ++step) {
      fx.flow->start_time_step();
      std::vector<std::vector<double>> x;
      for (const auto& x0l : x0) x.push_back(deformed(x0l, spec, step * cfg.dt));
      grid.advance(x, cfg.dt);
      worst = std::max(worst, fx.flow->residual().total());
      fx.flow->solve(3, 99.0);
      worst = std::max(worst, fx.flow->residual().total());
    }
    INFO("viscous " << viscous << ": worst residual " << worst << ", scale " << scale);
    CHECK(worst < 1e-12 * scale);

    // The same motion with the grid fluxes removed violates the GCL: a wrong implementation
    // (no or inconsistent grid velocity) shows residuals many orders above round-off.
    auto broken = grid.motion();
    for (auto& m : broken)
      for (auto& v : m.vgn) std::fill(v.begin(), v.end(), 0.0);
    fx.flow->set_geometry(&grid.metrics(), &broken);
    CHECK(fx.flow->residual().total() > 1e-6 * scale);
  }
}

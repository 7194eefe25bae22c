// Free-stream preservation on the coarse Heathcote wing grid (C-H topology with wake-cut and
// tip self-connections) moving with combined plunge, pitch and elastic bending + twist (RBF
// deformation, mesh/motion_grid.hpp): the dual-time residual of the uniform free stream stays at
// round-off for BDF1 and BDF2 steps (reference: the discrete GCL). All boundaries are far field
// here: a wall would turn the free stream into a real flow.
#include <catch2/catch.hpp>

#include "mesh/motion_grid.hpp"
#include "mesh/wing_grid.hpp"
#include "solver/moving_grid.hpp"
#include "tests/mesh_wing/wing_shapes.hpp"
#include "tests/solver_flow/fixture.hpp"

using namespace flapwing;

TEST_CASE("flow: free stream on the moving, deforming wing grid", "[flow][ale]") {
  mesh::MultiBlock zones = mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Coarse));
  mesh::MultiBlock body = zones;  // keeps the wall patches for the deformation
  for (auto& b : zones.blocks)
    for (auto& p : b.patches)
      if (p.kind == mesh::BcKind::Wall) p.kind = mesh::BcKind::Farfield;
  auto cfg = test::basic_config(0.05, 3000.0, true);
  cfg.unsteady = true;
  const double f = 1.738, dt_si = 1.0 / (f * 40);  // 40 steps a period (k = 1.82)
  cfg.dt = dt_si;  // lengths in metres and U = 1 m/s: time in seconds
  cfg.q_inf = solver::free_stream(cfg.gas, solver::Vec3(1, 0, 0));
  test::FlowFixture fx(zones, cfg);
  REQUIRE(fx.comm.size() == 1);  // the elastic deformer here sees the local wall nodes only

  const auto motion = mesh::quarter_chord_motion(0.1, 0.0175, f, 4.0 * M_PI / 180.0);
  mesh::MovingGrid moving(body, motion, mesh::DeformOptions{});
  test::WingBending bend;
  bend.tip_deflection = 0.03;
  bend.tip_twist = 3.0 * M_PI / 180.0;
  moving.start(0.0);
  // Start from the grid at t = 0 (plunged by z0); pieces are the zones on one rank.
  REQUIRE(fx.part.local.size() == moving.grid().blocks.size());
  for (std::size_t l = 0; l < fx.part.local.size(); ++l)
    fx.part.pieces.blocks[fx.part.local[l]].xyz = moving.grid().blocks[l].xyz;
  for (std::size_t l = 0; l < fx.part.local.size(); ++l)
    fx.metrics[l] = mesh::compute_metrics(fx.part.pieces.blocks[fx.part.local[l]]);
  mesh::exchange_ghost_geometry(fx.metrics, *fx.halo);
  solver::MovingGrid ale(fx.part, fx.metrics, *fx.halo);
  fx.flow->set_geometry(&fx.metrics, &ale.motion());
  double worst = 0.0;
  for (int step = 1; step <= 4; ++step) {
    fx.flow->start_time_step();
    bend.tip_deflection = 0.03 * std::sin(2 * M_PI * f * step * dt_si);
    const auto d = bend.on(moving.wall_points());
    moving.stage(dt_si, &d);
    moving.accept();
    std::vector<std::vector<double>> x;
    for (const auto& b : moving.grid().blocks) x.push_back(b.xyz);
    ale.advance(x, dt_si);
    worst = std::max(worst, fx.flow->residual().total());
  }
  // Scale: p_inf |S| / V ~ p_inf / h_min, h_min = first wall cell 5e-5 m.
  const double scale = cfg.gas.free_stream_pressure() / 5e-5;
  INFO("worst residual " << worst << ", scale " << scale);
  CHECK(worst < 1e-12 * scale);
  // Not vacuous: the grid moved, and without its grid fluxes the residual is far from zero.
  auto broken = ale.motion();
  for (auto& m : broken)
    for (auto& v : m.vgn) std::fill(v.begin(), v.end(), 0.0);
  fx.flow->set_geometry(&fx.metrics, &broken);
  CHECK(fx.flow->residual().total() > 1e-8 * scale);
}

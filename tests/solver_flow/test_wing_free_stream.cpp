// Free-stream preservation on the coarse Heathcote wing grids (C-H topology with wake-cut and
// tip self-connections; C-O with the wake cut and the cut beyond the tip) moving with combined
// plunge, pitch and elastic bending + twist (RBF deformation, mesh/moving_grid.hpp): the
// dual-time residual of the uniform free stream stays at round-off for BDF1 and BDF2 steps
// (reference: the discrete GCL). All boundaries are far field here: a wall would turn the free
// stream into a real flow.
#include <catch2/catch.hpp>

#include "mesh/moving_grid.hpp"
#include "mesh/wing_grid.hpp"
#include "tests/mesh_wing/wing_shapes.hpp"
#include "tests/solver_flow/fixture.hpp"

using namespace flapwing;

namespace {

void free_stream_on_deforming_wing(mesh::MultiBlock zones) {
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
  // The moving grid deforms the grid with its walls (the same pieces as the fixture's, on one
  // rank); the flow solver reads its metrics and grid motion.
  mesh::Partition body_part = mesh::partition(body, mesh::PartitionOptions{}, 0);
  REQUIRE(body_part.local == fx.part.local);
  const mesh::HaloExchange body_halo(body_part, fx.comm);
  mesh::MovingGrid ale(body_part, body_halo);
  ale.set_motion(body, motion, mesh::DeformOptions{});
  fx.flow->set_geometry(ale);
  test::WingBending bend;
  bend.tip_deflection = 0.03;
  bend.tip_twist = 3.0 * M_PI / 180.0;
  ale.place(0.0, nullptr);  // the grid at t = 0 (plunged by z0)
  ale.start();
  double worst = 0.0;
  for (int step = 1; step <= 4; ++step) {
    fx.flow->start_time_step();
    bend.tip_deflection = 0.03 * std::sin(2 * M_PI * f * step * dt_si);
    const auto d = bend.on(ale.wall_points());
    ale.place(step * dt_si, &d);
    ale.stage(dt_si);
    ale.accept();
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
  fx.flow->set_geometry(&ale.metrics(), &broken);
  CHECK(fx.flow->residual().total() > 1e-8 * scale);
}

}  // namespace

TEST_CASE("flow: free stream on the moving, deforming wing grid", "[flow][ale]") {
  free_stream_on_deforming_wing(
      mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Coarse)));
}

// The C-O grid (flat tip face, the plane outboard of the tip a cut onto itself): the tip face
// moves rigidly with the outermost section (the bending shape is clamped at the tip).
TEST_CASE("flow: free stream on the moving, deforming C-O wing grid", "[flow][ale]") {
  free_stream_on_deforming_wing(
      mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Coarse, mesh::WingTopology::CO)));
}

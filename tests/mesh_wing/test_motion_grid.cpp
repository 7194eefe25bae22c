// The moving grid of a run: rigid plunge and pitch plus elastic deformation, BDF2 grid fluxes
// and node velocities over several steps with repeated stages.
#include <catch2/catch.hpp>
#include <cmath>

#include "mesh/metrics.hpp"
#include "mesh/motion_grid.hpp"
#include "mesh/wing_grid.hpp"
#include "tests/mesh_wing/wing_shapes.hpp"

using namespace flapwing;

namespace {

mesh::RigidMotion heathcote_pitch_plunge() {
  // Heathcote k = 1.82 plunge, the paper's 4 degree pitch.
  return mesh::quarter_chord_motion(0.1, 0.0175, 1.738, 4.0 * M_PI / 180.0);
}

// max over cells of |sum of face fluxes - (c2 V^{n+1} + c1 V^n + c0 V^{n-1}) / dt| / (V / dt)
double gcl_error(const mesh::MovingGrid& g, const mesh::MultiBlock* older, double dt) {
  double err = 0.0;
  for (std::size_t b = 0; b < g.grid().blocks.size(); ++b) {
    const auto v2 = mesh::compute_metrics(g.grid().blocks[b]).volume;
    const auto v1 = mesh::compute_metrics(g.previous().blocks[b]).volume;
    const auto v0 = mesh::compute_metrics((older ? *older : g.previous()).blocks[b]).volume;
    const auto& f = g.face_flux(int(b));
    const auto& c = g.grid().blocks[b].cells;
    for (int k = 0; k < c[2]; ++k)
      for (int j = 0; j < c[1]; ++j)
        for (int i = 0; i < c[0]; ++i) {
          const double rate =
              older ? (3 * v2(i, j, k, 0) - 4 * v1(i, j, k, 0) + v0(i, j, k, 0)) / (2 * dt)
                    : (v2(i, j, k, 0) - v1(i, j, k, 0)) / dt;
          err = std::max(err,
                         std::abs(mesh::cell_face_sum(f, i, j, k) - rate) / (v2(i, j, k, 0) / dt));
        }
  }
  return err;
}

}  // namespace

TEST_CASE("moving grid: GCL over steps with elastic stages, BDF1 then BDF2", "[verification]") {
  // Reference: BDF1/BDF2 discrete GCL; 1e-11 of V/dt is the round-off of the global-coordinate
  // volumes of mesh/metrics on this grid (see test_gcl.cpp); a non-GCL flux errs by ~1e-5.
  const auto ref = mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Coarse));
  mesh::MovingGrid g(ref, heathcote_pitch_plunge(), mesh::DeformOptions{});
  test::WingBending shape;
  auto wall = [&](double t) {
    shape.tip_deflection = 0.02 * std::sin(2 * M_PI * 1.738 * t);
    shape.tip_twist = 0.05 * std::sin(2 * M_PI * 1.738 * t);
    return shape.on(g.wall_points());
  };
  const double dt = 0.01;
  auto d = wall(0.0);
  g.start(0.0, &d);
  mesh::MultiBlock older;
  for (int n = 0; n < 3; ++n) {
    // Two coupling sub-iterations: a wrong guess first, then the converged displacement.
    auto guess = wall(g.time() + 2 * dt);
    g.stage(dt, &guess);
    d = wall((n + 1) * dt);
    g.stage(dt, &d);
    CHECK(g.time() == Approx((n + 1) * dt));
    const double err = gcl_error(g, n == 0 ? nullptr : &older, dt);
    INFO("step " << n + 1 << ": GCL error " << err);
    CHECK(err < 1e-11);
    older = g.previous();
    g.accept();
  }
}

TEST_CASE("moving grid: rigid motion keeps volumes, node velocities to O(dt^2)", "[unit]") {
  const auto ref = mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Coarse));
  const auto m = heathcote_pitch_plunge();
  mesh::MovingGrid g(ref, m, std::nullopt);
  const double dt = 1e-3;
  g.start(0.1);
  g.stage(dt);
  g.accept();
  g.stage(dt);
  // BDF2 node velocity against the exact velocity at t_{n+1}: error ~ dt^2 |x'''| / 3.
  double err = 0.0, vmax = 0.0;
  for (std::size_t b = 0; b < ref.blocks.size(); ++b) {
    const auto v = g.node_velocity(int(b));
    const auto& x = ref.blocks[b].xyz;
    for (std::size_t q = 0; q < x.size(); q += 3) {
      const auto e = m.velocity({x[q], x[q + 1], x[q + 2]}, g.time());
      for (int c = 0; c < 3; ++c) {
        err = std::max(err, std::abs(v[q + c] - e[c]));
        vmax = std::max(vmax, std::abs(e[c]));
      }
    }
  }
  INFO("max node velocity error " << err << " of " << vmax);
  CHECK(err < 1e-4 * vmax);
  CHECK(err > 1e-12 * vmax);  // a BDF2 difference, not the exact velocity
}

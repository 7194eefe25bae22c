// The moving grid of a run (mesh/moving_grid.hpp): rigid plunge and pitch plus elastic
// deformation, BDF2 grid fluxes and face velocities over several steps with repeated stages.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "mesh/comm.hpp"
#include "mesh/halo.hpp"
#include "mesh/metrics.hpp"
#include "mesh/moving_grid.hpp"
#include "mesh/wing_grid.hpp"
#include "tests/mesh_wing/wing_shapes.hpp"

using namespace flapwing;

namespace {

mesh::RigidMotion heathcote_pitch_plunge() {
  // Heathcote k = 1.82 plunge, the paper's 4 degree pitch.
  return mesh::quarter_chord_motion(0.1, 0.0175, 1.738, 4.0 * M_PI / 180.0);
}

// The coarse wing grid on one rank (SI coordinates: reference length 1 m).
struct OneRankGrid {
  mesh::MultiBlock zones = mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Coarse));
  mesh::Comm comm = mesh::Comm::world();
  mesh::Partition part;
  std::unique_ptr<mesh::HaloExchange> halo;
  std::unique_ptr<mesh::MovingGrid> grid;
  OneRankGrid() {
    REQUIRE(comm.size() == 1);
    part = mesh::partition(zones, mesh::PartitionOptions{}, 0);
    halo = std::make_unique<mesh::HaloExchange>(part, comm);
    grid = std::make_unique<mesh::MovingGrid>(part, *halo);
  }
  const mesh::Block& piece(std::size_t l) const { return part.pieces.blocks[part.local[l]]; }
};

// max over cells of |sum of face fluxes - (c2 V^{n+1} + c1 V^n + c0 V^{n-1}) / dt| / (V / dt)
double gcl_error(const OneRankGrid& g, const mesh::Levels* older, double dt) {
  double err = 0.0;
  for (std::size_t l = 0; l < g.part.local.size(); ++l) {
    mesh::Block b = g.piece(l);
    const auto v2 = mesh::compute_metrics(b).volume;
    b.xyz = g.grid->level_n()[l];
    const auto v1 = mesh::compute_metrics(b).volume;
    if (older) b.xyz = (*older)[l];
    const auto v0 = mesh::compute_metrics(b).volume;
    mesh::FaceField f;
    f.cells = b.cells;
    for (int d = 0; d < 3; ++d) f.v[d] = g.grid->motion()[l].vgn[d];
    const auto& c = b.cells;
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
  OneRankGrid one;
  mesh::MovingGrid& g = *one.grid;
  g.set_motion(one.zones, heathcote_pitch_plunge(), mesh::DeformOptions{});
  test::WingBending shape;
  auto wall = [&](double t) {
    shape.tip_deflection = 0.02 * std::sin(2 * M_PI * 1.738 * t);
    shape.tip_twist = 0.05 * std::sin(2 * M_PI * 1.738 * t);
    return shape.on(g.wall_points());
  };
  const double dt = 0.01;
  auto d = wall(0.0);
  g.place(0.0, &d);
  g.start();
  mesh::Levels older;
  for (int n = 0; n < 3; ++n) {
    const double t = (n + 1) * dt;
    // Two coupling sub-iterations: a wrong guess first, then the converged displacement.
    auto guess = wall(t + dt);
    g.place(t, &guess);
    g.stage(dt);
    d = wall(t);
    g.place(t, &d);
    g.stage(dt);
    const double err = gcl_error(one, n == 0 ? nullptr : &older, dt);
    INFO("step " << n + 1 << ": GCL error " << err);
    CHECK(err < 1e-11);
    older = g.level_n();
    g.accept();
    CHECK(g.steps() == n + 1);
  }
}

TEST_CASE("moving grid: rigid motion, face velocities to O(dt^2)", "[unit]") {
  OneRankGrid one;
  mesh::MovingGrid& g = *one.grid;
  const auto m = heathcote_pitch_plunge();
  g.set_motion(one.zones, m, std::nullopt);
  const double dt = 1e-3, t0 = 0.1;
  g.place(t0, nullptr);
  g.start();
  g.place(t0 + dt, nullptr);
  g.stage(dt);
  g.accept();
  g.place(t0 + 2 * dt, nullptr);
  g.stage(dt);
  // BDF2 face velocity (the mean of the BDF2 node velocities of the face) against the mean of
  // the exact node velocities at t_{n+1}: error ~ dt^2 |x'''| / 3.
  double err = 0.0, vmax = 0.0;
  for (std::size_t l = 0; l < one.part.local.size(); ++l) {
    const mesh::Block& ref = one.zones.blocks[one.piece(l).zone];  // one rank: piece = zone
    REQUIRE(ref.cells == one.piece(l).cells);
    const mesh::Ijk& c = ref.cells;
    const auto& gm = g.motion()[l];
    for (int d = 0; d < 3; ++d) {
      const int ta = d == 0 ? 1 : 0, tb = d == 2 ? 1 : 2;
      for (int side = 0; side < 2; ++side)
        for (int c1 = 0; c1 < c[tb]; ++c1)
          for (int c0 = 0; c0 < c[ta]; ++c0) {
            mesh::Ijk fi{0, 0, 0};
            fi[d] = side * c[d];
            fi[ta] = c0;
            fi[tb] = c1;
            const double* v = &gm.vface[d][3 * mesh::GridMotion::boundary_face_index(c, d, fi)];
            mesh::Vec3 e{0, 0, 0};
            for (int q = 0; q < 4; ++q) {
              mesh::Ijk p = fi;
              p[ta] += q & 1;
              p[tb] += q >> 1;
              const double* x = ref.node(p[0], p[1], p[2]);
              const auto vq = m.velocity({x[0], x[1], x[2]}, t0 + 2 * dt);
              for (int a = 0; a < 3; ++a) e[a] += 0.25 * vq[a];
            }
            for (int a = 0; a < 3; ++a) {
              err = std::max(err, std::abs(v[a] - e[a]));
              vmax = std::max(vmax, std::abs(e[a]));
            }
          }
    }
  }
  INFO("max face velocity error " << err << " of " << vmax);
  CHECK(err < 1e-4 * vmax);
  CHECK(err > 1e-12 * vmax);  // a BDF2 difference, not the exact velocity
}

TEST_CASE("moving grid: restore rebuilds the last step exactly", "[unit]") {
  // A checkpoint holds the levels x^n, x^n-1, x^n-2 and the step count; the restored grid must
  // have the metrics and grid motion of the uninterrupted one bit for bit (restart invariance).
  OneRankGrid run, restarted;
  const auto m = heathcote_pitch_plunge();
  run.grid->set_motion(run.zones, m, mesh::DeformOptions{});
  restarted.grid->set_motion(restarted.zones, m, mesh::DeformOptions{});
  test::WingBending shape;
  const double dt = 0.01;
  run.grid->place(0.0, nullptr);
  run.grid->start();
  for (int n = 1; n <= 3; ++n) {
    shape.tip_deflection = 0.01 * n;
    shape.tip_twist = 0.02 * n;
    const auto d = shape.on(run.grid->wall_points());
    run.grid->place(n * dt, &d);
    run.grid->stage(dt);
    run.grid->accept();
  }
  const mesh::MovingGrid& a = *run.grid;
  mesh::MovingGrid& b = *restarted.grid;
  b.restore(a.level_n(), a.level_nm1(), a.level_nm2(), a.steps(), dt);
  REQUIRE(b.steps() == 3);
  REQUIRE(b.motion().size() == a.motion().size());
  for (std::size_t l = 0; l < a.motion().size(); ++l) {
    CHECK(restarted.piece(l).xyz == run.piece(l).xyz);
    for (int d = 0; d < 3; ++d) {
      REQUIRE(!a.motion()[l].vgn[d].empty());
      CHECK(b.motion()[l].vgn[d] == a.motion()[l].vgn[d]);
      CHECK(b.motion()[l].vface[d] == a.motion()[l].vface[d]);
      CHECK(b.metrics()[l].s[d] == a.metrics()[l].s[d]);
    }
    CHECK(b.metrics()[l].volume.raw() == a.metrics()[l].volume.raw());
  }
  // Not vacuous: restored from the wrong levels, the grid motion differs.
  b.restore(a.level_nm1(), a.level_nm1(), a.level_nm2(), a.steps(), dt);
  CHECK(b.motion()[0].vgn[0] != a.motion()[0].vgn[0]);
}

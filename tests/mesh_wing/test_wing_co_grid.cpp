// C-O wing grid (mesh/wing_co_grid.hpp): the true NACA 0012 section up to a flat tip face,
// watertight, the exact prism's area and volume, the tip face at y = b, quality and levels.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "mesh/deform.hpp"
#include "mesh/naca.hpp"
#include "mesh/quality.hpp"
#include "mesh/wall_geometry.hpp"
#include "mesh/wing_co_grid.hpp"
#include "tests/mesh_wing/wing_shapes.hpp"

using namespace flapwing;

namespace {

// Closed-trailing-edge NACA 00xx (mesh/naca.hpp, Abbott & von Doenhoff eq. 6.2), per unit chord:
// section area 2 int_0^1 y_t dx = 10 t (0.2969 2/3 - 0.1260/2 - 0.3516/3 + 0.2843/4 - 0.1036/5),
// and the perimeter 2 int sqrt(1 + y_t'^2) dx, by Simpson's rule in s = sqrt(x) (smooth there:
// dx = 2 s ds, y_t(s^2) is a polynomial in s).
double section_area(double t) {
  return 10.0 * t *
         (0.2969 * 2.0 / 3.0 - 0.1260 / 2.0 - 0.3516 / 3.0 + 0.2843 / 4.0 - 0.1036 / 5.0);
}
double section_perimeter(double t) {
  const int n = 4000;
  auto f = [&](double s) {
    const double h = 1e-7, dy = (mesh::naca00_half_thickness((s + h) * (s + h), t) -
                                 mesh::naca00_half_thickness(std::max(0.0, s - h) * (s - h), t)) /
                                (s + h - std::max(0.0, s - h));
    return std::hypot(2.0 * s, dy);
  };
  double sum = f(0.0) + f(1.0);
  for (int q = 1; q < n; ++q) sum += (q % 2 ? 4.0 : 2.0) * f(double(q) / n);
  return 2.0 * sum / (3.0 * n);
}

// Max over 20 spanwise stations y_s = s (b - 0.12 c) / 19 of the distance of the wall from the
// NACA section: each wall face that the station crosses is cut there (linear along its spanwise
// edges, the wall being ruled between the grid's stations); returns the number of stations cut.
int station_deviation(const mesh::MultiBlock& mb, double t, double c, double b, double& worst) {
  std::set<int> hit;
  worst = 0.0;
  for (const auto& blk : mb.blocks)
    for (const auto& p : blk.patches) {
      if (p.kind != mesh::BcKind::Wall) continue;
      for (int k = p.range.lo[2]; k < p.range.hi[2]; ++k)
        for (int i = p.range.lo[0]; i <= p.range.hi[0]; ++i) {
          const double *a = blk.node(i, 0, k), *e = blk.node(i, 0, k + 1);
          for (int s = 0; s < 20; ++s) {
            const double y = s * (b - 0.12 * c) / 19.0;
            if (y < a[1] || y > e[1] || e[1] <= a[1]) continue;
            const double f = (y - a[1]) / (e[1] - a[1]);
            const double x = a[0] + f * (e[0] - a[0]), z = a[2] + f * (e[2] - a[2]);
            worst =
                std::max(worst, std::abs(std::abs(z) - c * mesh::naca00_half_thickness(x / c, t)));
            hit.insert(s);
          }
        }
    }
  return int(hit.size());
}

}  // namespace

TEST_CASE("C-O wing grid: NACA 0012 to the tip, flat tip face, watertight, area and volume",
          "[unit][verification]") {
  const auto spec = mesh::wing_grid_spec(mesh::WingLevel::Coarse, mesh::WingTopology::CO);
  const auto mb = mesh::make_wing_grid(spec);
  REQUIRE_NOTHROW(mesh::validate_topology(mb, "C-O coarse"));
  const double c = spec.chord, b = spec.semi_span;
  // 20 stations from the root to 0.12 c from the tip on the section to 1e-4 c (the nodes of
  // every station, the tip edge's included, lie on it to round-off).
  double worst = 0.0;
  CHECK(station_deviation(mb, 0.12, c, b, worst) == 20);
  CHECK(worst < 1e-4 * c);
  CHECK(mesh::naca_section_deviation(mb, 0.12, c, b * (1.0 - 1e-12)) < 1e-12 * c);
  // The tip face: every wall node at y = b lies inside the section (|z| <= y_t), and it is flat.
  int tip_nodes = 0;
  for (const auto& blk : mb.blocks)
    for (const auto& p : blk.patches)
      if (p.kind == mesh::BcKind::Wall)
        for (int k = p.range.lo[2]; k <= p.range.hi[2]; ++k)
          for (int i = p.range.lo[0]; i <= p.range.hi[0]; ++i) {
            const double* x = blk.node(i, 0, k);
            CHECK(x[1] <= b * (1.0 + 1e-14));
            if (x[1] < b * (1.0 - 1e-14)) continue;
            ++tip_nodes;
            CHECK(std::abs(x[2]) <= c * mesh::naca00_half_thickness(x[0] / c, 0.12) + 1e-14);
          }
  CHECK(tip_nodes > 2 * spec.n_section * spec.n_tip);
  // Watertight with the symmetry plane; the exact prism with its flat tip: volume A c^2 b, wall
  // area P c b + A c^2 (the tip face), within 0.5 % (the faceted wall is slightly smaller).
  const auto g = mesh::wall_geometry(mb, 0.0, 1e-12);
  CHECK(g.open_edges == 0);
  const double area = section_area(0.12), perimeter = section_perimeter(0.12);
  double polyline = 0.0;  // the quadrature against a fine polygon (uniform in s = sqrt(x))
  for (int q = 1; q <= 100000; ++q) {
    const double s0 = (q - 1) / 1e5, s1 = q / 1e5;
    polyline += 2.0 * std::hypot(s1 * s1 - s0 * s0, mesh::naca00_half_thickness(s1 * s1, 0.12) -
                                                        mesh::naca00_half_thickness(s0 * s0, 0.12));
  }
  CHECK(perimeter == Approx(polyline).epsilon(1e-7));
  INFO("volume " << g.volume << " exact " << area * c * c * b << ", area " << g.area << " exact "
                 << perimeter * c * b + area * c * c);
  CHECK(g.volume == Approx(area * c * c * b).epsilon(5e-3));
  CHECK(g.area == Approx(perimeter * c * b + area * c * c).epsilon(5e-3));
  // Not vacuous: the C-H grid's capped tip has 3 % less volume.
  const auto ch =
      mesh::wall_geometry(mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Coarse)));
  CHECK(ch.volume < 0.97 * area * c * c * b);
}

TEST_CASE("C-O wing grid: the tip wraps in j, the plane beyond the tip a cut onto itself",
          "[unit]") {
  const auto spec = mesh::wing_grid_spec(mesh::WingLevel::Coarse, mesh::WingTopology::CO);
  const auto mb = mesh::make_wing_grid(spec);
  int wall_faces_not_j0 = 0, kmax_cuts = 0;
  double sym_y = 0.0;
  for (const auto& blk : mb.blocks) {
    for (const auto& p : blk.patches) {
      if (p.kind == mesh::BcKind::Wall && p.face != mesh::Face::JMin) ++wall_faces_not_j0;
      if (p.kind == mesh::BcKind::Symmetry)
        sym_y = std::max(sym_y, std::abs(blk.node(p.range.lo[0], p.range.lo[1], 0)[1]));
    }
    for (const auto& itf : blk.interfaces)
      if (itf.face == mesh::Face::KMax && itf.donor_face == mesh::Face::KMax) {
        ++kmax_cuts;
        // The cut lies in the plane z = 0 outboard of the tip.
        const double* x = blk.node(itf.range.lo[0], itf.range.lo[1], itf.range.lo[2]);
        CHECK(x[2] == 0.0);
        CHECK(x[1] >= spec.semi_span);
      }
  }
  CHECK(wall_faces_not_j0 == 0);
  CHECK(kmax_cuts >= 4);
  CHECK(sym_y == 0.0);
  // One zone's worth of cells: i x j x (span + tip).
  CHECK(mb.num_cells() ==
        long(2 * (spec.n_section + spec.n_wake)) * spec.n_normal * (spec.n_span + spec.n_tip));
}

namespace {

void check_quality(mesh::WingLevel level, double inboard_limit) {
  const auto spec = mesh::wing_grid_spec(level, mesh::WingTopology::CO);
  const auto mb = mesh::make_wing_grid(spec);
  const auto q = mesh::grid_quality(mb);
  INFO(mesh::wing_level_name(level) << "\n" << q.report(mb));
  CHECK(q.min_volume > 0.0);
  CHECK(q.min_wall_orthogonality >= 0.85);  // wall-normal lines within 32 degrees
  CHECK(q.max_first_cell <= 5e-4 * spec.chord);
  // Inboard of the tip the neighbour ratios are those of a smooth grid; at the tip face's fold
  // and trailing-edge corners (wing_co_grid.hpp) they are not: bounded there.
  const auto in = mesh::grid_quality(mb, [&](const mesh::Block& b, const mesh::Ijk& c) {
    return mesh::co_inboard_cell(spec, b, c);
  });
  for (int d = 0; d < 3; ++d) CHECK(in.max_stretching[d] <= inboard_limit);
  CHECK(q.max_stretching_any() < 1.9);
}

}  // namespace

TEST_CASE("C-O wing grid: quality of the coarse and medium levels", "[unit][verification]") {
  check_quality(mesh::WingLevel::Coarse, 1.30);
  check_quality(mesh::WingLevel::Medium, 1.25);
}

TEST_CASE("C-O wing grid: quality of the paper and fine levels", "[.long]") {
  check_quality(mesh::WingLevel::Paper, 1.25);
  check_quality(mesh::WingLevel::Fine, 1.25);
}

TEST_CASE("C-O wing grid levels: one family", "[unit]") {
  // Cells per direction x ~1.26 per level (cells x 2), coarse <= 100k, paper within 10 % of
  // Cho et al.'s 389,400.
  long cells[4];
  int n[4][3];
  for (int l = 0; l < 4; ++l) {
    const auto s = mesh::wing_co_grid_spec(mesh::WingLevel(l));
    n[l][0] = 2 * (s.n_section + s.n_wake), n[l][1] = s.n_normal, n[l][2] = s.n_span + s.n_tip;
    cells[l] = long(n[l][0]) * n[l][1] * n[l][2];
    // The same geometry on every level.
    CHECK(s.map_centre == mesh::wing_co_grid_spec(mesh::WingLevel::Coarse).map_centre);
    CHECK(s.tip_te_length == mesh::wing_co_grid_spec(mesh::WingLevel::Coarse).tip_te_length);
  }
  CHECK(cells[0] <= 100000);
  CHECK(std::abs(cells[2] - 389400.0) < 0.1 * 389400.0);
  for (int l = 1; l < 4; ++l)
    for (int d = 0; d < 3; ++d) CHECK(double(n[l][d]) / n[l - 1][d] == Approx(1.26).epsilon(0.04));
}

TEST_CASE("C-O wing grid: RBF deformation by the flexible wing's largest deflection",
          "[verification]") {
  // Heathcote k = 1.82: tip 1.8 z0 (z0 = 17.5 mm) with 5 degrees of twist; the tip face moves
  // rigidly with the outermost section (the shape is clamped at y = b). No folded cell.
  for (auto level : {mesh::WingLevel::Coarse, mesh::WingLevel::Medium}) {
    const auto ref = mesh::make_wing_grid(mesh::wing_grid_spec(level, mesh::WingTopology::CO));
    mesh::DeformOptions o;
    o.support_radius = 0.5;
    o.tolerance = 1e-3;
    mesh::GridDeformer def(ref, o);
    test::WingBending shape;
    shape.tip_deflection = 1.8 * 0.0175;
    shape.tip_twist = 5.0 * M_PI / 180.0;
    auto out = ref;
    REQUIRE_NOTHROW(def.deform(shape.on(def.wall_points()), out));
    const double ratio = mesh::min_volume_ratio(out, ref);
    INFO(mesh::wing_level_name(level) << ": min volume ratio " << ratio);
    CHECK(ratio > 0.5);
  }
}

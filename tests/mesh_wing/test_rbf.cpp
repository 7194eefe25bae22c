// RBF mesh deformation: Wendland C2, greedy centre selection, symmetry plane, wall tolerance,
// and a large deformation of the medium wing grid.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "mesh/box_grid.hpp"
#include "mesh/deform.hpp"
#include "mesh/error.hpp"
#include "mesh/quality.hpp"
#include "mesh/rbf.hpp"
#include "mesh/wing_grid.hpp"
#include "tests/mesh_wing/wing_shapes.hpp"

using namespace flapwing;
using Catch::Matchers::Contains;
using mesh::Vec3;

namespace {

// Points on a wavy sheet above the plane y = 0, with a smooth displacement.
std::vector<Vec3> sheet(int n) {
  std::vector<Vec3> p;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double u = double(a) / (n - 1), v = double(b) / (n - 1);
      p.push_back({u, 0.05 + 0.6 * v, 0.05 * std::sin(3 * u + v)});
    }
  return p;
}
Vec3 smooth_displacement(const Vec3& x) {
  return {0.02 * x[1] * x[1], 0.03 * std::sin(2 * x[0]), 0.1 * x[1] * x[1] * (1 + x[0])};
}

}  // namespace

TEST_CASE("rbf: Wendland C2 values and smoothness", "[unit]") {
  const mesh::WendlandC2 phi{2.0};
  CHECK(phi(0.0) == 1.0);
  CHECK(phi(2.0) == 0.0);
  CHECK(phi(3.0) == 0.0);
  CHECK(phi(1.0) == Approx(0.1875));  // (1/2)^4 (4/2 + 1) = 3/16
  // C2 at r = R: phi' and phi'' vanish there (one-sided differences ~ h^2 and h).
  const double h = 1e-3;
  CHECK(std::abs(phi(2.0 - h) - phi(2.0 - 2 * h)) < 1e-7);
}

TEST_CASE("rbf: greedy fit is exact at centres and within tolerance at every node", "[unit]") {
  const auto pts = sheet(25);
  std::vector<Vec3> d;
  for (const auto& p : pts) d.push_back(smooth_displacement(p));
  mesh::RbfOptions o;
  o.support_radius = 1.5;
  o.tolerance = 1e-3;
  mesh::RbfInterpolant rbf(pts, o);
  const auto st = rbf.fit(d);
  INFO("centres " << st.centres << ", max error " << st.max_error);
  CHECK(st.centres < int(pts.size()) / 2);  // data reduction
  CHECK(st.max_error <= o.tolerance * st.max_displacement);
  double at_centres = 0.0, everywhere = 0.0;
  for (int c : rbf.centres()) {
    const Vec3 s = rbf.evaluate(pts[c]);
    for (int q = 0; q < 3; ++q) at_centres = std::max(at_centres, std::abs(s[q] - d[c][q]));
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 s = rbf.evaluate(pts[i]);
    everywhere = std::max(everywhere, std::hypot(s[0] - d[i][0], s[1] - d[i][1], s[2] - d[i][2]));
  }
  CHECK(at_centres < 1e-12 * st.max_displacement);
  CHECK(everywhere <= o.tolerance * st.max_displacement);
  // Compact support: nothing moves farther than R from every centre.
  CHECK(rbf.evaluate({0.5, 0.3, 1.6}) == Vec3{0.0, 0.0, 0.0});
  // Refit with a scaled displacement: the centres are kept (linear in d).
  for (auto& v : d) v = {2 * v[0], 2 * v[1], 2 * v[2]};
  const auto st2 = rbf.fit(d);
  CHECK_FALSE(st2.reselected);
  CHECK(st2.centres == st.centres);
}

TEST_CASE("rbf: mirror images keep the symmetry plane", "[unit]") {
  const auto pts = sheet(15);
  std::vector<Vec3> d;
  for (const auto& p : pts) d.push_back(smooth_displacement(p));
  mesh::RbfOptions o;
  o.support_radius = 1.0;
  o.tolerance = 1e-3;
  o.symmetry = mesh::SymmetryPlane{};
  mesh::RbfInterpolant rbf(pts, o);
  rbf.fit(d);
  std::mt19937 g(3);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int n = 0; n < 50; ++n) {
    const Vec3 x{u(g), 0.0, 0.3 * u(g)};
    const Vec3 s = rbf.evaluate(x);
    CHECK(std::abs(s[1]) < 1e-15);  // odd normal part vanishes on the plane
    const Vec3 y{x[0], 0.3 * u(g), x[2]}, ym{y[0], -y[1], y[2]};
    const Vec3 a = rbf.evaluate(y), b = rbf.evaluate(ym);  // mirror symmetric field
    CHECK(a[0] == Approx(b[0]).margin(1e-15));
    CHECK(a[1] == Approx(-b[1]).margin(1e-15));
    CHECK(a[2] == Approx(b[2]).margin(1e-15));
  }
}

TEST_CASE("deform: 1 c tip deflection and 10 deg twist on the medium wing grid", "[verification]") {
  // Acceptance: every cell stays positive; the wall is within the tolerance.
  const auto ref = mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Medium));
  mesh::DeformOptions o;
  o.support_radius = 0.5;  // 5 c
  o.tolerance = 1e-3;
  mesh::GridDeformer def(ref, o);
  // Unique wall nodes: 2 n_section per station (closed trailing edge), n_section + 1 at the
  // tip, where the upper and lower surfaces meet.
  const auto spec = mesh::wing_grid_spec(mesh::WingLevel::Medium);
  CHECK(def.wall_points().size() ==
        std::size_t(spec.n_span * 2 * spec.n_section + spec.n_section + 1));
  const test::WingBending shape;
  const auto d = shape.on(def.wall_points());
  auto out = ref;
  mesh::DeformStats st;
  REQUIRE_NOTHROW(st = def.deform(d, out));
  const double ratio = mesh::min_volume_ratio(out, ref);
  WARN("medium grid: " << def.wall_points().size() << " wall nodes, " << st.fit.centres
                       << " centres, wall error " << st.fit.max_error / st.fit.max_displacement
                       << " of max |d|, min volume ratio " << ratio << ", fit " << st.seconds_fit
                       << " s, evaluate " << st.seconds_evaluate << " s");
  CHECK(ratio > 0.0);
  CHECK(st.farfield_clipped == 0);
  CHECK(st.fit.max_error <= 1e-3 * st.fit.max_displacement);
  double at_centres = 0.0;
  for (int c : def.interpolant().centres()) {
    const Vec3 s = def.interpolant().evaluate(def.wall_points()[c]);
    for (int q = 0; q < 3; ++q) at_centres = std::max(at_centres, std::abs(s[q] - d[c][q]));
  }
  CHECK(at_centres < 1e-12 * st.fit.max_displacement);
  // Wall nodes of the deformed grid against the prescribed displacement; far field fixed;
  // symmetry nodes in y = 0.
  double wall_err = 0.0, far_moved = 0.0, sym_y = 0.0;
  for (std::size_t n = 0; n < ref.blocks.size(); ++n) {
    const auto &a = ref.blocks[n], &b = out.blocks[n];
    for (const auto& p : a.patches)
      for (int k = p.range.lo[2]; k <= p.range.hi[2]; ++k)
        for (int j = p.range.lo[1]; j <= p.range.hi[1]; ++j)
          for (int i = p.range.lo[0]; i <= p.range.hi[0]; ++i) {
            const double *x = a.node(i, j, k), *y = b.node(i, j, k);
            if (p.kind == mesh::BcKind::Wall) {
              const auto e = shape.displacement({x[0], x[1], x[2]});
              wall_err = std::max(
                  wall_err, std::hypot(y[0] - x[0] - e[0], y[1] - x[1] - e[1], y[2] - x[2] - e[2]));
            }
            if (p.kind == mesh::BcKind::Farfield)
              far_moved = std::max(
                  {far_moved, std::abs(y[0] - x[0]), std::abs(y[1] - x[1]), std::abs(y[2] - x[2])});
            if (p.kind == mesh::BcKind::Symmetry) sym_y = std::max(sym_y, std::abs(y[1]));
          }
  }
  CHECK(wall_err <= 1e-3 * st.fit.max_displacement * (1 + 1e-9));
  CHECK(far_moved == 0.0);
  CHECK(sym_y == 0.0);
}

TEST_CASE("deform: a folded cell stops the run naming block and cell", "[unit]") {
  const auto ref = mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Coarse));
  mesh::DeformOptions o;
  o.support_radius = 0.02;  // far too small for the displacement: the wall runs into its cells
  mesh::GridDeformer def(ref, o);
  std::vector<Vec3> d(def.wall_points().size(), Vec3{0.0, 0.0, 0.05});
  auto out = ref;
  CHECK_THROWS_MATCHES(def.deform(d, out, "at step 3"), RunError,
                       Catch::Matchers::Predicate<RunError>([](const RunError& e) {
                         const std::string m = e.what();
                         return m.find("at step 3") != std::string::npos &&
                                m.find("block '") != std::string::npos &&
                                m.find("cell (") != std::string::npos;
                       }));
}

TEST_CASE("deform: transfinite interpolation inside blocks", "[unit]") {
  // Reference: the Boolean-sum TFI reproduces every function trilinear in the arc-length
  // parameters, e.g. a trilinear function of x, y, z on a stretched box (Gordon & Hall 1973).
  mesh::BoxGridSpec s;
  s.hi = {2.0, 1.0, 0.5};
  s.cells = {9, 7, 5};
  s.stretch = {1.1, 0.9, 1.2};
  const auto box = mesh::make_box_grid(s);
  const auto& b = box.blocks[0];
  const auto p = mesh::tfi_parameters(b);
  auto f = [](const double* x, int c) {
    return 0.3 + (c + 1) * x[0] - x[1] + 2 * x[2] + x[0] * x[1] * x[2] - c * x[1] * x[2];
  };
  std::vector<double> field(b.xyz.size(), 1e9);  // interior garbage, faces exact
  mesh::for_face_nodes(b.cells, [&](long q) {
    for (int c = 0; c < 3; ++c) field[3 * q + c] = f(&b.xyz[3 * q], c);
  });
  mesh::tfi_fill(p, field);
  double err = 0.0;
  for (long q = 0; q < b.num_nodes(); ++q)
    for (int c = 0; c < 3; ++c)
      err = std::max(err, std::abs(field[3 * q + c] - f(&b.xyz[3 * q], c)));
  CHECK(err < 1e-13);
  // RBF on the faces + TFI inside deforms the medium wing grid validly for a moderate bending.
  const auto ref = mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Medium));
  mesh::DeformOptions o;
  o.interior = mesh::DeformOptions::Interior::Tfi;
  mesh::GridDeformer def(ref, o);
  test::WingBending shape;
  shape.tip_deflection = 0.03;
  shape.tip_twist = 0.05;
  auto out = ref;
  REQUIRE_NOTHROW(def.deform(shape.on(def.wall_points()), out));
  CHECK(mesh::min_volume_ratio(out, ref) > 0.5);
}

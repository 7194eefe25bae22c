// mesh::wall_geometry and mesh::naca_section_deviation: what the wall of a grid encloses.
#include <catch2/catch.hpp>
#include <cmath>

#include "mesh/box_grid.hpp"
#include "mesh/naca.hpp"
#include "mesh/wall_geometry.hpp"
#include "mesh/wing_grid.hpp"

using namespace flapwing;

namespace {

mesh::BoxGridSpec walled_box() {
  mesh::BoxGridSpec s;
  s.lo = {0.0, 0.0, -0.5};
  s.hi = {2.0, 1.0, 1.0};
  s.cells = {8, 6, 4};
  s.blocks = {2, 3, 2};
  s.stretch = {1.0, 1.2, 1.1};
  for (auto& bc : s.bc) bc = {mesh::BcKind::Wall, "wall"};
  // Every interface orientation: the blocks' axes permuted and flipped.
  s.orientation = [](int bi, int bj, int bk) {
    return (bi + bj + bk) % 2 ? mesh::Transform{{-2, 3, -1}} : mesh::Transform{{1, 2, 3}};
  };
  return s;
}

}  // namespace

TEST_CASE("the walls of a closed box: area, enclosed volume, watertight", "[wall_geometry]") {
  const auto g = mesh::wall_geometry(mesh::make_box_grid(walled_box()));
  // 2 x 1 x 1.5 box: surface 2 (2 + 3 + 1.5) = 13, volume 3; the solid lies outside (V < 0).
  CHECK(g.area == Approx(13.0).epsilon(1e-12));
  CHECK(g.volume == Approx(-3.0).epsilon(1e-12));
  CHECK(g.open_edges == 0);
  CHECK(g.faces == 2 * (8 * 6 + 6 * 4 + 8 * 4));
}

TEST_CASE("an open box has open edges unless they lie on the symmetry plane", "[wall_geometry]") {
  auto s = walled_box();
  s.bc[int(mesh::Face::JMin)] = {mesh::BcKind::Symmetry, "symmetry"};  // the plane y = 0
  const auto g = mesh::wall_geometry(mesh::make_box_grid(s));
  CHECK(g.open_edges == 0);
  CHECK(g.volume == Approx(-3.0).epsilon(1e-12));  // the plane adds nothing about x_0 on it
  s.bc[int(mesh::Face::JMax)] = {mesh::BcKind::Farfield, "farfield"};  // the plane y = 1 opens
  CHECK(mesh::wall_geometry(mesh::make_box_grid(s)).open_edges == 2 * (8 + 4));
}

TEST_CASE("the wing grid's wall: the NACA 0012 prism thinned over its tip cap", "[wall_geometry]") {
  const auto spec = mesh::wing_grid_spec(mesh::WingLevel::Medium);
  const auto mb = mesh::make_wing_grid(spec);
  const double c = spec.chord, b = spec.semi_span, L = spec.tip_length * c;
  // Section area of the closed-trailing-edge NACA 0012, 2 int_0^1 y_t dx = 10 t (0.2969 2/3 -
  // 0.1260/2 - 0.3516/3 + 0.2843/4 - 0.1036/5) c^2 (mesh/naca.hpp); the cap scales the section
  // by cos(pi eta / 2), so the wing's volume is A (b - L + 2 L / pi).
  const double area =
      10.0 * 0.12 *
      (0.2969 * 2.0 / 3.0 - 0.1260 / 2.0 - 0.3516 / 3.0 + 0.2843 / 4.0 - 0.1036 / 5.0) * c * c;
  const auto g = mesh::wall_geometry(mb, 0.0, 1e-12);
  CHECK(g.volume == Approx(area * (b - L + 2.0 * L / M_PI)).epsilon(5e-3));
  CHECK(g.volume < 0.97 * area * b);  // the cap takes 7 % of the prism
  // Root to tip the wall closes on the symmetry plane and onto itself at the tip.
  CHECK(g.open_edges == 0);
  // Inboard of the cap every wall node lies on the section; at the tip the section is the chord
  // line, so the deviation there is the section's half thickness, 0.06 c at x = 0.3 c.
  CHECK(mesh::naca_section_deviation(mb, 0.12, c, b - L - 1e-9) < 1e-12 * c);
  CHECK(mesh::naca_section_deviation(mb, 0.12, c, b) ==
        Approx(c * mesh::naca00_half_thickness(0.3, 0.12)).epsilon(0.01));
}

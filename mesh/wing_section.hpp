#pragma once
// One spanwise station of the wing C-grid (see wing_grid.hpp): nodes (x, z) in chords, leading
// edge at the origin, built in the parabolic plane zeta with z = zeta^2 + x0.
#include <array>
#include <complex>
#include <vector>

namespace flapwing::mesh {

struct SectionSpec {
  double thickness = 0.12;  // t/c
  double scale = 1.0;       // thickness factor tau in [0, 1] (0: the chord line)
  double height = 4.0;      // H: far field at |z - x0| >= H^2
  double first_cell = 5e-4;
  // Chordwise spacing / c at the leading edge (arc length) and at the trailing edge of the
  // full-thickness section (scale 1); every station takes the same distribution of Re zeta
  // away from the wall (wing_grid.hpp: the leading-edge fold).
  double le_spacing = 0.01, te_spacing = 0.03;
  double wake_growth = 4.0;  // wake-cut first cell at the outflow / first_cell
  // Height (in zeta) over which a grid line turns from its wall node to its far-field Re zeta,
  // per first zeta spacing at the leading edge (wing_grid.hpp: the leading-edge fold).
  double fold_blend = 0.75;
  int n_section = 16, n_wake = 12, n_normal = 52;
  // Centre x0 / c of the map z = zeta^2 + x0 on the chord line; < 0: half the leading-edge
  // radius times scale^2 (the C-H stations). The C-O grid takes a larger one (wing_co_grid.hpp).
  double x0 = -1.0;
  // Replace the first wall spacings by one geometric progression from the leading edge (needed
  // where the section thins to the chord line, wing_grid.hpp: the leading-edge fold); the C-O
  // grid, with the full section everywhere, keeps the conformal spacings.
  bool smooth_leading_edge = true;
};

// One grid line of the upper half of a station, from wall node m to the far field, in the zeta
// plane: zeta(t) = (X(t), Im zeta_wall + t), t the height above the wall node (wing_section.cpp),
// sampled densely with its physical arc length.
struct SectionLine {
  std::vector<double> t, arc;
  double xi_wall = 0, xi_far = 0, eta_wall = 0, tilt = 0, decay = 1, blend = 1, normal = 1;
  std::complex<double> at(double tt) const;
  std::complex<double> at_arc(double s) const;  // the point at physical arc length s
};

// The lines of the upper half of a station (m = 0 at the leading edge, n_section at the trailing
// edge, n_section + n_wake at the outflow) with the first cell of each (wall or wake cut).
struct SectionLines {
  double x0 = 0.0;
  int n_section = 0, n_wake = 0;
  std::vector<SectionLine> lines;
  std::vector<double> x_wall;  // physical x of the wall (or wake-cut) node of each line
  std::vector<double> first;   // first cell height along each line
  double length(int m) const { return lines[std::size_t(m)].arc.back(); }
  // Physical (x, z) of the upper side at arc length s along line m (s <= 0: the wall node, exact
  // on the wake cut; s >= length: the far-field end).
  std::array<double, 2> point(int m, double s) const;
};

SectionLines make_section_lines(const SectionSpec& spec);

struct SectionGrid {
  int ni = 0, nj = 0;                     // cells: ni = 2 (n_section + n_wake)
  std::vector<std::array<double, 2>> xz;  // (ni + 1) (nj + 1) nodes, i fastest
  const std::array<double, 2>& at(int i, int j) const { return xz[std::size_t(j) * (ni + 1) + i]; }
};

SectionGrid make_section_grid(const SectionSpec& spec);

}  // namespace flapwing::mesh

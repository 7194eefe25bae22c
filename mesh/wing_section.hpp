#pragma once
// One spanwise station of the wing C-grid (see wing_grid.hpp): nodes (x, z) in chords, leading
// edge at the origin, built in the parabolic plane zeta with z = zeta^2 + x0.
#include <array>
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
};

struct SectionGrid {
  int ni = 0, nj = 0;                     // cells: ni = 2 (n_section + n_wake)
  std::vector<std::array<double, 2>> xz;  // (ni + 1) (nj + 1) nodes, i fastest
  const std::array<double, 2>& at(int i, int j) const { return xz[std::size_t(j) * (ni + 1) + i]; }
};

SectionGrid make_section_grid(const SectionSpec& spec);

}  // namespace flapwing::mesh

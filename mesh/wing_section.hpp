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
  double te_clustering = 0.8;
  double wake_growth = 0.05;
  int n_section = 16, n_wake = 12, n_normal = 52;
};

struct SectionGrid {
  int ni = 0, nj = 0;                     // cells: ni = 2 (n_section + n_wake)
  std::vector<std::array<double, 2>> xz;  // (ni + 1) (nj + 1) nodes, i fastest
  const std::array<double, 2>& at(int i, int j) const { return xz[std::size_t(j) * (ni + 1) + i]; }
};

SectionGrid make_section_grid(const SectionSpec& spec);

}  // namespace flapwing::mesh

#pragma once
// Geometry of the wall of a grid, for checking that a grid carries the body it should: wall
// area, the volume the wall encloses together with the symmetry plane, watertightness, and the
// deviation of a wing's sections from their NACA 00xx shape.
#include <array>

#include "mesh/block.hpp"

namespace flapwing::mesh {

struct WallGeometry {
  long faces = 0;     // wall faces (patches of kind Wall)
  double area = 0.0;  // sum of their areas
  // Volume of the solid bounded by the wall and the symmetry plane y = symmetry_y, by the
  // divergence theorem V = 1/3 sum_f (x_f - x_0) . n_f A_f with n_f pointing out of the solid
  // (out of the wall, into the fluid) and x_0 on the symmetry plane, whose own faces then add
  // nothing. A solid that encloses the fluid (the walls of a closed box) has V < 0.
  double volume = 0.0;
  // Edges of wall faces that no other wall face shares and that do not lie on the symmetry
  // plane: 0 for a closed (watertight) wall.
  long open_edges = 0;
};

// Coordinates are compared to `tolerance` (absolute) to match the edges of neighbouring blocks.
WallGeometry wall_geometry(const MultiBlock& mb, double symmetry_y = 0.0, double tolerance = 1e-10);

// Max over the wall nodes with 0 <= y <= y_max (and chordwise position in [x_le, x_le + chord])
// of | |z - z_c| - chord * y_t((x - x_le) / chord) |: the distance of the wall from a NACA 00xx
// section of thickness t (mesh/naca.hpp) with its chord line at z = z_c, in grid units.
double naca_section_deviation(const MultiBlock& mb, double thickness, double chord, double y_max,
                              double x_le = 0.0, double z_c = 0.0);

}  // namespace flapwing::mesh

#pragma once
// Multiblock C-H grids around a rectangular wing with a NACA 00xx section (issue 5).
//
// Axes: x downstream (chord), y spanwise (root symmetry plane y = 0, tip at y = b), z up (the
// plunge direction). Topology (one C-H zone cut into blocks):
//  - in every spanwise station y = const a C-grid wraps the section and its wake: index i runs
//    from the upper outflow boundary along the upper side of the wake cut, round the section
//    from the trailing edge over the upper surface past the leading edge back to the trailing
//    edge, and along the lower side of the wake cut to the lower outflow boundary (so that
//    (i, j, k) is right-handed); j runs from the wall (or the cut) to the far field.
//  - k runs from the root (y = 0) to the tip (y = b) and on to the spanwise far field
//    (y = b + R). The tip is rounded: the section thickness falls as sqrt(1 - eta^2) over the
//    last `tip_length` of the span and is zero at y = b; beyond the tip the section is the
//    chord line, so there the whole j = 0 face is a 1-to-1 cut onto itself (like the wake).
//    No hole, no tip block, no zero-volume cell.
//  - Each station is built by the conformal map z = zeta^2 + x0 (parabolic coordinates, the
//    classical conformal C-grid construction; Thompson, Warsi & Mastin, Numerical Grid
//    Generation, 1985, on conformal maps): x0 lies inside the leading edge (half the
//    leading-edge radius), so the section plus wake unfold to a low bump over the real zeta
//    axis; lines Im zeta = const are the C-lines, lines of constant i are vertical in zeta
//    (parabolas in z), tilted at the wall to leave it along the normal; the map keeps angles,
//    so the grid is orthogonal away from the wall too.
//  - Far field: the zeta rectangle |Re| <= H, Im <= H maps to points at |z - x0| >= H^2, so
//    H^2 = 1 + R/c puts the far field at least R from every point of the wing (16 c upstream,
//    15 c behind the trailing edge and beyond the tip for R = 15 c).
//  - Clustering: first cell 5e-4 c at the wall (laminar Re = 30,000: y+ about 0.8 at
//    mid-chord, about 2 near the leading edge; 9 cells inside the Blasius layer at x = 0.1 c and
//    15 at the trailing edge), geometric growth along each wall-normal line (ratio 1.12-1.19 by
//    level); wake cut: first cell growing linearly from 5e-4 c at the trailing edge, streamwise
//    spacing geometric from the trailing-edge spacing (wake refinement); spanwise geometric
//    from `tip_spacing` at the tip towards the root and the spanwise far field.
//  - Blocks: cuts at both trailing edges and the leading edge (4 in i), at the tip (and
//    optionally mid-span) in k, optionally mid-way in j.
//  - Levels (i x j x k_span + k_outboard): coarse 56 x 54 x (5 + 4) = 27,216 cells, 8 blocks;
//    medium 88 x 52 x (12 + 10) = 100,672, 8 blocks; paper 152 x 52 x (24 + 25) = 387,296,
//    16 blocks; fine 208 x 72 x (42 + 38) = 1,198,080, 24 blocks.
#include <string>

#include "mesh/block.hpp"

namespace flapwing::mesh {

enum class WingLevel { Coarse, Medium, Paper, Fine };
WingLevel wing_level_from_name(const std::string& name);  // "coarse", ...; InputError else
const char* wing_level_name(WingLevel level);

struct WingGridSpec {
  double thickness = 0.12;   // t/c of the NACA 00xx section
  double chord = 0.1;        // c, m (Heathcote 2008)
  double semi_span = 0.3;    // b, m
  double far_field = 15.0;   // R / c: distance of the far field from the wing, >= 15
  double first_cell = 5e-4;  // wall-normal first cell height / c
  // Spanwise length of the rounded tip / c; 0: t, so that the tip section at the thickest
  // station is a 2:1 half ellipse (t/2 high, t long), which keeps the wall-normal grid lines of
  // the last stations nearer the wall normal than a round (t/2) tip.
  double tip_length = 0.0;
  double te_clustering = 0.8;  // 0: uniform in zeta along the section, 1: sine clustering
  double wake_growth = 0.05;   // wake-cut first cell = first_cell (1 + (x - c) / (growth c))
  // Cells: per side of the section (LE to TE), along each wake cut, wall to far field, along
  // the wing span and from the tip to the spanwise far field.
  int n_section = 16, n_wake = 12, n_normal = 54, n_span = 5, n_outboard = 4;
  double tip_spacing = 0.04;  // spanwise spacing at the tip / c (both sides)
  int span_blocks = 1;        // blocks along the wing span
  int normal_blocks = 1;      // blocks wall to far field
};

// The spec of a named resolution level (Heathcote chord and span): cells, wall nodes and the
// stretching each gives are listed in grid_quality's report and the issue-5 notes.
WingGridSpec wing_grid_spec(WingLevel level);

// Builds the grid; validate_topology passes on the result. Throws InputError on a bad spec.
MultiBlock make_wing_grid(const WingGridSpec& spec);

}  // namespace flapwing::mesh

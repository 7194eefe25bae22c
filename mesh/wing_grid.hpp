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
//    (y = b + R). The tip is closed by a cap: the section thickness falls as cos(pi eta / 2)
//    over the last `tip_length` (default 2 t) of the span and is zero at y = b; beyond the tip the
//    section is the chord line, so there the whole j = 0 face is a 1-to-1 cut onto itself (like the
//    wake). No hole, no tip block, no zero-volume cell.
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
//  - Clustering: first cell 5e-4 c at the wall (laminar Re = 30,000), geometric along each
//    wall-normal line; chordwise Vinokur two-sided distribution of Re zeta with the asked
//    leading- and trailing-edge spacings; wake: geometric in x from the trailing-edge spacing
//    (matched) to the outflow, wake-cut first cell growing smoothly with the line length to
//    wake_growth x first_cell; spanwise geometric from `tip_spacing` at the tip to the root and
//    to the spanwise far field.
//  - Blocks: cuts at both trailing edges and the leading edge (4 in i), at the tip (and
//    optionally mid-span) in k, optionally mid-way in j.
//  - Levels (i x j x (k_span + k_outboard); max stretching i/j/k measured within blocks and
//    across interfaces by grid_quality):
//      coarse 62 x 50 x (3 + 6) = 27,900 cells, 8 blocks, stretching 2.66 / 1.22 / 1.58
//      medium 80 x 50 x (8 + 17) = 100,000, 8 blocks, 2.81 / 1.22 / 1.17
//      paper 162 x 56 x (18 + 25) = 390,096, 16 blocks, 2.31 / 1.30 / 1.17
//      fine 328 x 64 x (26 + 31) = 1,196,544, 24 blocks, 1.55 / 1.26 / 1.17
//    Open (issue 5): the i and j maxima above 1.2 sit at the tip leading-edge line, where the
//    C-grid folds round the zero-thickness edge of the closed tip and of the cut beyond it (the
//    branch point of the conformal map: wall-row chordwise spacings grow like 1, 3, 5, ... in
//    x = zeta^2 while the rows off the wall need smooth spacing in zeta; both cannot hold), and
//    on the medium level also at the wall row of the full-section leading edge (1.50). Coarse:
//    with the first cell 5e-4 c and the far field 15 c, ratio 1.2 needs about 50 cells wall to
//    far field, 2 x 31 in i and at least 11 spanwise (1 c spacing on the wing); 25k cells leave
//    9 spanwise cells, hence k 1.58.
#include <string>

#include "mesh/block.hpp"

namespace flapwing::mesh {

enum class WingLevel { Coarse, Medium, Paper, Fine };
WingLevel wing_level_from_name(const std::string& name);  // "coarse", ...; InputError else
const char* wing_level_name(WingLevel level);

struct WingGridSpec {
  double thickness = 0.12;     // t/c of the NACA 00xx section
  double chord = 0.1;          // c, m (Heathcote 2008)
  double semi_span = 0.3;      // b, m
  double far_field = 15.0;     // R / c: distance of the far field from the wing, >= 15
  double first_cell = 4.8e-4;  // wall-normal first cell height / c
  // Spanwise length of the rounded tip / c; 0: t, so that the tip section at the thickest
  // station is a 2:1 half ellipse (t/2 high, t long), which keeps the wall-normal grid lines of
  // the last stations nearer the wall normal than a round (t/2) tip.
  double tip_length = 0.0;
  double le_spacing = 0.04;  // chordwise spacing / c at the leading edge (arc length)
  double te_spacing = 0.12;  // chordwise spacing / c at the trailing edge
  double wake_growth = 4.0;  // wake-cut first cell at the outflow / first_cell (smooth growth)
  // Cells: per side of the section (LE to TE), along each wake cut, wall to far field, along
  // the wing span and from the tip to the spanwise far field.
  int n_section = 14, n_wake = 18, n_normal = 52, n_span = 3, n_outboard = 9;
  double tip_spacing = 0.9;  // spanwise spacing at the tip / c (both sides)
  int span_blocks = 1;       // blocks along the wing span
  int normal_blocks = 1;     // blocks wall to far field
};

// The spec of a named resolution level (Heathcote chord and span): cells, wall nodes and the
// stretching each gives are listed in grid_quality's report and the issue-5 notes.
WingGridSpec wing_grid_spec(WingLevel level);

// Builds the grid; validate_topology passes on the result. Throws InputError on a bad spec.
MultiBlock make_wing_grid(const WingGridSpec& spec);

}  // namespace flapwing::mesh

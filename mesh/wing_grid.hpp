#pragma once
// Multiblock C-H grids around a rectangular wing with a NACA 00xx section.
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
//    over the last `tip_length` of the span (default 2 t = 0.24 c; coarse 1.2 c, medium 0.6 c,
//    paper and fine 0.36 c) and is zero at y = b; beyond the tip the
//    section is the chord line, so there the whole j = 0 face is a 1-to-1 cut onto itself (like the
//    wake). No hole, no tip block, no zero-volume cell.
//  - Each station is built by the conformal map z = zeta^2 + x0 (parabolic coordinates, the
//    classical conformal C-grid construction; Thompson, Warsi & Mastin, Numerical Grid
//    Generation, 1985, on conformal maps): x0 lies inside the leading edge (half the
//    leading-edge radius, x0 = 0 on the chord line), so the section plus wake unfold to a low
//    bump over the real zeta axis. Far from the wall the lines of constant i are the vertical
//    lines Re zeta = xi_far[m] (parabolas in z), xi_far a Vinokur two-sided distribution shared
//    by every station, so the grid is orthogonal there and the same in every station.
//  - The leading-edge fold. At the wall |dz/dzeta| = 2 |zeta| vanishes at the branch point
//    zeta = 0, which is the leading edge of the chord line at and beyond the tip: spacings
//    smooth in zeta there map to wall spacings 1, 3, 5, ... (x = xi^2), while the rows away
//    from the wall need spacings smooth in zeta; one set of vertical lines cannot serve both.
//    So (wing_section.cpp) the wall nodes take the arc lengths of the conformal ones with the
//    first few (the same number on every station) replaced by one geometric progression from
//    the leading edge, and each line moves from its wall node to xi_far[m] away from the wall:
//    Re zeta = xi_far + (xi_wall - xi_far) exp(-t / L) (1 + n t / L), t the height above the
//    wall in zeta, L = 0.75 times the first zeta spacing; n = sqrt(tau) (tau the thickness
//    factor), so on the wing (n = 1) lines leave the wall along its normal (tilted at the
//    wall as before) and at and beyond the tip (n = 0) they lean upstream from the start, which
//    spreads the turn of the first line round the fold over many rows (a turn within a few
//    rows makes the j lengths of the fold cells jump by up to 1 / cos 45 deg). Nodes sit at the
//    asked physical distances along each line (its arc length sampled densely). Chosen over a
//    separate O-type tip block because it keeps one C-H zone: the block splitting, families,
//    the 1-to-1 wake and outboard cuts, the partitioner, the RBF deformation and the solver
//    see the same topology as before. Price: at the tip's leading edge the wall lines are not
//    normal (min orthogonality 0.5-0.8 in the last wing cell there; > 0.9 inboard of the cap).
//  - Far field: the zeta rectangle |Re| <= H, Im <= H maps to points at |z - x0| >= H^2, so
//    H^2 = 1 + R/c puts the far field at least R from every point of the wing (16 c upstream,
//    15 c behind the trailing edge and beyond the tip for R = 15 c).
//  - Clustering: first cell 4.8e-4 c (fine 4.6e-4 c) along each wall-normal line, geometric to
//    the far field, so that the wall cells' V / A stays <= 5e-4 c everywhere (laminar
//    Re = 30,000: Blasius delta99 = 5 x / sqrt(Re_x) is 0.0065 c at x = 0.05 c, 7 cells, and
//    0.020 c at mid-chord, 13 cells); chordwise
//    Vinokur two-sided distribution with the asked leading- and trailing-edge spacings (its
//    zeta leading-edge spacing capped at 1.45 / n_section, binding on coarse only); wake:
//    geometric in x from the trailing-edge spacing (matched) to the outflow, wake-cut first
//    cell growing smoothly with the line length to wake_growth x first_cell; spanwise
//    geometric from `tip_spacing` at the tip to the root and to the spanwise far field.
//  - Blocks: cuts at both trailing edges and the leading edge (4 in i), at the tip (and
//    optionally mid-span) in k, optionally mid-way in j.
//  - Levels, as tools/flapwing-wing-grid reports them: cells = i x j x (k_span + k_outboard);
//    wall = wall nodes counted per block; LE = wall spacing at the leading edge of the root
//    station / c; stretching = max ratio of neighbouring face-to-face lengths within blocks and
//    across every interface (i / j / k); orth = min cos at the wall; AR = max aspect ratio.
//      coarse     77,064 = 78 x 52 x (6 + 13), 8 blocks, wall 294, LE 0.0170, tip 0.35 c,
//                 cap 1.2 c, stretching 1.197 / 1.194 / 1.182, orth 0.61, AR 5679
//      medium    151,424 = 104 x 52 x (10 + 18), 8 blocks, wall 682, LE 0.0099, tip 0.12 c,
//                 cap 0.6 c, stretching 1.195 / 1.194 / 1.198, orth 0.61, AR 5671
//      paper     390,096 = 162 x 56 x (18 + 25), 16 blocks, wall 1976, LE 0.0055, tip 0.05 c,
//                 cap 0.36 c, stretching 1.192 / 1.178 / 1.172, orth 0.57, AR 4873
//      fine    1,196,544 = 328 x 64 x (26 + 31), 24 blocks, wall 7224, LE 0.0019, tip 0.02 c,
//                 cap 0.36 c, stretching 1.165 / 1.158 / 1.169, orth 0.52, AR 4961
//    First cell (max V / A of the wall cells) 4.80e-4 c (fine 4.86e-4 c) on every level.
//    Generation: 0.03 / 0.04 / 0.09 / 0.34 s (grid only, one core of the shared machine).
//    Where the maxima sit (block, 1-based cell): coarse i wing_lower_span1 (1, 1, 6) and
//    medium i wing_upper_span1 (29, 1, 10), the wall cells at the leading edge of the last wing
//    layer, where the cap closes (see below); j next to them; k at the wake outflow. Paper i and
//    j at the tip's leading edge; fine i at the wake outflow, j in the fold beyond the tip. The
//    min orthogonality sits at the tip's leading edge on every level. Wall nodes: Cho et al.
//    (2016) give 29,000 "surface boundary nodes" for 389,400 cells; with a 15 c far field that
//    cannot be wall nodes alone (13 cells per wall node); the paper level has 33,922 boundary
//    nodes (all families, per block).
//    Why coarse has 77k cells, not "about 25k": with the first cell 5e-4 c, the far field 15 c
//    and every ratio < 1.2, the wall-normal direction needs >= 49 cells, each side of the
//    section and each wake cut ~20 (the leading edge must be ~0.017 c or finer: 0.032 c halved
//    the default case's thrust), so a spanwise layer has ~4,000 cells; spanwise the grid must
//    grow at <= 1.2 from the tip spacing to the 3 c root and the 15 c far field, and the
//    closing of the cap must span >= 3-4 spanwise cells (a cap closed within one cell gives
//    1.265 at the leading edge: the former 47,424-cell coarse level with a 0.24 c cap in a
//    0.9 c cell). 0.35 c tip spacing with a 1.2 c cap and 6 + 13 layers is the cheapest
//    combination found with every ratio < 1.2 (sweep over tip spacing 0.25-0.5 c, cap
//    0.8-1.8 c, 4-7 + 13-18 layers). Medium likewise: the cheapest with a 0.01 c leading edge
//    is 129,792 cells (0.2 c tip spacing, 1.0 c cap, 8 + 16), but its long cap costs 10 % of the
//    default case's thrust at t/T = 0.3 (0.440 against 0.487 with the 0.6 c cap of this level). The long cap thins the wing over its outer 40 % (thickness
//    x 0.71 at 0.6 c from the tip), which costs some thrust: it is the CI and quick-start grid;
//    medium and up are for numbers (examples/heathcote-flexible/README.md).
//    fold_blend (the turn of the lines round the leading-edge fold, in first zeta spacings):
//    0.75 on every level but coarse, whose 20 cells per side give 1.212 in the fold rows beyond
//    the tip with 0.75 and 1.193 with 0.5 (0.5 raises paper's i to 1.202).
//    Leading-edge spacing and thrust (default case, C_T at t/T = 0.3): 0.032 c 0.243, 0.017 c
//    0.335 (47k) / 0.345 (77k), 0.016 c 0.393 (117k), 0.0099 c 0.440 (130k, 1.0 c cap) / 0.487
//    (this medium), paper 0.547 (examples/heathcote-flexible/README.md).
#include <string>

#include "mesh/block.hpp"

namespace flapwing::mesh {

enum class WingLevel { Coarse, Medium, Paper, Fine };
// C-H: the tip closed by a thinned cap (above); C-O: the true section up to a flat tip face, the
// wall-normal index wrapping the tip (wing_co_grid.hpp).
enum class WingTopology { CH, CO };
WingTopology wing_topology_from_name(const std::string& name);  // "ch", "co"; InputError else
const char* wing_topology_name(WingTopology topology);
WingLevel wing_level_from_name(const std::string& name);  // "coarse", ...; InputError else
const char* wing_level_name(WingLevel level);

struct WingGridSpec {
  double thickness = 0.12;     // t/c of the NACA 00xx section
  double chord = 0.1;          // c, m (Heathcote 2008)
  double semi_span = 0.3;      // b, m
  double far_field = 15.0;     // R / c: distance of the far field from the wing, >= 15
  double first_cell = 4.8e-4;  // wall-normal first cell height / c
  // Spanwise length of the rounded tip / c; 0: 2 t. The levels take longer caps (see above):
  // spread over more stations, the closing changes the leading edge less from one station to
  // the next, which keeps the stretching there below 1.2.
  double tip_length = 0.0;
  double le_spacing = 0.04;  // chordwise spacing / c at the leading edge (arc length)
  double te_spacing = 0.12;  // chordwise spacing / c at the trailing edge
  double wake_growth = 4.0;  // wake-cut first cell at the outflow / first_cell (smooth growth)
  // Turn of the grid lines round the leading-edge fold, in first zeta spacings (wing_section.hpp);
  // shorter turns keep the coarse level's fold rows beyond the tip below 1.2.
  double fold_blend = 0.5;
  // Cells: per side of the section (LE to TE), along each wake cut, wall to far field, along
  // the wing span and from the tip to the spanwise far field.
  int n_section = 20, n_wake = 19, n_normal = 52, n_span = 6, n_outboard = 13;
  double tip_spacing = 0.35;  // spanwise spacing at the tip / c (both sides)
  int span_blocks = 1;        // blocks along the wing span
  int normal_blocks = 1;      // blocks wall to far field
  WingTopology topology = WingTopology::CH;
  // C-O only (wing_co_grid.hpp): cells on each half of the tip face (edge to chord line), the
  // centre x0 / c of the conformal map, the length / c of the tip face's trailing-edge line along
  // the chord line, the width of the fan round the tip edge per distance from it, and the
  // distance / c beyond which the fan widens no more (the side lines far from the tip stay in
  // their spanwise stations).
  int n_tip = 7;
  double map_centre = 0.02;
  double tip_te_length = 0.03;
  double fan_width = 2.0;
  double fan_reach = 0.5;
};

// The spec of a named resolution level (Heathcote chord and span): cells, wall nodes and the
// stretching each gives are listed in grid_quality's report and above.
WingGridSpec wing_grid_spec(WingLevel level);
// The same for a topology: the C-O levels form one family (wing_co_grid.hpp).
WingGridSpec wing_grid_spec(WingLevel level, WingTopology topology);

// Builds the grid of spec.topology; validate_topology passes on the result. Throws InputError
// on a bad spec.
MultiBlock make_wing_grid(const WingGridSpec& spec);

}  // namespace flapwing::mesh

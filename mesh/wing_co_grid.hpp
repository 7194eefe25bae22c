#pragma once
// C-O grid around a rectangular NACA 00xx wing with a flat tip face: the true section from the
// root to the tip, closed by the plane y = b; the wall-normal index j wraps the tip as it wraps
// the section, so the tip face is part of the j = 0 wall like the upper and lower surfaces.
//
// Parametric picture (one zone, cut into blocks like the C-H grid of wing_grid.hpp). The map
// z = zeta^2 + x0 (x + i z in a spanwise station, zeta = xi + i eta, Thompson, Warsi & Mastin,
// Numerical Grid Generation, 1985) unfolds the section and its wake onto the upper half zeta
// plane; with the same section at every station it is one map for the whole wing, so the wing
// is the bump prism 0 <= eta <= eta_w(xi), |xi| <= xi_te, y <= b, and the chord line and wake are
// eta = 0 folded xi <-> -xi. Index i runs round the section as in the C-H grid (one column of
// nodes per i, the upper side at i = half - m, its mirror image at half + m). In each column the
// (wall-normal, spanwise) plane is a 2-D C-grid round the corner of the tip:
//  - k runs along the wall: from the root (y = 0) up the side to the tip edge (k = n_span), then
//    over the tip face (y = b) from the edge to the chord line (k = n_span + n_tip). The tip
//    face's columns are straight segments from the wall node to a point of the chord line,
//    x_f = x0 + (1 - l_te - x0) s / s_te (s the wall arc length from the leading edge), so the
//    leading-edge column runs from the leading edge to x0 and the trailing-edge column along the
//    chord line from the trailing edge to 1 - l_te (`tip_te_length`).
//  - the face k = kmax is then the plane z = 0 outboard of the tip (y >= b): a 1-to-1 cut onto
//    itself, node (i, j, kmax) = (ni - i, j, kmax), Transform [-1, 2, -3]. The wake columns have no
//    tip face: their k-range beyond n_span runs along that plane (y from b to b + l_te), part of
//    the wake cut j = 0, which spans the whole k range.
//  - j: the lines of constant k lie on the curves at distance d from the wall in the (D, v)
//    plane of the column (D the physical arc length along the C-H grid line of the column from
//    its wall node, negative across the tip face; v = y - b; the plane is the developed surface
//    of the column, so lengths in it are physical): the side's parallel D = d, a quarter circle
//    of radius d round the tip edge, the tip face's parallel v = d. The wall node at arc position
//    sigma (root to chord line) sits on it at sigma + (pi d / 2) Phi(sigma), Phi the normalised
//    integral of exp(-|sigma - sigma_c| / lambda), lambda = w min(d, reach) (sigma_c the tip edge;
//    for wake columns the end of their k-range; w = `fan_width`, reach = `fan_reach`; one
//    reference tip face for all columns, so that neighbouring columns put a node at the same
//    angle round the tip): near the wall the circle is a short step at the edge and every line
//    leaves the wall along its normal (the edge's at 45 degrees); away from it the circle's
//    length spreads over the nodes within ~lambda of the edge, smoothly in k; beyond `reach` the
//    spread widens no more, so the side lines far from the tip keep their stations. The nodes
//    sit at geometric arc lengths along each line from first_cell (the wake cut's first cell
//    growing to wake_growth x first_cell as in the C-H grid); the far field (the end of each
//    line, >= 15 c from the wing) is the C-H grid's top eta = H, rounded over the tip.
// Spanwise: geometric from `tip_spacing` at the tip edge to the root; over the tip face geometric
// from the same spacing at the edge to the chord line. The map centre x0 = 0.02 c (not the C-H
// stations' half leading-edge radius, 0.0079 c) gives the tip face's leading-edge column (the
// chord line from the leading edge to x0) room for the tip spacing to continue over it; a larger
// x0 makes the cells at the fold thinner and the pseudo-time iteration slower (coarse level,
// rigid plunge, CFL 8: 0.01 c two decades in 61 iterations, 0.02 c 1.4 decades in 100, 0.04 c
// 0.6 in 150, 0.07 c 0.3 in 100; the C-H grid 18).
// Known defects of this single-zone topology (flapwing-wing-grid lists the cells): on the tip
// face the leading-edge column and the chord-line end of the tip face meet at x0 at 180 degrees
// (the fold of the map: a node shared by two cells only), as do the trailing-edge column (along
// the chord line) and that end at 1 - l_te; both corners continue outboard as lines of cells
// with a flat corner, and the cells next to them have neighbour ratios up to ~1.6 (i); behind the
// tip the wake columns' j = 0 face (y <= b + l_te) and the cut k = kmax lie in the same plane,
// so the cells along that line have a 180-degree corner (j and k ratios up to ~1.5).
// Levels (flapwing-wing-grid --topology co --level L --no-case; "inboard": k < n_span - 2):
//   level   cells                     blocks  LE c     stretching i/j/k all   inboard
//   coarse   97,680 = 74 x 44 x 30      8     0.0079   1.54 / 1.46 / 1.54     1.29 / 1.24 / 1.26
//   medium  196,460 = 94 x 55 x 38      8     0.0062   1.52 / 1.40 / 1.54     1.23 / 1.19 / 1.21
//   paper   389,760 = 116 x 70 x 48    16     0.0049   1.65 / 1.35 / 1.54     1.20 / 1.15 / 1.16
//   fine    781,440 = 148 x 88 x 60    24     0.0038   1.83 / 1.32 / 1.59     1.18 / 1.12 / 1.14
// On every level: min wall orthogonality 0.914, first cell 4.8 / 3.8 / 3.0 / 2.4 e-4 c, the
// section exact to round-off up to the tip, the wall watertight, its volume 0.996 / 0.998 /
// 0.999 / 0.999 of the prism's; cells with a face corner above 170 degrees 584 / 852 / 1240 /
// 1976 (the lines above); generation 0.1-0.8 s.
#include "mesh/wing_grid.hpp"

namespace flapwing::mesh {

// Shared by both wing topologies (mesh/wing_grid.cpp): a number as the messages print it, and
// the bounds every wing spec must meet (InputError "<label>: ..." naming the field and value).
std::string spec_number(double v);
void check_wing_spec_shared(const WingGridSpec& s, const std::string& label);

// The C-O levels: one family, every direction refined by ~1.26 (cells x ~2) per level, the same
// geometry and topology (the map centre, tip face columns and far field are level-independent).
WingGridSpec wing_co_grid_spec(WingLevel level);

MultiBlock make_wing_co_grid(const WingGridSpec& spec);

// Whether cell c of block b (a block of make_wing_co_grid(spec)) lies inboard of the tip, more
// than two spanwise cells from the tip edge (k < n_span - 2): the part of the grid away from the
// tip face and its fan, for the report of the quality there.
bool co_inboard_cell(const WingGridSpec& spec, const Block& b, const Ijk& c);

}  // namespace flapwing::mesh

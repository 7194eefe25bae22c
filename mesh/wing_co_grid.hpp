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
//  - j: the nodes of row j lie on the curve at distance d_j from the wall in the (D, v) plane of
//    the column (D the physical arc length along the C-H grid line of the column from its wall
//    node, negative across the tip face; v = y - b): the side's parallel D = d, a quarter circle
//    of radius d round the tip edge, the tip face's parallel v = d. A wall node at arc position
//    sigma (root to chord line) sits on it at sigma + (pi d / 2) Phi(sigma), Phi the normalised
//    integral of exp(-|sigma - sigma_c| / (w d)) (sigma_c the tip edge; for wake columns the end
//    of their k-range; w = `fan_width`): near the wall the quarter circle is a short step at the
//    edge and every line leaves the wall along its normal (the edge's line at 45 degrees); away
//    from it the circle's length spreads over the nodes within ~w d of the edge, smoothly in k
//    (a k-length grows by at most the factor 1 + pi / (2 w)). The far field (the end of each
//    line, d = its length, >= 15 c) is the C-H grid's top eta = H, rounded over the tip.
// Spanwise: geometric from `tip_spacing` at the tip edge to the root; on the tip face geometric
// from the same spacing at the edge to the chord line; wall-normal: geometric from first_cell (the
// wake cut's first cell growing to wake_growth x first_cell as in the C-H grid).
// Known defects of this single-zone topology (flapwing-wing-grid reports them by position): on
// the tip face the leading-edge column and the chord-line end of the tip face meet at x0 at
// 180 degrees (the fold of the map: a node shared by two cells only), as do the trailing-edge
// column (along the chord line) and that end at 1 - l_te; behind the tip the wake columns' j = 0
// face (y <= b + l_te) and the cut k = kmax lie in the same plane, so the cells along that line
// have a 180-degree corner.
#include "mesh/wing_grid.hpp"

namespace flapwing::mesh {

// The C-O levels: one family, every direction refined by ~1.26 (cells x ~2) per level, the same
// geometry and topology (the map centre, tip face columns and far field are level-independent).
WingGridSpec wing_co_grid_spec(WingLevel level);

MultiBlock make_wing_co_grid(const WingGridSpec& spec);

// Whether cell c of block b (a block of make_wing_co_grid(spec)) lies inboard of the tip, more
// than two spanwise cells from the tip edge (k < n_span - 2): the part of the grid away from the
// tip face and its fan, for the report of the quality there.
bool co_inboard_cell(const WingGridSpec& spec, const Block& b, const Ijk& c);

}  // namespace flapwing::mesh

#pragma once
// Geometric conservation law (GCL) for moving grids: face swept volumes and the BDF2 grid-flux
// of each face, such that the discrete GCL of a BDF2 finite-volume scheme,
//   (3 V^{n+1} - 4 V^n + V^{n-1}) / (2 dt) = sum over the cell's faces of the face grid flux,
// holds to round-off with the cell volumes of mesh/metrics (V = 1/3 sum_f xbar_f . S_f).
//
// Swept volume of a face between node positions x^n and x^{n+1} (nodes moving on straight
// lines): the volume of the hexahedron with the face at n as bottom, the face at n+1 as top and
// the four ruled quadrilaterals traced by its edges as sides, evaluated with the same
// diagonal-area divergence formula as the cell volumes (exact for bilinear faces). The sides
// of two faces sharing an edge are the same ruled surface with opposite orientation, so the
// signed sum of the six swept volumes of a cell is exactly V^{n+1} - V^n (Thomas & Lombard
// 1979; Zhang, Reggio, Trepanier & Camarero 1993). Each swept volume is evaluated about the
// face's first node, so it is translation invariant and exact to round-off for small faces far
// from the origin. Sign: positive when the face moves along its area vector (towards
// increasing index), the convention of BlockMetrics.
//
// BDF2 (Geuzaine, Grandmont & Farhat 2003; Nobile 2001): the face grid flux
//   (3/2 dV_f^{n+1/2} - 1/2 dV_f^{n-1/2}) / dt
// sums per cell to (3/2 (V^{n+1} - V^n) - 1/2 (V^n - V^{n-1})) / dt, the BDF2 volume rate.
#include <vector>

#include "mesh/block.hpp"

namespace flapwing::mesh {

// One value per face, indexed as BlockMetrics::face_index.
struct FaceField {
  Ijk cells{0, 0, 0};
  std::vector<double> v[3];
  long index(int d, int i, int j, int k) const {
    const int n0 = cells[0] + (d == 0), n1 = cells[1] + (d == 1);
    return (long(k) * n1 + j) * n0 + i;
  }
  double& operator()(int d, int i, int j, int k) { return v[d][index(d, i, j, k)]; }
  double operator()(int d, int i, int j, int k) const { return v[d][index(d, i, j, k)]; }
};

// Volume swept by every face of the block when its nodes move from `from` to `to` (node
// coordinate arrays as Block::xyz, same sizes).
FaceField swept_face_volumes(const Block& b, const std::vector<double>& from,
                             const std::vector<double>& to);

// Grid motion of a block at the current stage: per face (layout of BlockMetrics::s) the
// grid volume flux vgn = x_t . S (GCL-consistent swept-volume rate), and the face grid velocity
// on the block faces only (walls need it; 3 per face of the planes n_d = 0 and n_d = cells[d]).
// Empty vectors: a grid at rest.
struct GridMotion {
  std::vector<double> vgn[3];    // 1 per face
  std::vector<double> vface[3];  // 3 per face of the two boundary planes of direction d
  bool moving() const { return !vgn[0].empty(); }
  // Index of the velocity of the boundary face (d, fi) in vface[d] (fi[d] = 0 or cells[d]).
  static long boundary_face_index(const Ijk& cells, int d, const Ijk& fi) {
    const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2;
    const long plane = long(cells[t0]) * cells[t1];
    return (fi[d] == 0 ? 0 : plane) + fi[t0] + long(cells[t0]) * fi[t1];
  }
};

// Face grid fluxes (m^3/s) of the BDF2 scheme from the swept volumes of the last two steps.
FaceField bdf2_face_flux(const FaceField& dv_new, const FaceField& dv_old, double dt);
// First step (backward Euler): dV^{n+1/2} / dt.
FaceField bdf1_face_flux(const FaceField& dv, double dt);

// Node grid velocities of BDF2, (3 x^{n+1} - 4 x^n + x^{n-1}) / (2 dt), for wall boundary
// conditions; interleaved xyz as Block::xyz.
std::vector<double> bdf2_node_velocity(const std::vector<double>& x_new,
                                       const std::vector<double>& x_mid,
                                       const std::vector<double>& x_old, double dt);

// Sum over the six faces of cell (i, j, k) of the outward face values (high side minus low).
double cell_face_sum(const FaceField& f, int i, int j, int k);

}  // namespace flapwing::mesh

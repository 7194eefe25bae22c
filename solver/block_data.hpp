#pragma once
// Per-block arrays of the flow solver (layer 2 works on views of these).
#include <vector>

#include "mesh/field.hpp"
#include "mesh/metrics.hpp"

namespace flapwing::solver {

inline constexpr int kNumGradients = 12;  // grad u, grad v, grad w, grad T (x, y, z each)

// Grid motion of a block at the current stage: per face (layout of mesh::BlockMetrics::s) the
// grid volume flux vgn = x_t . S (GCL-consistent swept-volume rate), and the face grid velocity
// on the block faces only (walls need it; 3 per face of the planes n_d = 0 and n_d = cells[d]).
// Empty vectors: a grid at rest.
struct GridMotion {
  std::vector<double> vgn[3];    // 1 per face
  std::vector<double> vface[3];  // 3 per face of the two boundary planes of direction d
  bool moving() const { return !vgn[0].empty(); }
  // Index of the velocity of the boundary face (d, fi) in vface[d] (fi[d] = 0 or cells[d]).
  static long boundary_face_index(const mesh::Ijk& cells, int d, const mesh::Ijk& fi) {
    const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2;
    const long plane = long(cells[t0]) * cells[t1];
    return (fi[d] == 0 ? 0 : plane) + fi[t0] + long(cells[t0]) * fi[t1];
  }
};

// q and grad have ghost layers (stencils read them); the others are interior-only (no ghosts:
// a third less memory on small pieces).
struct BlockFlow {
  mesh::CellField q;             // primitive (p, u, v, w, T), 2 ghost layers
  mesh::CellField grad;          // cell gradients of u, v, w, T (for viscous fluxes), ghosts filled
  mesh::CellField res;           // residual R (steady + physical time term)
  mesh::CellField dq;            // pseudo-time update
  mesh::CellField vw_n, vw_nm1;  // V W at physical time levels n and n-1 (BDF2)
  mesh::CellField dtau;          // local pseudo time step
  explicit BlockFlow(const mesh::Ijk& cells)
      : q(cells, 5),
        grad(cells, kNumGradients),
        res(cells, 5, 0.0, 0),
        dq(cells, 5, 0.0, 0),
        vw_n(cells, 5, 0.0, 0),
        vw_nm1(cells, 5, 0.0, 0),
        dtau(cells, 1, 0.0, 0) {}
};

// Time levels available for the physical time derivative.
enum class TimeLevels { Steady, Bdf1, Bdf2 };

}  // namespace flapwing::solver

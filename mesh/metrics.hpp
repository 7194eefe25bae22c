#pragma once
// Grid metrics of a block, computed once per grid position: face area vectors (pointing towards
// increasing index), cell volumes and cell centres. Ghost-cell volumes and centres are mirrored
// across physical boundaries here and overwritten across interfaces by the halo exchange
// (exchange_ghost_geometry), so kernels see a consistent geometry in every ghost layer.
#include <vector>

#include "mesh/block.hpp"
#include "mesh/field.hpp"

namespace flapwing::mesh {

class HaloExchange;

struct BlockMetrics {
  Ijk cells{0, 0, 0};
  // Face area vectors, 3 per face. Direction d faces: node index n_d in [0, cells[d]], the
  // other two are cell indices. face(d, i, j, k) returns a pointer to (Sx, Sy, Sz).
  std::vector<double> s[3];
  CellField volume;  // 1 component, with ghosts
  CellField centre;  // 3 components, with ghosts

  long face_index(int d, int i, int j, int k) const {
    const int n0 = cells[0] + (d == 0), n1 = cells[1] + (d == 1);
    return (long(k) * n1 + j) * n0 + i;
  }
  const double* face(int d, int i, int j, int k) const {
    return &s[d][3 * face_index(d, i, j, k)];
  }
  double* face(int d, int i, int j, int k) { return &s[d][3 * face_index(d, i, j, k)]; }
};

// Face area vectors (eq.: S = 1/2 d1 x d2 of the face diagonals), volumes by the divergence
// theorem V = 1/3 sum_f (x_f . S_f), centres as node averages; ghosts mirrored at every face.
BlockMetrics compute_metrics(const Block& b);

// Area vector of the face of direction d at node index (i, j, k), from the coordinates.
void face_area(const Block& b, int d, int i, int j, int k, double s[3]);

// Re-fills interface ghosts of volume and centre from the neighbours (metrics[l] belongs to the
// l-th local piece).
void exchange_ghost_geometry(std::vector<BlockMetrics>& metrics, const HaloExchange& halo);

}  // namespace flapwing::mesh

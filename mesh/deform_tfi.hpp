#pragma once
// Transfinite interpolation (TFI) of a node field inside a block from its six faces: the
// Boolean sum of the three linear projectors in the arc-length parameters (u, v, w) of the
// reference grid lines (Gordon & Hall 1973; Thompson, Warsi & Mastin 1985, ch. 8),
//   f = U + V + W - UV - VW - WU + UVW,
// which reproduces f on all six faces exactly. Used to fill the interior of each block after
// the RBF displacement is evaluated on the block faces only.
#include <vector>

#include "mesh/block.hpp"

namespace flapwing::mesh {

// Normalised arc length of every node along its i, j and k grid lines (3 per node).
struct TfiParameters {
  Ijk cells{0, 0, 0};
  std::vector<double> uvw;
};
TfiParameters tfi_parameters(const Block& reference);

// Fills the interior nodes of `field` (3 components per node, layout of Block::xyz) from its
// face nodes.
void tfi_fill(const TfiParameters& p, std::vector<double>& field);

// Calls f(node index) for every node on the six faces of a block of `cells`, each once.
template <class F>
void for_face_nodes(const Ijk& cells, F&& f) {
  const int ni = cells[0] + 1, nj = cells[1] + 1, nk = cells[2] + 1;
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j) {
      const bool side = k == 0 || k == nk - 1 || j == 0 || j == nj - 1;
      for (int i = 0; i < ni; i += (side || i == ni - 1) ? 1 : ni - 1)
        f((long(k) * nj + j) * ni + i);
    }
}

}  // namespace flapwing::mesh

#pragma once
// The CGNS 1-to-1 Transform: a signed permutation of index directions (SIDS 8.1.3).
// transform[a] = +-(b+1) means index direction a of this block runs along +- direction b of the
// donor. Node indices map as  donor = T (node - begin) + donor_begin,  with T[b][a] = sgn.
#include <array>

#include "mesh/index.hpp"

namespace flapwing::mesh {

struct Transform {
  std::array<int, 3> t{1, 2, 3};

  bool valid() const;  // a signed permutation of 1, 2, 3
  // Matrix entry T(b, a): how donor direction b changes per unit step in direction a.
  int matrix(int b, int a) const;
  Ijk apply(const Ijk& d) const;  // d' = T d for an index difference
  Transform inverse() const;
  bool operator==(const Transform&) const = default;
};

// Maps node (or doubled cell-centre) indices of the receiving block to the donor.
struct IndexMap {
  Transform transform;
  Ijk begin{0, 0, 0};        // a node of the receiving range ...
  Ijk donor_begin{0, 0, 0};  // ... and the donor node it coincides with
  Ijk map_node(const Ijk& n) const;
  // Cell centres in doubled coordinates (2i+1 for cell i) map by the same affine rule.
  Ijk map_doubled(const Ijk& d2) const;
};

}  // namespace flapwing::mesh

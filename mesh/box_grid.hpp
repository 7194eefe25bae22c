#pragma once
// Multiblock box and channel grids: a Cartesian box cut into nb[0] x nb[1] x nb[2] blocks with
// 1-to-1 interfaces between them. Every block may have its index axes permuted and flipped
// relative to the box axes (a signed permutation, like a CGNS Transform), which exercises all
// interface orientations. Wall-normal clustering (geometric stretching from chosen faces)
// turns the box into a channel or flat-plate grid.
#include <array>
#include <functional>
#include <string>

#include "mesh/block.hpp"

namespace flapwing::mesh {

struct BoxFaceBc {
  BcKind kind = BcKind::Farfield;
  std::string family = "farfield";
};

struct BoxGridSpec {
  std::array<double, 3> lo{0, 0, 0}, hi{1, 1, 1};
  Ijk cells{8, 8, 8};   // total cells per direction
  Ijk blocks{1, 1, 1};  // blocks per direction (cells must divide evenly)
  // Geometric clustering towards the min face of each direction: first spacing = total / n *
  // ratio^... ; 1 means uniform. stretch[d] > 1: spacing grows by that ratio away from lo[d].
  std::array<double, 3> stretch{1, 1, 1};
  std::array<BoxFaceBc, 6> bc;  // per box face, CGNS face order
  // Orientation of block b's index axes: axis a runs along box direction |o[a]|-1, reversed if
  // negative. nullptr: all blocks aligned with the box.
  std::function<Transform(int bi, int bj, int bk)> orientation;
};

MultiBlock make_box_grid(const BoxGridSpec& spec);

// Node coordinate of box lattice node g (any integer, also outside the box: the lattice is
// continued with the spacing of the nearest boundary cell), for tests and ghost positions.
std::array<double, 3> box_lattice_node(const BoxGridSpec& spec, const Ijk& g);

// The box lattice node of node `local` of block (bi, bj, bk) (local may lie outside the block).
Ijk box_block_to_lattice(const BoxGridSpec& spec, int bi, int bj, int bk, const Ijk& local);

}  // namespace flapwing::mesh

#pragma once
// Finding 1-to-1 interfaces geometrically, for grids whose files carry no connectivity (e.g. a
// multiblock Plot3D grid converted with cgns-convert's plot3d_to_cgns).
#include "mesh/block.hpp"

namespace flapwing::mesh {

// For every block face that has no patch and no interface at all, looks for another such face
// (of any block, also the same block) whose nodes coincide with its nodes one by one within
// `tol` (absolute, in coordinate units) under one of the 8 orientations of the face index
// axes, and adds the pair of full-face 1-to-1 Interfaces with the CGNS Transform that maps
// them. Faces whose four corners are within tol of each other (collapsed faces) are skipped.
// Returns the number of interfaces added (two per matched pair). Blocks need coordinates.
int connect_matching_faces(MultiBlock& mb, double tol);

}  // namespace flapwing::mesh

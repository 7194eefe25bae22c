#pragma once
// Plot3D output of a multiblock grid (formatted ASCII, multi-block, whole, 3D, no iblank), the
// input format of cgns-convert's plot3d_to_cgns -f -d, to exercise imported grids.
#include <string>

#include "mesh/block.hpp"

namespace flapwing::mesh {

void write_plot3d(const std::string& path, const MultiBlock& mb);

}  // namespace flapwing::mesh

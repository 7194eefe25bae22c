#pragma once
// Grid quality: cell volumes, aspect ratio, stretching and wall orthogonality, and the guard
// that stops a run when a deformation folds a cell.
#include <functional>
#include <string>
#include <vector>

#include "mesh/block.hpp"

namespace flapwing::mesh {

struct CellRef {
  int block = -1;
  Ijk cell{0, 0, 0};
};

struct GridQuality {
  long cells = 0;
  long wall_nodes = 0;      // nodes of wall patches, counted per block (shared edges repeat)
  long boundary_nodes = 0;  // nodes on patches of any kind, counted per block
  double min_volume = 0.0, max_volume = 0.0;
  CellRef min_volume_at;
  double max_aspect_ratio = 0.0;  // max over cells of (longest / shortest face-to-face length)
  // Max ratio of the face-to-face lengths of neighbouring cells along each index direction,
  // max(r, 1/r): within blocks and across the 1-to-1 interfaces (block cuts and the cuts of a
  // block onto itself such as the wake cut, in the direction normal to the interface), so that
  // a jump of the spacing at a block junction counts. max_stretching_at: the first cell of the
  // pair (for a pair across an interface: the cell on the side that owns the interface).
  double max_stretching[3] = {0.0, 0.0, 0.0};
  CellRef max_stretching_at[3];
  // Min over wall faces of cos(angle) between the face normal and the line from the face
  // centre to the opposite face centre of the wall cell (1 = orthogonal).
  double min_wall_orthogonality = 1.0;
  CellRef min_wall_orthogonality_at;
  double max_first_cell = 0.0, min_first_cell = 0.0;  // wall cell height V / A
  CellRef max_first_cell_at;

  double max_stretching_any() const;
  std::string report(const MultiBlock& mb) const;  // a few lines of text
};

// Volume of cell (i, j, k) by the divergence formula of mesh/metrics, evaluated about the
// cell's first node (translation invariant, so small cells far from the origin stay exact).
double cell_volume(const Block& b, int i, int j, int k);

GridQuality grid_quality(const MultiBlock& mb);  // blocks with coordinates only
// The same with the stretching taken over the cells `include` accepts (block, cell): a pair of
// neighbours counts when its first cell (the interface owner's, across an interface) is included.
GridQuality grid_quality(const MultiBlock& mb,
                         const std::function<bool(const Block&, const Ijk&)>& include);

// Throws RunError naming the block and cell (1-based, as CGNS) of the first cell whose volume
// is not positive; `when` says where in the run ("after the deformation at step 12").
void check_cell_volumes(const MultiBlock& mb, const std::string& when);

// Cells with a face corner angle above max_angle (degrees; 180: the corner's two edges are
// collinear, the face a triangle), each with its largest angle, the largest first; at most
// `keep` of them are returned, `count` gets them all.
struct FlatCorner {
  CellRef at;
  double angle = 0.0;  // degrees
};
std::vector<FlatCorner> flat_corner_cells(const MultiBlock& mb, double max_angle, std::size_t keep,
                                          long& count);
std::string cell_position(const MultiBlock& mb, const CellRef& c);  // "block 'x' cell (i, j, k)"

// min over cells of V(deformed) / V(reference); same block layout required.
double min_volume_ratio(const MultiBlock& deformed, const MultiBlock& reference);

}  // namespace flapwing::mesh

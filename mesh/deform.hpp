#pragma once
// Elastic deformation of a multiblock grid in the rigidly moving (body) frame: wall
// node displacements are spread into the volume with RbfInterpolant (mesh/rbf.hpp), nodes of
// symmetry patches keep their normal coordinate, nodes of far-field, inlet and outlet patches
// stay fixed, and every deformation is followed by the folded-cell guard (RunError naming the
// block and cell). The rigid motion (mesh/motion.hpp) is applied afterwards to the result.
#include <optional>
#include <string>
#include <vector>

#include "mesh/block.hpp"
#include "mesh/deform_tfi.hpp"
#include "mesh/rbf.hpp"

namespace flapwing::mesh {

struct DeformOptions {
  double support_radius = 0.5;  // Wendland C2 support R, m (5 chords of the Heathcote wing)
  double tolerance = 1e-3;      // max wall error / max wall displacement
  int max_centres = 3000;
  bool symmetry = true;  // use the symmetry patches as a mirror plane (must be planar)
  // The mirror plane, if known (a partitioned run gives the plane of the whole grid, so that
  // every rank fits the same interpolant); else found from the reference's symmetry patches.
  std::optional<SymmetryPlane> plane;
  // Where the RBF is evaluated: at every node, or on the block faces only with transfinite
  // interpolation inside the blocks (mesh/deform_tfi.hpp). TFI is 3-4 times faster but not of
  // equal quality on the wing grids (paper level, 0.5 c tip deflection and 5 deg twist: min
  // volume ratio 0.40 against 0.77; 1 c and 10 deg folds outboard cells), hence not the default.
  enum class Interior { Rbf, Tfi } interior = Interior::Rbf;
};

struct DeformStats {
  RbfFitStats fit;
  long nodes_moved = 0;       // volume nodes within the support of some centre
  long farfield_clipped = 0;  // far-field nodes the RBF would move (support radius too large)
  double seconds_fit = 0.0, seconds_evaluate = 0.0;
};

class GridDeformer {
 public:
  // `reference`: the undeformed grid in the body frame. The wall nodes (deduplicated) are
  // taken from every block that has coordinates: pass the full zones (every rank has them at
  // set-up) or give the global wall nodes explicitly.
  GridDeformer(const MultiBlock& reference, const DeformOptions& options);
  GridDeformer(const MultiBlock& reference, std::vector<Vec3> wall_points,
               const DeformOptions& options);

  // The wall nodes the displacements refer to, in this order.
  const std::vector<Vec3>& wall_points() const { return rbf_.points(); }

  // Deforms: out = reference + s(reference) on every block of `out` that has coordinates
  // (out has the reference's block layout). `when` goes into the folded-cell message.
  DeformStats deform(const std::vector<Vec3>& wall_displacement, MultiBlock& out,
                     const std::string& when = "after the RBF deformation");

  const RbfInterpolant& interpolant() const { return rbf_; }
  RbfInterpolant& interpolant() { return rbf_; }

 private:
  const MultiBlock* reference_;
  RbfInterpolant rbf_;
  std::vector<std::vector<char>> role_;  // per block and node: 0 free, 1 symmetry, 2 fixed
  std::vector<TfiParameters> tfi_;       // per block, with DeformOptions::Interior::Tfi
  Vec3 sym_normal_{0, 1, 0};
};

// Unique wall nodes (within 1e-9 of the grid size) of the blocks with coordinates.
std::vector<Vec3> unique_wall_nodes(const MultiBlock& mb);

// The plane of the symmetry patches (point and unit normal); InputError if they are not one
// plane within 1e-9 of the grid size. Returns false when the grid has no symmetry patch.
bool symmetry_plane_of(const MultiBlock& mb, SymmetryPlane& plane);

}  // namespace flapwing::mesh

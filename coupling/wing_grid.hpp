#pragma once
// The grid of a moving wing on one rank: the body-frame reference of the local pieces
// (SI, from the zones of the case file), an optional elastic RBF deformation driven by the wall
// node displacements of the whole wing, and the prescribed rigid motion (mesh/motion.hpp):
//   x(t) = RigidMotion(t) applied to (X_ref + s(X_ref)),  non-dimensional by the reference length.
// Every rank fits the same interpolant (the wall nodes and the symmetry plane of the whole grid,
// in one order), so the grid does not depend on the partition.
#include <memory>
#include <optional>
#include <vector>

#include "coupling/setup.hpp"
#include "mesh/deform.hpp"
#include "mesh/motion.hpp"

namespace flapwing::coupling {

class WingGrid {
 public:
  WingGrid(const CaseSetup& setup, const mesh::RigidMotion& motion,
           const std::optional<mesh::DeformOptions>& elastic);
  WingGrid(const WingGrid&) = delete;  // the deformer points into reference_
  WingGrid& operator=(const WingGrid&) = delete;

  const mesh::RigidMotion& motion() const { return motion_; }
  bool elastic() const { return deformer_ != nullptr; }
  // Unique wall nodes of the whole grid (SI, body frame), the same on every rank.
  const std::vector<mesh::Vec3>& wall_points() const { return wall_points_; }

  // Node coordinates of the local pieces (non-dimensional, Block::xyz layout) at time t (s),
  // with the elastic body-frame wall displacements d (SI, one per wall point) or rigid.
  // RunError (on this rank) if the deformation folds a cell.
  std::vector<std::vector<double>> place(double t, const std::vector<mesh::Vec3>* d);

  // RBF centres (checkpoints: the next fit starts from the same set as the uninterrupted run).
  std::vector<int> rbf_centres() const;
  void set_rbf_centres(const std::vector<int>& centres);

 private:
  const mesh::Partition& part_;
  mesh::RigidMotion motion_;
  double inv_length_;
  mesh::MultiBlock reference_, body_, placed_;  // pieces: SI coordinates of the local ones
  std::vector<mesh::Vec3> wall_points_;
  std::unique_ptr<mesh::GridDeformer> deformer_;
};

// The prescribed motion of the [motion] settings (SI, angles converted to radians).
mesh::RigidMotion rigid_motion(const io::Settings& s);
// The RBF options of the [deform] settings.
mesh::DeformOptions deform_options(const io::Settings& s);

}  // namespace flapwing::coupling

#pragma once
// The grid of the local pieces of a run, at rest or moving (ALE), and the one owner of its
// geometry: the pieces' current node coordinates (non-dimensional, written here only), their
// metrics with ghost geometry, and for a moving grid the body-frame reference (SI), the
// optional elastic RBF deformation, the prescribed rigid motion, the accepted time levels
// x^n, x^{n-1}, x^{n-2} and the GCL state of the step being staged:
//   x^{n+1} = RigidMotion(t_{n+1}) applied to (X_ref + s(X_ref)), over the reference length;
//   face grid flux = (3/2 dV^{n+1/2} - 1/2 dV^{n-1/2}) / dt  (dV^{n+1/2} / dt on the first step,
//   swept volumes of mesh/deform_gcl.hpp), so that the discrete GCL holds to round-off.
// The flow solver reads metrics() and motion(); the coupling writes through place / start /
// stage / accept / restore. A stage may be recomputed any number of times before it is accepted
// (the coupling's sub-iterations move the wall, not x^n). Call order per physical step:
//   flow.start_time_step();  grid.place(t, d);  grid.stage(dt);  solve;
//   (place and stage again, solve ...)  grid.accept().
// Every rank fits the same deformation interpolant (the wall nodes and the symmetry plane of the
// whole grid, in one order), so the grid does not depend on the partition.
#include <memory>
#include <optional>
#include <vector>

#include "mesh/deform.hpp"
#include "mesh/deform_gcl.hpp"
#include "mesh/halo.hpp"
#include "mesh/metrics.hpp"
#include "mesh/motion.hpp"
#include "mesh/partition.hpp"

namespace flapwing::mesh {

using Levels = std::vector<std::vector<double>>;  // node coordinates per local piece

class MovingGrid {
 public:
  // The local pieces of `part` at rest, their coordinates divided by `length` (the solver's
  // lengths are non-dimensional), with their metrics and ghost geometry (collective). `part`
  // must outlive the grid; from here on the grid is the only writer of the pieces' coordinates.
  MovingGrid(Partition& part, const HaloExchange& halo, double length = 1.0);
  MovingGrid(const MovingGrid&) = delete;  // the deformer points into reference_
  MovingGrid& operator=(const MovingGrid&) = delete;

  // Makes the grid move: the body-frame reference is cut from `zones` (SI, the whole grid every
  // rank read) with the rigid motion and, with `elastic`, the RBF deformation of the wall nodes
  // of the whole grid (mirror plane: the symmetry patches of the whole grid). InputError if
  // `elastic` and the grid has no wall patch.
  void set_motion(const MultiBlock& zones, const RigidMotion& motion,
                  const std::optional<DeformOptions>& elastic);
  bool moving() const { return moving_; }
  bool elastic() const { return deformer_ != nullptr; }
  const RigidMotion& rigid_motion() const { return rigid_; }
  // Unique wall nodes of the whole grid (SI, body frame), the same on every rank; the elastic
  // displacements of stage() refer to them (empty without elastic deformation).
  const std::vector<Vec3>& wall_points() const;

  // What the flow solver reads: the local pieces (topology and current coordinates), their
  // metrics and the grid motion of the staged step (empty GridMotion: at rest), per local piece.
  const Partition& partition() const { return part_; }
  const std::vector<BlockMetrics>& metrics() const { return metrics_; }
  const std::vector<GridMotion>& motion() const { return grid_motion_; }
  int steps() const { return steps_; }  // accepted steps since start / the checkpoint's

  // Puts the pieces at x(t) (t in s) with the elastic body-frame wall displacements d (SI, one
  // per wall point; null: rigid). Not collective: RunError (on this rank) if the deformation
  // folds a cell; agree on it before the collective start() or stage().
  void place(double t, const std::vector<Vec3>* d);
  // A fresh start where place() put the pieces: every level there, no step accepted.
  void start();
  // Stages the step n -> n+1 at the placed coordinates with time step dt (non-dimensional):
  // swept volumes, face grid fluxes and velocities, metrics (collective).
  void stage(double dt);
  // The same for given node coordinates x_new[l] of local piece l (Block::xyz layout).
  void stage(const Levels& x_new, double dt);
  // Makes the staged coordinates level n+1.
  void accept();
  void advance(const Levels& x_new, double dt) {
    stage(x_new, dt);
    accept();
  }

  // Checkpoints: the accepted levels x^n (the pieces' coordinates), x^{n-1}, x^{n-2} per local
  // piece, and the RBF centres (the next fit starts from the same set as the uninterrupted run).
  // restore() rebuilds the swept volumes and the grid motion of the last step (time step dt)
  // and the metrics, exactly as the uninterrupted run had them.
  const Levels& level_n() const { return x_n_; }
  const Levels& level_nm1() const { return x_nm1_; }
  const Levels& level_nm2() const { return x_nm2_; }
  void restore(Levels x_n, Levels x_nm1, Levels x_nm2, int steps, double dt);
  std::vector<int> rbf_centres() const;
  void set_rbf_centres(const std::vector<int>& centres);

 private:
  void set_grid_motion(std::size_t l, const std::vector<double>& x_new,
                       const std::vector<double>& x_old, const std::vector<double>& x_older,
                       const FaceField& dv_new, const FaceField* dv_old, double dt);
  void begin_levels();  // every level at the pieces' coordinates
  void update_metrics();

  Partition& part_;
  const HaloExchange& halo_;
  std::vector<BlockMetrics> metrics_;
  std::vector<GridMotion> grid_motion_;
  bool moving_ = false;
  RigidMotion rigid_;
  double inv_length_ = 1.0;
  MultiBlock reference_;  // all pieces; SI body-frame coordinates of the local ones
  std::unique_ptr<GridDeformer> deformer_;
  Levels x_n_, x_nm1_, x_nm2_;   // accepted levels per local piece
  std::vector<FaceField> dv_n_;  // swept volumes of the last accepted step (n-1 -> n)
  int steps_ = 0;
  bool staged_ = false;
};

}  // namespace flapwing::mesh

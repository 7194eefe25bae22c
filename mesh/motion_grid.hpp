#pragma once
// The moving grid of a run: body-frame reference grid + elastic RBF deformation +
// prescribed rigid motion, with the GCL swept volumes and BDF2 face grid fluxes the flow
// solver needs at every stage:
//   x^{n+1} = RigidMotion(t_{n+1}) applied to (X_ref + s(X_ref)),
//   face flux = (3/2 dV^{n+1/2} - 1/2 dV^{n-1/2}) / dt  (dV^{n+1/2} / dt on the first step).
// A stage may be recomputed any number of times before it is accepted (implicit coupling
// sub-iterations change the wall displacement, not x^n).
#include <memory>
#include <optional>
#include <vector>

#include "mesh/deform.hpp"
#include "mesh/deform_gcl.hpp"
#include "mesh/motion.hpp"

namespace flapwing::mesh {

class MovingGrid {
 public:
  // `reference`: the body-frame grid (blocks with coordinates are moved). With `elastic`, wall
  // displacements are spread by a GridDeformer built on `reference` (or on `wall_points`).
  MovingGrid(MultiBlock reference, const RigidMotion& motion,
             const std::optional<DeformOptions>& elastic,
             std::optional<std::vector<Vec3>> wall_points = std::nullopt);
  MovingGrid(const MovingGrid&) = delete;  // the deformer points into reference_
  MovingGrid& operator=(const MovingGrid&) = delete;

  // The wall nodes the elastic displacements refer to (empty without elastic deformation).
  const std::vector<Vec3>& wall_points() const;

  // Time t0 with the given elastic wall displacement (none: undeformed). Clears the history.
  void start(double t0, const std::vector<Vec3>* wall_displacement = nullptr);
  // Grid at t_n + dt for this wall displacement; swept volumes and fluxes of the stage.
  void stage(double dt, const std::vector<Vec3>* wall_displacement = nullptr);
  // Makes the last stage step n+1.
  void accept();

  double time() const { return t_new_; }               // time of grid()
  const MultiBlock& grid() const { return new_; }      // x^{n+1} (x^0 after start)
  const MultiBlock& previous() const { return old_; }  // x^n
  // BDF2 (first step: BDF1) face grid fluxes of block b, m^3/s; indexed as BlockMetrics.
  const FaceField& face_flux(int b) const { return flux_[b]; }
  // Node grid velocities of the same scheme, interleaved xyz.
  std::vector<double> node_velocity(int b) const;

 private:
  void place(double t, const std::vector<Vec3>* d, MultiBlock& out);

  MultiBlock reference_, body_;  // body_: the deformed body-frame grid (work array)
  RigidMotion motion_;
  std::unique_ptr<GridDeformer> deformer_;
  MultiBlock older_, old_, new_;                   // x^{n-1}, x^n, x^{n+1}
  std::vector<FaceField> dv_old_, dv_new_, flux_;  // dV^{n-1/2}, dV^{n+1/2}, flux
  double t_old_ = 0.0, t_new_ = 0.0, dt_ = 0.0, dt_prev_ = 0.0;
  int steps_ = 0;  // accepted steps since start
};

}  // namespace flapwing::mesh

#include "mesh/motion_grid.hpp"

#include <cmath>

#include "mesh/error.hpp"

namespace flapwing::mesh {

MovingGrid::MovingGrid(MultiBlock reference, const RigidMotion& motion,
                       const std::optional<DeformOptions>& elastic,
                       std::optional<std::vector<Vec3>> wall_points)
    : reference_(std::move(reference)), motion_(motion) {
  if (elastic)
    deformer_ = wall_points
                    ? std::make_unique<GridDeformer>(reference_, std::move(*wall_points), *elastic)
                    : std::make_unique<GridDeformer>(reference_, *elastic);
  body_ = reference_;
}

const std::vector<Vec3>& MovingGrid::wall_points() const {
  static const std::vector<Vec3> none;
  return deformer_ ? deformer_->wall_points() : none;
}

void MovingGrid::place(double t, const std::vector<Vec3>* d, MultiBlock& out) {
  const MultiBlock* body = &reference_;
  if (d) {
    if (!deformer_)
      throw InputError("moving grid: wall displacements given without elastic options");
    deformer_->deform(*d, body_, "at t = " + std::to_string(t));
    body = &body_;
  }
  move_grid(*body, motion_, t, out);
}

void MovingGrid::start(double t0, const std::vector<Vec3>* wall_displacement) {
  place(t0, wall_displacement, new_);
  old_ = older_ = new_;
  t_old_ = t_new_ = t0;
  steps_ = 0;
  dv_old_.clear();
  dv_new_.clear();
  flux_.clear();
}

void MovingGrid::stage(double dt, const std::vector<Vec3>* wall_displacement) {
  FLAPWING_ASSERT(dt > 0.0);
  if (steps_ > 0 && std::abs(dt - dt_prev_) > 1e-12 * dt_prev_)
    throw InputError("moving grid: the BDF2 grid fluxes need a constant time step");
  dt_ = dt;
  t_new_ = t_old_ + dt;
  place(t_new_, wall_displacement, new_);
  // The deformer checked the body-frame volumes; the rigid motion keeps them.
  const std::size_t nb = new_.blocks.size();
  dv_new_.assign(nb, {});
  flux_.assign(nb, {});
  for (std::size_t b = 0; b < nb; ++b) {
    const Block& blk = new_.blocks[b];
    if (!blk.has_coordinates()) continue;
    dv_new_[b] = swept_face_volumes(blk, old_.blocks[b].xyz, blk.xyz);
    flux_[b] =
        steps_ == 0 ? bdf1_face_flux(dv_new_[b], dt) : bdf2_face_flux(dv_new_[b], dv_old_[b], dt);
  }
}

void MovingGrid::accept() {
  FLAPWING_ASSERT(t_new_ > t_old_);
  older_ = std::move(old_);
  old_ = new_;
  dv_old_ = dv_new_;
  t_old_ = t_new_;
  dt_prev_ = dt_;
  ++steps_;
}

std::vector<double> MovingGrid::node_velocity(int b) const {
  const auto& x1 = new_.blocks[b].xyz;
  const auto& x0 = old_.blocks[b].xyz;
  if (steps_ == 0) {
    std::vector<double> v(x1.size());
    for (std::size_t q = 0; q < v.size(); ++q) v[q] = (x1[q] - x0[q]) / dt_;
    return v;
  }
  return bdf2_node_velocity(x1, x0, older_.blocks[b].xyz, dt_);
}

}  // namespace flapwing::mesh

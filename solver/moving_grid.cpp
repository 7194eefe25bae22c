#include "solver/moving_grid.hpp"

#include "mesh/error.hpp"
#include "mesh/profile.hpp"

namespace flapwing::solver {

namespace {

// Face grid velocity on the block faces: the mean of the face's four node velocities.
void face_velocities(const mesh::Block& b, const std::vector<double>& vnode, GridMotion& gm) {
  for (int d = 0; d < 3; ++d) {
    const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2;
    gm.vface[d].assign(std::size_t(6) * b.cells[t0] * b.cells[t1], 0.0);
    for (int side = 0; side < 2; ++side)
      for (int c1 = 0; c1 < b.cells[t1]; ++c1)
        for (int c0 = 0; c0 < b.cells[t0]; ++c0) {
          mesh::Ijk fi{0, 0, 0};
          fi[d] = side * b.cells[d];
          fi[t0] = c0;
          fi[t1] = c1;
          double* vf = &gm.vface[d][3 * GridMotion::boundary_face_index(b.cells, d, fi)];
          for (int c = 0; c < 4; ++c) {
            mesh::Ijk p = fi;
            p[t0] += c & 1;
            p[t1] += c >> 1;
            const double* v = &vnode[3 * b.node_index(p[0], p[1], p[2])];
            for (int x = 0; x < 3; ++x) vf[x] += 0.25 * v[x];
          }
        }
  }
}

}  // namespace

MovingGrid::MovingGrid(mesh::Partition& part, std::vector<mesh::BlockMetrics>& metrics,
                       const mesh::HaloExchange& halo)
    : part_(part), metrics_(metrics), halo_(halo) {
  for (int p : part.local) x_n_.push_back(part.pieces.blocks[p].xyz);
  x_nm1_ = x_nm2_ = x_n_;
  dv_n_.resize(part.local.size());
  dv_stage_.resize(part.local.size());
  motion_.resize(part.local.size());
}

// Grid motion of a step from its levels: BDF1 on the first step, BDF2 after.
void MovingGrid::set_motion(std::size_t l, const std::vector<double>& x_new,
                            const std::vector<double>& x_old, const std::vector<double>& x_older,
                            const mesh::FaceField& dv_new, const mesh::FaceField* dv_old,
                            double dt) {
  const mesh::Block& b = part_.pieces.blocks[part_.local[l]];
  mesh::FaceField flux =
      dv_old ? mesh::bdf2_face_flux(dv_new, *dv_old, dt) : mesh::bdf1_face_flux(dv_new, dt);
  std::vector<double> vnode(x_new.size());
  if (!dv_old) {
    for (std::size_t i = 0; i < vnode.size(); ++i) vnode[i] = (x_new[i] - x_old[i]) / dt;
  } else {
    vnode = mesh::bdf2_node_velocity(x_new, x_old, x_older, dt);
  }
  GridMotion& gm = motion_[l];
  for (int d = 0; d < 3; ++d) gm.vgn[d] = std::move(flux.v[d]);
  face_velocities(b, vnode, gm);
}

void MovingGrid::stage(const std::vector<std::vector<double>>& x_new, double dt) {
  const mesh::ProfileScope scope(mesh::Phase::Metrics);
  FLAPWING_ASSERT(x_new.size() == part_.local.size() && dt > 0.0);
  for (std::size_t l = 0; l < part_.local.size(); ++l) {
    mesh::Block& b = part_.pieces.blocks[part_.local[l]];
    FLAPWING_ASSERT(x_new[l].size() == x_n_[l].size());
    dv_stage_[l] = mesh::swept_face_volumes(b, x_n_[l], x_new[l]);
    set_motion(l, x_new[l], x_n_[l], x_nm1_[l], dv_stage_[l], steps_ == 0 ? nullptr : &dv_n_[l],
               dt);
    b.xyz = x_new[l];
  }
  update_metrics();
  staged_ = true;
}

void MovingGrid::accept() {
  FLAPWING_ASSERT(staged_);
  for (std::size_t l = 0; l < part_.local.size(); ++l) {
    x_nm2_[l] = std::move(x_nm1_[l]);
    x_nm1_[l] = std::move(x_n_[l]);
    x_n_[l] = part_.pieces.blocks[part_.local[l]].xyz;
    dv_n_[l] = dv_stage_[l];
  }
  ++steps_;
  staged_ = false;
}

void MovingGrid::advance(const std::vector<std::vector<double>>& x_new, double dt) {
  stage(x_new, dt);
  accept();
}

void MovingGrid::restore(std::vector<std::vector<double>> x_n,
                         std::vector<std::vector<double>> x_nm1,
                         std::vector<std::vector<double>> x_nm2, int steps, double dt) {
  FLAPWING_ASSERT(x_n.size() == part_.local.size() && x_nm1.size() == x_n.size() &&
                  x_nm2.size() == x_n.size() && steps >= 0);
  x_n_ = std::move(x_n);
  x_nm1_ = std::move(x_nm1);
  x_nm2_ = std::move(x_nm2);
  steps_ = steps;
  for (std::size_t l = 0; l < part_.local.size(); ++l) {
    mesh::Block& b = part_.pieces.blocks[part_.local[l]];
    FLAPWING_ASSERT(x_n_[l].size() == b.xyz.size());
    b.xyz = x_n_[l];
    if (steps_ == 0) continue;
    // The swept volumes of the last step and its grid motion, as the run had them.
    dv_n_[l] = mesh::swept_face_volumes(b, x_nm1_[l], x_n_[l]);
    if (steps_ == 1) {
      set_motion(l, x_n_[l], x_nm1_[l], x_nm2_[l], dv_n_[l], nullptr, dt);
    } else {
      const mesh::FaceField dv_old = mesh::swept_face_volumes(b, x_nm2_[l], x_nm1_[l]);
      set_motion(l, x_n_[l], x_nm1_[l], x_nm2_[l], dv_n_[l], &dv_old, dt);
    }
  }
  update_metrics();
  staged_ = false;
}

void MovingGrid::update_metrics() {
  for (std::size_t l = 0; l < part_.local.size(); ++l) {
    metrics_[l] = mesh::BlockMetrics{};  // released first: two copies would set the peak memory
    metrics_[l] = mesh::compute_metrics(part_.pieces.blocks[part_.local[l]]);
  }
  mesh::exchange_ghost_geometry(metrics_, halo_);
}

}  // namespace flapwing::solver

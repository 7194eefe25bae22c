#include "solver/moving_grid.hpp"

#include "mesh/error.hpp"

namespace flapwing::solver {

namespace {

// Face grid velocity: the mean of the face's four node velocities.
void face_velocities(const mesh::Block& b, const std::vector<double>& vnode, GridMotion& gm) {
  for (int d = 0; d < 3; ++d) {
    mesh::Ijk n = b.cells;
    n[d] += 1;
    gm.vface[d].assign(std::size_t(3) * n[0] * n[1] * n[2], 0.0);
    const int t0 = (d + 1) % 3, t1 = (d + 2) % 3;
    long f = 0;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i, ++f)
          for (int c = 0; c < 4; ++c) {
            mesh::Ijk p{i, j, k};
            p[t0] += c & 1;
            p[t1] += c >> 1;
            const double* v = &vnode[3 * b.node_index(p[0], p[1], p[2])];
            for (int x = 0; x < 3; ++x) gm.vface[d][3 * f + x] += 0.25 * v[x];
          }
  }
}

}  // namespace

MovingGrid::MovingGrid(mesh::Partition& part, std::vector<mesh::BlockMetrics>& metrics,
                       const mesh::HaloExchange& halo)
    : part_(part), metrics_(metrics), halo_(halo) {
  for (int p : part.local) x_old_.push_back(part.pieces.blocks[p].xyz);
  dv_old_.resize(part.local.size());
  motion_.resize(part.local.size());
}

void MovingGrid::advance(const std::vector<std::vector<double>>& x_new, double dt) {
  FLAPWING_ASSERT(x_new.size() == part_.local.size() && dt > 0.0);
  for (std::size_t l = 0; l < part_.local.size(); ++l) {
    mesh::Block& b = part_.pieces.blocks[part_.local[l]];
    FLAPWING_ASSERT(x_new[l].size() == b.xyz.size());
    const mesh::FaceField dv = mesh::swept_face_volumes(b, b.xyz, x_new[l]);
    const mesh::FaceField flux =
        steps_ == 0 ? mesh::bdf1_face_flux(dv, dt) : mesh::bdf2_face_flux(dv, dv_old_[l], dt);
    std::vector<double> vnode(b.xyz.size());
    if (steps_ == 0) {
      for (std::size_t i = 0; i < vnode.size(); ++i) vnode[i] = (x_new[l][i] - b.xyz[i]) / dt;
    } else {
      vnode = mesh::bdf2_node_velocity(x_new[l], b.xyz, x_old_[l], dt);
    }
    x_old_[l] = b.xyz;
    b.xyz = x_new[l];
    dv_old_[l] = dv;
    GridMotion& gm = motion_[l];
    for (int d = 0; d < 3; ++d) gm.vgn[d] = flux.v[d];
    face_velocities(b, vnode, gm);
    metrics_[l] = mesh::compute_metrics(b);
  }
  mesh::exchange_ghost_geometry(metrics_, halo_);
  ++steps_;
}

}  // namespace flapwing::solver

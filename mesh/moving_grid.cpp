#include "mesh/moving_grid.hpp"

#include <string>
#include <utility>

#include "mesh/error.hpp"
#include "mesh/profile.hpp"
#include "mesh/zone_data.hpp"

namespace flapwing::mesh {

namespace {

// Face grid velocity on the block faces: the mean of the face's four node velocities.
void face_velocities(const Block& b, const std::vector<double>& vnode, GridMotion& gm) {
  for (int d = 0; d < 3; ++d) {
    const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2;
    gm.vface[d].assign(std::size_t(6) * b.cells[t0] * b.cells[t1], 0.0);
    for (int side = 0; side < 2; ++side)
      for (int c1 = 0; c1 < b.cells[t1]; ++c1)
        for (int c0 = 0; c0 < b.cells[t0]; ++c0) {
          Ijk fi{0, 0, 0};
          fi[d] = side * b.cells[d];
          fi[t0] = c0;
          fi[t1] = c1;
          double* vf = &gm.vface[d][3 * GridMotion::boundary_face_index(b.cells, d, fi)];
          for (int c = 0; c < 4; ++c) {
            Ijk p = fi;
            p[t0] += c & 1;
            p[t1] += c >> 1;
            const double* v = &vnode[3 * b.node_index(p[0], p[1], p[2])];
            for (int x = 0; x < 3; ++x) vf[x] += 0.25 * v[x];
          }
        }
  }
}

}  // namespace

MovingGrid::MovingGrid(Partition& part, const HaloExchange& halo, double length)
    : part_(part), halo_(halo), grid_motion_(part.local.size()), inv_length_(1.0 / length) {
  FLAPWING_ASSERT(length > 0.0);
  if (length != 1.0)
    for (int p : part.local)
      for (double& x : part.pieces.blocks[p].xyz) x *= inv_length_;
  for (int p : part.local) metrics_.push_back(compute_metrics(part.pieces.blocks[p]));
  exchange_ghost_geometry(metrics_, halo_);
}

void MovingGrid::set_motion(const MultiBlock& zones, const RigidMotion& motion,
                            const std::optional<DeformOptions>& elastic) {
  rigid_ = motion;
  // The pieces' body-frame coordinates in SI, cut exactly from the zones.
  reference_ = part_.pieces;
  for (auto& b : reference_.blocks) b.xyz = {};
  for (int p : part_.local) {
    Block& b = reference_.blocks[p];
    b.xyz = extract_piece_nodes(zones.blocks[b.zone].xyz, zones.blocks[b.zone], b);
  }
  if (elastic) {
    DeformOptions o = *elastic;
    SymmetryPlane plane;
    if (o.symmetry && symmetry_plane_of(zones, plane))
      o.plane = plane;
    else
      o.symmetry = false;
    std::vector<Vec3> walls = unique_wall_nodes(zones);
    if (walls.empty()) throw InputError("the flexible wing needs wall patches; the grid has none");
    deformer_ = std::make_unique<GridDeformer>(reference_, std::move(walls), o);
  }
  begin_levels();
}

void MovingGrid::begin_levels() {
  moving_ = true;
  x_n_.clear();
  for (int p : part_.local) x_n_.push_back(part_.pieces.blocks[p].xyz);
  x_nm1_ = x_nm2_ = x_n_;
  dv_n_.assign(part_.local.size(), {});
}

const std::vector<Vec3>& MovingGrid::wall_points() const {
  static const std::vector<Vec3> none;
  return deformer_ ? deformer_->wall_points() : none;
}

// x(t) = RigidMotion(t) (X_ref + s(X_ref)) / L, in place in the pieces' coordinates (the
// deformer writes the body-frame grid there, the rigid motion and the scaling follow).
void MovingGrid::place(double t, const std::vector<Vec3>* d) {
  FLAPWING_ASSERT(!reference_.blocks.empty());
  const MultiBlock* body = &reference_;
  if (d) {
    FLAPWING_ASSERT(deformer_ != nullptr);
    const ProfileScope scope(Phase::Deformation);
    deformer_->deform(*d, part_.pieces, "at t = " + std::to_string(t) + " s");
    body = &part_.pieces;
  }
  const ProfileScope scope(Phase::GridMotion);
  move_grid(*body, rigid_, t, part_.pieces);
  for (int p : part_.local)
    for (double& v : part_.pieces.blocks[p].xyz) v *= inv_length_;
}

void MovingGrid::start() {
  FLAPWING_ASSERT(moving_);
  for (std::size_t l = 0; l < part_.local.size(); ++l)
    x_n_[l] = x_nm1_[l] = x_nm2_[l] = part_.pieces.blocks[part_.local[l]].xyz;
  steps_ = 0;
  update_metrics();
  staged_ = false;
}

// Grid motion of a step from its levels: BDF1 on the first step, BDF2 after.
void MovingGrid::set_grid_motion(std::size_t l, const std::vector<double>& x_new,
                                 const std::vector<double>& x_old,
                                 const std::vector<double>& x_older, const FaceField& dv_new,
                                 const FaceField* dv_old, double dt) {
  const Block& b = part_.pieces.blocks[part_.local[l]];
  FaceField flux = dv_old ? bdf2_face_flux(dv_new, *dv_old, dt) : bdf1_face_flux(dv_new, dt);
  std::vector<double> vnode(x_new.size());
  if (!dv_old) {
    for (std::size_t i = 0; i < vnode.size(); ++i) vnode[i] = (x_new[i] - x_old[i]) / dt;
  } else {
    vnode = bdf2_node_velocity(x_new, x_old, x_older, dt);
  }
  GridMotion& gm = grid_motion_[l];
  for (int d = 0; d < 3; ++d) gm.vgn[d] = std::move(flux.v[d]);
  face_velocities(b, vnode, gm);
}

void MovingGrid::stage(const Levels& x_new, double dt) {
  FLAPWING_ASSERT(x_new.size() == part_.local.size());
  if (!moving_) begin_levels();  // given coordinates only: the levels start where the pieces are
  for (std::size_t l = 0; l < part_.local.size(); ++l) {
    std::vector<double>& xyz = part_.pieces.blocks[part_.local[l]].xyz;
    FLAPWING_ASSERT(x_new[l].size() == xyz.size());
    xyz = x_new[l];
  }
  stage(dt);
}

void MovingGrid::stage(double dt) {
  const ProfileScope scope(Phase::Metrics);
  FLAPWING_ASSERT(moving_ && dt > 0.0);
  for (std::size_t l = 0; l < part_.local.size(); ++l) {
    const Block& b = part_.pieces.blocks[part_.local[l]];
    FLAPWING_ASSERT(b.xyz.size() == x_n_[l].size());
    const FaceField dv = swept_face_volumes(b, x_n_[l], b.xyz);
    set_grid_motion(l, b.xyz, x_n_[l], x_nm1_[l], dv, steps_ == 0 ? nullptr : &dv_n_[l], dt);
  }
  update_metrics();
  staged_ = true;
}

void MovingGrid::accept() {
  FLAPWING_ASSERT(staged_);
  for (std::size_t l = 0; l < part_.local.size(); ++l) {
    const Block& b = part_.pieces.blocks[part_.local[l]];
    // The swept volumes of the accepted step, recomputed (its last stage had the same) rather
    // than kept through the sub-iterations: 24 bytes per cell less.
    dv_n_[l] = FaceField{};
    dv_n_[l] = swept_face_volumes(b, x_n_[l], b.xyz);
    // x^{n-2} <- x^{n-1} <- x^n <- x^{n+1}, reusing the oldest level's storage.
    std::swap(x_nm2_[l], x_nm1_[l]);
    std::swap(x_nm1_[l], x_n_[l]);
    x_n_[l] = b.xyz;
  }
  ++steps_;
  staged_ = false;
}

void MovingGrid::restore(Levels x_n, Levels x_nm1, Levels x_nm2, int steps, double dt) {
  FLAPWING_ASSERT(moving_ && x_n.size() == part_.local.size() && x_nm1.size() == x_n.size() &&
                  x_nm2.size() == x_n.size() && steps >= 0);
  x_n_ = std::move(x_n);
  x_nm1_ = std::move(x_nm1);
  x_nm2_ = std::move(x_nm2);
  steps_ = steps;
  for (std::size_t l = 0; l < part_.local.size(); ++l) {
    Block& b = part_.pieces.blocks[part_.local[l]];
    FLAPWING_ASSERT(x_n_[l].size() == b.xyz.size());
    b.xyz = x_n_[l];
    if (steps_ == 0) continue;
    // The swept volumes of the last step and its grid motion, as the run had them.
    dv_n_[l] = swept_face_volumes(b, x_nm1_[l], x_n_[l]);
    if (steps_ == 1) {
      set_grid_motion(l, x_n_[l], x_nm1_[l], x_nm2_[l], dv_n_[l], nullptr, dt);
    } else {
      const FaceField dv_old = swept_face_volumes(b, x_nm2_[l], x_nm1_[l]);
      set_grid_motion(l, x_n_[l], x_nm1_[l], x_nm2_[l], dv_n_[l], &dv_old, dt);
    }
  }
  update_metrics();
  staged_ = false;
}

std::vector<int> MovingGrid::rbf_centres() const {
  return deformer_ ? deformer_->interpolant().centres() : std::vector<int>{};
}

void MovingGrid::set_rbf_centres(const std::vector<int>& centres) {
  if (deformer_) deformer_->interpolant().set_centres(centres);
}

void MovingGrid::update_metrics() {
  for (std::size_t l = 0; l < part_.local.size(); ++l) {
    metrics_[l] = BlockMetrics{};  // released first: two copies would set the peak memory
    metrics_[l] = compute_metrics(part_.pieces.blocks[part_.local[l]]);
  }
  exchange_ghost_geometry(metrics_, halo_);
}

}  // namespace flapwing::mesh

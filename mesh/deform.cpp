#include "mesh/deform.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "mesh/error.hpp"
#include "mesh/quality.hpp"

namespace flapwing::mesh {

namespace {

double grid_size(const MultiBlock& mb) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Block& b : mb.blocks)
    for (std::size_t q = 0; q < b.xyz.size(); q += 3)
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], b.xyz[q + c]);
        hi[c] = std::max(hi[c], b.xyz[q + c]);
      }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

template <class F>
void for_patch_nodes(const Block& b, const Patch& p, F&& f) {
  for (int k = p.range.lo[2]; k <= p.range.hi[2]; ++k)
    for (int j = p.range.lo[1]; j <= p.range.hi[1]; ++j)
      for (int i = p.range.lo[0]; i <= p.range.hi[0]; ++i) f(b.node_index(i, j, k));
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

RbfOptions rbf_options(const MultiBlock& ref, const DeformOptions& o) {
  RbfOptions r;
  r.support_radius = o.support_radius;
  r.tolerance = o.tolerance;
  r.max_centres = o.max_centres;
  SymmetryPlane plane;
  if (o.symmetry && o.plane)
    r.symmetry = o.plane;
  else if (o.symmetry && symmetry_plane_of(ref, plane))
    r.symmetry = plane;
  return r;
}

// The nodes of every patch of this kind (shared nodes repeated).
std::vector<Vec3> patch_nodes(const MultiBlock& mb, BcKind kind) {
  std::vector<Vec3> pts;
  for (const Block& b : mb.blocks) {
    if (!b.has_coordinates()) continue;
    for (const Patch& p : b.patches)
      if (p.kind == kind)
        for_patch_nodes(b, p, [&](long n) {
          pts.push_back({b.xyz[3 * n], b.xyz[3 * n + 1], b.xyz[3 * n + 2]});
        });
  }
  return pts;
}

}  // namespace

std::vector<Vec3> unique_wall_nodes(const MultiBlock& mb) {
  std::vector<Vec3> all = patch_nodes(mb, BcKind::Wall);
  const double tol = 1e-9 * grid_size(mb);
  std::sort(all.begin(), all.end());
  std::vector<Vec3> out;
  // Sorted by x: a duplicate lies within the window of nodes whose x differs by <= tol.
  std::size_t window = 0;
  for (const Vec3& p : all) {
    while (window < out.size() && out[window][0] < p[0] - tol) ++window;
    bool dup = false;
    for (std::size_t q = window; q < out.size() && !dup; ++q)
      dup = std::abs(out[q][0] - p[0]) <= tol && std::abs(out[q][1] - p[1]) <= tol &&
            std::abs(out[q][2] - p[2]) <= tol;
    if (!dup) out.push_back(p);
  }
  return out;
}

bool symmetry_plane_of(const MultiBlock& mb, SymmetryPlane& plane) {
  const std::vector<Vec3> pts = patch_nodes(mb, BcKind::Symmetry);
  if (pts.empty()) return false;
  // Normal along the coordinate axis in which the symmetry nodes do not vary (the planes of
  // generated and imported grids are coordinate planes); anything else is reported.
  const double tol = 1e-9 * grid_size(mb);
  for (int axis = 0; axis < 3; ++axis) {
    const double v = pts[0][axis];
    bool flat = true;
    for (const Vec3& p : pts) flat = flat && std::abs(p[axis] - v) <= tol;
    if (!flat) continue;
    plane.point = {0, 0, 0};
    plane.point[axis] = v;
    plane.normal = {0, 0, 0};
    plane.normal[axis] = 1.0;
    return true;
  }
  throw InputError("RBF deformation: the symmetry patches do not lie in one coordinate plane");
}

GridDeformer::GridDeformer(const MultiBlock& reference, const DeformOptions& options)
    : GridDeformer(reference, unique_wall_nodes(reference), options) {}

GridDeformer::GridDeformer(const MultiBlock& reference, std::vector<Vec3> wall_points,
                           const DeformOptions& options)
    : reference_(&reference), rbf_(std::move(wall_points), rbf_options(reference, options)) {
  if (rbf_.options().symmetry) sym_normal_ = rbf_.options().symmetry->normal;
  role_.resize(reference.blocks.size());
  if (options.interior == DeformOptions::Interior::Tfi) tfi_.resize(reference.blocks.size());
  for (std::size_t n = 0; n < reference.blocks.size(); ++n) {
    const Block& b = reference.blocks[n];
    if (!b.has_coordinates()) continue;
    role_[n].assign(b.num_nodes(), 0);
    if (!tfi_.empty()) tfi_[n] = tfi_parameters(b);
    for (const Patch& p : b.patches) {
      if (p.kind == BcKind::Symmetry && rbf_.options().symmetry)
        for_patch_nodes(b, p, [&](long q) { role_[n][q] = std::max<char>(role_[n][q], 1); });
      if (p.kind == BcKind::Farfield || p.kind == BcKind::Inlet || p.kind == BcKind::Outlet)
        for_patch_nodes(b, p, [&](long q) { role_[n][q] = 2; });
    }
  }
}

DeformStats GridDeformer::deform(const std::vector<Vec3>& wall_displacement, MultiBlock& out,
                                 const std::string& when) {
  if (wall_displacement.size() != rbf_.points().size())
    throw InputError("RBF deformation: " + std::to_string(wall_displacement.size()) +
                     " wall displacements given for " + std::to_string(rbf_.points().size()) +
                     " wall nodes");
  DeformStats st;
  auto t0 = std::chrono::steady_clock::now();
  st.fit = rbf_.fit(wall_displacement);
  st.seconds_fit = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  FLAPWING_ASSERT(out.blocks.size() == reference_->blocks.size());
  for (std::size_t n = 0; n < out.blocks.size(); ++n) {
    const Block& ref = reference_->blocks[n];
    Block& b = out.blocks[n];
    if (!b.has_coordinates()) continue;
    FLAPWING_ASSERT(ref.has_coordinates() && ref.xyz.size() == b.xyz.size());
    if (tfi_.empty()) {
      rbf_.evaluate(ref.xyz.data(), ref.num_nodes(), b.xyz.data());
    } else {  // RBF on the six faces, TFI inside
      std::vector<long> face;
      for_face_nodes(ref.cells, [&](long q) { face.push_back(q); });
      std::vector<double> x(3 * face.size()), s(3 * face.size());
      for (std::size_t f = 0; f < face.size(); ++f)
        for (int c = 0; c < 3; ++c) x[3 * f + c] = ref.xyz[3 * face[f] + c];
      rbf_.evaluate(x.data(), long(face.size()), s.data());
      for (std::size_t f = 0; f < face.size(); ++f)
        for (int c = 0; c < 3; ++c) b.xyz[3 * face[f] + c] = s[3 * f + c];
      tfi_fill(tfi_[n], b.xyz);
    }
    for (long q = 0; q < ref.num_nodes(); ++q) {
      double* d = &b.xyz[3 * q];
      if (role_[n][q] == 2) {
        if (d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0) ++st.farfield_clipped;
        d[0] = d[1] = d[2] = 0.0;
      }
      if (role_[n][q] == 1) {  // remove the (round-off) normal part: stay in the plane
        const double dn = d[0] * sym_normal_[0] + d[1] * sym_normal_[1] + d[2] * sym_normal_[2];
        for (int c = 0; c < 3; ++c) d[c] -= dn * sym_normal_[c];
      }
      if (d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0) ++st.nodes_moved;
      for (int c = 0; c < 3; ++c) d[c] += ref.xyz[3 * q + c];
    }
  }
  st.seconds_evaluate = seconds_since(t0);
  check_cell_volumes(out, when);
  return st;
}

}  // namespace flapwing::mesh

#include "mesh/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "mesh/error.hpp"

namespace flapwing::mesh {

namespace {

using V3 = std::array<double, 3>;

V3 sub(const double* a, const double* b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const V3& a, const V3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double norm(const V3& a) {
  return std::sqrt(dot(a, a));
}

// Corner q (bits i, j, k) of cell c.
const double* corner(const Block& b, const Ijk& c, int q) {
  return b.node(c[0] + (q & 1), c[1] + ((q >> 1) & 1), c[2] + ((q >> 2) & 1));
}

// The four nodes of the face of direction d on side s (0 low, 1 high) of cell c, in cyclic order.
void face_nodes(const Block& b, const Ijk& c, int d, int s, const double* n[4]) {
  const int t0 = (d + 1) % 3, t1 = (d + 2) % 3;
  int q = 0;
  for (auto [a, e] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
    Ijk p = c;
    p[d] += s;
    p[t0] += a;
    p[t1] += e;
    n[q++] = b.node(p[0], p[1], p[2]);
  }
}

// Face of direction d on side s (0 low, 1 high) of cell c: centre and area vector (towards
// increasing index), both relative to `origin`.
void cell_face(const Block& b, const Ijk& c, int d, int s, const double* origin, V3& centre,
               V3& area) {
  const double* n[4];
  face_nodes(b, c, d, s, n);
  centre = {0, 0, 0};
  for (int r = 0; r < 3; ++r)
    for (int m = 0; m < 4; ++m) centre[r] += 0.25 * (n[m][r] - origin[r]);
  const V3 x = cross(sub(n[2], n[0]), sub(n[3], n[1]));
  area = {0.5 * x[0], 0.5 * x[1], 0.5 * x[2]};
}

// Face-to-face lengths of a cell along each index direction.
V3 cell_lengths(const Block& b, const Ijk& c) {
  V3 len;
  const double* o = corner(b, c, 0);
  for (int d = 0; d < 3; ++d) {
    V3 c0, c1, s;
    cell_face(b, c, d, 0, o, c0, s);
    cell_face(b, c, d, 1, o, c1, s);
    len[d] = norm({c1[0] - c0[0], c1[1] - c0[1], c1[2] - c0[2]});
  }
  return len;
}

std::string cell_name(const Block& b, const Ijk& c) {
  std::ostringstream s;
  s << "block '" << b.name << "' cell (" << c[0] + 1 << ", " << c[1] + 1 << ", " << c[2] + 1 << ")";
  return s.str();
}

long patch_nodes(const Patch& p) {
  long n = 1;
  for (int d = 0; d < 3; ++d) n *= p.range.hi[d] - p.range.lo[d] + 1;
  return n;
}

void wall_faces(const Block& b, const Patch& p, GridQuality& q) {
  const int d = face_dir(p.face);
  const int t0 = (d + 1) % 3, t1 = (d + 2) % 3;
  const bool hi = face_is_max(p.face);
  for (int c1 = p.range.lo[t1]; c1 < p.range.hi[t1]; ++c1)
    for (int c0 = p.range.lo[t0]; c0 < p.range.hi[t0]; ++c0) {
      Ijk c{0, 0, 0};
      c[d] = hi ? b.cells[d] - 1 : 0;
      c[t0] = c0;
      c[t1] = c1;
      const double* o = corner(b, c, 0);
      V3 cw, sw, co, so;
      cell_face(b, c, d, hi ? 1 : 0, o, cw, sw);
      cell_face(b, c, d, hi ? 0 : 1, o, co, so);
      const V3 line{co[0] - cw[0], co[1] - cw[1], co[2] - cw[2]};
      const double orth = std::abs(dot(line, sw)) / (norm(line) * norm(sw));
      if (orth < q.min_wall_orthogonality) q.min_wall_orthogonality_at = {b.id, c};
      q.min_wall_orthogonality = std::min(q.min_wall_orthogonality, orth);
      const double h = cell_volume(b, c[0], c[1], c[2]) / norm(sw);
      if (h > q.max_first_cell) q.max_first_cell_at = {b.id, c};
      q.max_first_cell = std::max(q.max_first_cell, h);
      q.min_first_cell = std::min(q.min_first_cell, h);
    }
}

}  // namespace

double cell_volume(const Block& b, int i, int j, int k) {
  const Ijk c{i, j, k};
  const double* o = corner(b, c, 0);
  double v = 0.0;
  for (int d = 0; d < 3; ++d)
    for (int s = 0; s < 2; ++s) {
      V3 xf, sf;
      cell_face(b, c, d, s, o, xf, sf);
      v += (s ? 1.0 : -1.0) * dot(xf, sf);
    }
  return v / 3.0;
}

double GridQuality::max_stretching_any() const {
  return std::max({max_stretching[0], max_stretching[1], max_stretching[2]});
}

namespace {

// Stretching across the interfaces of block b: the cells on both sides of each interface face,
// their lengths normal to the interface (the donor's own direction on its side).
using Include = std::function<bool(const Block&, const Ijk&)>;

void interface_stretching(const MultiBlock& mb, const Block& b, GridQuality& q,
                          const Include& include) {
  for (const Interface& itf : b.interfaces) {
    const Block& d = mb.blocks[itf.donor];
    if (!d.has_coordinates()) continue;
    const int dir = face_dir(itf.face), ddir = face_dir(itf.donor_face);
    const int t0 = (dir + 1) % 3, t1 = (dir + 2) % 3;
    const NodeRange r = sorted(itf.range);
    const IndexMap map = itf.index_map();
    for (int c1 = r.lo[t1]; c1 < r.hi[t1]; ++c1)
      for (int c0 = r.lo[t0]; c0 < r.hi[t0]; ++c0) {
        Ijk c{0, 0, 0}, f2{0, 0, 0};  // this side's cell; the face centre in doubled indices
        c[dir] = face_is_max(itf.face) ? b.cells[dir] - 1 : 0;
        f2[dir] = 2 * r.lo[dir];
        c[t0] = c0, f2[t0] = 2 * c0 + 1;
        c[t1] = c1, f2[t1] = 2 * c1 + 1;
        if (include && !include(b, c)) continue;
        const Ijk g2 = map.map_doubled(f2);
        Ijk e{0, 0, 0};  // the donor cell
        for (int a = 0; a < 3; ++a) e[a] = (g2[a] - 1) / 2;
        e[ddir] = face_is_max(itf.donor_face) ? d.cells[ddir] - 1 : 0;
        const double la = cell_lengths(b, c)[dir], lb = cell_lengths(d, e)[ddir];
        if (!(la > 0.0 && lb > 0.0)) continue;
        const double s = std::max(la / lb, lb / la);
        if (s > q.max_stretching[dir]) {
          q.max_stretching[dir] = s;
          q.max_stretching_at[dir] = {b.id, c};
        }
      }
  }
}

}  // namespace

GridQuality grid_quality(const MultiBlock& mb) {
  return grid_quality(mb, Include{});
}

GridQuality grid_quality(const MultiBlock& mb, const Include& include) {
  GridQuality q;
  q.min_volume = q.min_first_cell = std::numeric_limits<double>::infinity();
  q.max_volume = -q.min_volume;
  for (const Block& b : mb.blocks) {
    if (!b.has_coordinates()) continue;
    q.cells += b.num_cells();
    interface_stretching(mb, b, q, include);
    std::vector<V3> len(std::size_t(b.num_cells()));
    auto at = [&](int i, int j, int k) -> V3& {
      return len[(std::size_t(k) * b.cells[1] + j) * b.cells[0] + i];
    };
    for (int k = 0; k < b.cells[2]; ++k)
      for (int j = 0; j < b.cells[1]; ++j)
        for (int i = 0; i < b.cells[0]; ++i) {
          const double v = cell_volume(b, i, j, k);
          if (v < q.min_volume) q.min_volume_at = {b.id, {i, j, k}};
          q.min_volume = std::min(q.min_volume, v);
          q.max_volume = std::max(q.max_volume, v);
          const V3 l = at(i, j, k) = cell_lengths(b, {i, j, k});
          const double lmin = std::min({l[0], l[1], l[2]});
          if (lmin > 0.0)
            q.max_aspect_ratio = std::max(q.max_aspect_ratio, std::max({l[0], l[1], l[2]}) / lmin);
        }
    for (int k = 0; k < b.cells[2]; ++k)
      for (int j = 0; j < b.cells[1]; ++j)
        for (int i = 0; i < b.cells[0]; ++i)
          for (int d = 0; d < 3; ++d) {
            Ijk n{i, j, k};
            if (++n[d] >= b.cells[d]) continue;
            if (include && !include(b, {i, j, k})) continue;
            const double a = at(i, j, k)[d], c = at(n[0], n[1], n[2])[d];
            if (!(a > 0.0 && c > 0.0)) continue;
            if (const double r = std::max(a / c, c / a); r > q.max_stretching[d]) {
              q.max_stretching[d] = r;
              q.max_stretching_at[d] = {b.id, {i, j, k}};
            }
          }
    for (const Patch& p : b.patches) {
      q.boundary_nodes += patch_nodes(p);
      if (p.kind != BcKind::Wall) continue;
      q.wall_nodes += patch_nodes(p);
      wall_faces(b, p, q);
    }
  }
  return q;
}

std::string GridQuality::report(const MultiBlock& mb) const {
  std::ostringstream s;
  s << "cells " << cells << " in " << mb.blocks.size() << " blocks, wall nodes " << wall_nodes
    << ", boundary nodes " << boundary_nodes << "\n";
  s << "cell volume min " << min_volume << " (";
  if (min_volume_at.block >= 0) s << cell_name(mb.blocks[min_volume_at.block], min_volume_at.cell);
  s << "), max " << max_volume << "\n";
  s << "max aspect ratio " << max_aspect_ratio << ", max stretching i/j/k " << max_stretching[0]
    << " / " << max_stretching[1] << " / " << max_stretching[2]
    << " (within blocks and across interfaces)\n";
  for (int d = 0; d < 3; ++d)
    if (max_stretching_at[d].block >= 0)
      s << "  max stretching "
        << "ijk"[d] << " at "
        << cell_name(mb.blocks[max_stretching_at[d].block], max_stretching_at[d].cell) << "\n";
  s << "wall: first cell height " << min_first_cell << " .. " << max_first_cell
    << ", min orthogonality (cos) " << min_wall_orthogonality << "\n";
  if (min_wall_orthogonality_at.block >= 0)
    s << "  min orthogonality at "
      << cell_name(mb.blocks[min_wall_orthogonality_at.block], min_wall_orthogonality_at.cell)
      << "\n";
  if (max_first_cell_at.block >= 0)
    s << "  max first cell at "
      << cell_name(mb.blocks[max_first_cell_at.block], max_first_cell_at.cell) << "\n";
  return s.str();
}

std::string cell_position(const MultiBlock& mb, const CellRef& c) {
  return cell_name(mb.blocks[std::size_t(c.block)], c.cell);
}

namespace {

// Largest corner angle (degrees) of the six faces of cell c.
double max_corner_angle(const Block& b, const Ijk& c) {
  double worst = 0.0;
  for (int d = 0; d < 3; ++d)
    for (int s = 0; s < 2; ++s) {
      const double* n[4];
      face_nodes(b, c, d, s, n);
      for (int m = 0; m < 4; ++m) {
        const V3 u = sub(n[(m + 1) % 4], n[m]), v = sub(n[(m + 3) % 4], n[m]);
        const double nu = norm(u), nv = norm(v);
        if (!(nu > 0.0 && nv > 0.0)) return 180.0;  // a collapsed edge
        worst = std::max(worst, std::acos(std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0)));
      }
    }
  return worst * 180.0 / M_PI;
}

}  // namespace

std::vector<FlatCorner> flat_corner_cells(const MultiBlock& mb, double max_angle, std::size_t keep,
                                          long& count) {
  std::vector<FlatCorner> out;
  count = 0;
  for (const Block& b : mb.blocks) {
    if (!b.has_coordinates()) continue;
    for (int k = 0; k < b.cells[2]; ++k)
      for (int j = 0; j < b.cells[1]; ++j)
        for (int i = 0; i < b.cells[0]; ++i) {
          const double a = max_corner_angle(b, {i, j, k});
          if (a <= max_angle) continue;
          ++count;
          out.push_back({{b.id, {i, j, k}}, a});
        }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const FlatCorner& a, const FlatCorner& b) { return a.angle > b.angle; });
  if (out.size() > keep) out.resize(keep);
  return out;
}

void check_cell_volumes(const MultiBlock& mb, const std::string& when) {
  for (const Block& b : mb.blocks) {
    if (!b.has_coordinates()) continue;
    for (int k = 0; k < b.cells[2]; ++k)
      for (int j = 0; j < b.cells[1]; ++j)
        for (int i = 0; i < b.cells[0]; ++i) {
          const double v = cell_volume(b, i, j, k);
          if (!(v > 0.0)) {
            std::ostringstream s;
            s << "folded grid " << when << ": " << cell_name(b, {i, j, k}) << " has volume " << v;
            throw RunError(s.str());
          }
        }
  }
}

double min_volume_ratio(const MultiBlock& deformed, const MultiBlock& reference) {
  FLAPWING_ASSERT(deformed.blocks.size() == reference.blocks.size());
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t n = 0; n < deformed.blocks.size(); ++n) {
    const Block &b = deformed.blocks[n], &a = reference.blocks[n];
    if (!b.has_coordinates()) continue;
    FLAPWING_ASSERT(a.cells == b.cells && a.has_coordinates());
    for (int k = 0; k < b.cells[2]; ++k)
      for (int j = 0; j < b.cells[1]; ++j)
        for (int i = 0; i < b.cells[0]; ++i)
          r = std::min(r, cell_volume(b, i, j, k) / cell_volume(a, i, j, k));
  }
  return r;
}

}  // namespace flapwing::mesh

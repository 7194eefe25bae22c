#include "mesh/wall_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "mesh/metrics.hpp"
#include "mesh/naca.hpp"

namespace flapwing::mesh {

namespace {

using NodeKey = std::array<long long, 3>;

NodeKey key_of(const double* x, double tol) {
  return {std::llround(x[0] / tol), std::llround(x[1] / tol), std::llround(x[2] / tol)};
}

// Calls fn(face_node_index, tangential directions t0, t1) for every face of a patch: the face
// of direction d whose lowest node is n.
template <class Fn>
void for_each_patch_face(const Patch& p, Fn&& fn) {
  const int d = face_dir(p.face);
  const int t0 = (d + 1) % 3, t1 = (d + 2) % 3;
  Ijk n;
  n[d] = p.range.lo[d];
  for (n[t1] = p.range.lo[t1]; n[t1] < p.range.hi[t1]; ++n[t1])
    for (n[t0] = p.range.lo[t0]; n[t0] < p.range.hi[t0]; ++n[t0]) fn(n, d, t0, t1);
}

}  // namespace

WallGeometry wall_geometry(const MultiBlock& mb, double symmetry_y, double tolerance) {
  WallGeometry g;
  std::map<std::pair<NodeKey, NodeKey>, int> edges;
  std::map<NodeKey, bool> on_plane;
  for (const Block& b : mb.blocks)
    for (const Patch& p : b.patches) {
      if (p.kind != BcKind::Wall) continue;
      for_each_patch_face(p, [&](const Ijk& n, int d, int t0, int t1) {
        double s[3];
        face_area(b, d, n[0], n[1], n[2], s);
        // The area vector points along +d: into the fluid at a min face, into the solid at a
        // max face.
        const double sign = face_is_max(p.face) ? -1.0 : 1.0;
        Ijk c[4] = {n, n, n, n};
        c[1][t0] += 1;
        c[2][t0] += 1, c[2][t1] += 1;
        c[3][t1] += 1;
        double centre[3] = {0.0, 0.0, 0.0};
        NodeKey k[4];
        for (int a = 0; a < 4; ++a) {
          const double* x = b.node(c[a][0], c[a][1], c[a][2]);
          for (int e = 0; e < 3; ++e) centre[e] += 0.25 * x[e];
          k[a] = key_of(x, tolerance);
          on_plane[k[a]] = std::abs(x[1] - symmetry_y) <= tolerance;
        }
        centre[1] -= symmetry_y;
        g.volume += sign * (centre[0] * s[0] + centre[1] * s[1] + centre[2] * s[2]) / 3.0;
        g.area += std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
        ++g.faces;
        for (int a = 0; a < 4; ++a) ++edges[std::minmax(k[a], k[(a + 1) % 4])];
      });
    }
  for (const auto& [e, count] : edges)
    if (count == 1 && !(on_plane[e.first] && on_plane[e.second])) ++g.open_edges;
  return g;
}

double naca_section_deviation(const MultiBlock& mb, double thickness, double chord, double y_max,
                              double x_le, double z_c) {
  double worst = 0.0;
  for (const Block& b : mb.blocks)
    for (const Patch& p : b.patches) {
      if (p.kind != BcKind::Wall) continue;
      for (int k = p.range.lo[2]; k <= p.range.hi[2]; ++k)
        for (int j = p.range.lo[1]; j <= p.range.hi[1]; ++j)
          for (int i = p.range.lo[0]; i <= p.range.hi[0]; ++i) {
            const double* x = b.node(i, j, k);
            const double s = (x[0] - x_le) / chord;
            if (x[1] < 0.0 || x[1] > y_max || s < 0.0 || s > 1.0) continue;
            const double yt = chord * naca00_half_thickness(s, thickness);
            worst = std::max(worst, std::abs(std::abs(x[2] - z_c) - yt));
          }
    }
  return worst;
}

}  // namespace flapwing::mesh

#include "io/cgns_ranges.hpp"

#include <algorithm>
#include <cstdlib>

namespace flapwing::io::detail {

using mesh::Ijk;
using mesh::NodeRange;

NodeRange normalized(const CgnsRange& r) {
  NodeRange n;
  for (int d = 0; d < 3; ++d) {
    n.lo[d] = int(std::min(r[d], r[d + 3])) - 1;
    n.hi[d] = int(std::max(r[d], r[d + 3])) - 1;
  }
  return n;
}

CgnsRange to_cgns(const NodeRange& r) {
  return {r.lo[0] + 1, r.lo[1] + 1, r.lo[2] + 1, r.hi[0] + 1, r.hi[1] + 1, r.hi[2] + 1};
}

std::optional<mesh::Face> face_of(const NodeRange& r, const Ijk& nodes) {
  std::optional<mesh::Face> face;
  for (int d = 0; d < 3; ++d) {
    if (r.lo[d] < 0 || r.hi[d] >= nodes[d] || r.lo[d] > r.hi[d]) return std::nullopt;
    if (r.lo[d] != r.hi[d]) continue;
    if (face || (r.lo[d] != 0 && r.lo[d] != nodes[d] - 1)) return std::nullopt;
    face = mesh::make_face(d, r.lo[d] == nodes[d] - 1 && nodes[d] > 1);
  }
  return face;
}

namespace {

std::optional<int> normal_of_face_centres(const NodeRange& r, CGNS_ENUMT(GridLocation_t) location,
                                          const Ijk& nodes) {
  switch (location) {
    case CGNS_ENUMV(IFaceCenter):
      return 0;
    case CGNS_ENUMV(JFaceCenter):
      return 1;
    case CGNS_ENUMV(KFaceCenter):
      return 2;
    default:
      break;
  }
  std::optional<int> at_min;  // a collapsed tangential direction of one cell is ambiguous
  for (int d = 0; d < 3; ++d) {
    if (r.lo[d] != r.hi[d]) continue;
    if (r.lo[d] == nodes[d] - 1) return d;
    if (r.lo[d] == 0 && !at_min) at_min = d;
  }
  return at_min;
}

}  // namespace

std::optional<NodeRange> face_centres_to_nodes(const CgnsRange& cgns,
                                               CGNS_ENUMT(GridLocation_t) location,
                                               const Ijk& nodes) {
  NodeRange r = normalized(cgns);
  const std::optional<int> normal = normal_of_face_centres(r, location, nodes);
  if (!normal) return std::nullopt;
  for (int d = 0; d < 3; ++d) {
    if (d != *normal) r.hi[d] += 1;
  }
  return r;
}

Ijk donor_node(const Ijk& n, const CgnsRange& range, const CgnsRange& donor,
               const std::array<int, 3>& t) {
  Ijk m{0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    const int b = std::abs(t[a]) - 1;
    const int sign = t[a] > 0 ? 1 : -1;
    m[b] = int(donor[b]) - 1 + sign * (n[a] - (int(range[a]) - 1));
  }
  return m;
}

bool valid_transform(const std::array<int, 3>& t) {
  bool seen[3] = {false, false, false};
  for (int v : t) {
    const int b = std::abs(v) - 1;
    if (b < 0 || b > 2 || seen[b]) return false;
    seen[b] = true;
  }
  return true;
}

CgnsRange donor_range_for_writing(const mesh::Interface& c) {
  NodeRange d = c.donor_range;
  for (int b = 0; b < 3; ++b) {
    if (d.lo[b] > d.hi[b]) std::swap(d.lo[b], d.hi[b]);
  }
  CgnsRange out{};
  for (int a = 0; a < 3; ++a) {
    const int b = std::abs(c.transform.t[a]) - 1;
    const bool reversed = c.transform.t[a] < 0;
    out[b] = (reversed ? d.hi[b] : d.lo[b]) + 1;
    out[b + 3] = (reversed ? d.lo[b] : d.hi[b]) + 1;
  }
  return out;
}

}  // namespace flapwing::io::detail

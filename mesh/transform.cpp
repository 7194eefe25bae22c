#include "mesh/transform.hpp"

#include <cstdlib>

namespace flapwing::mesh {

bool Transform::valid() const {
  bool seen[3] = {false, false, false};
  for (int a = 0; a < 3; ++a) {
    const int b = std::abs(t[a]) - 1;
    if (b < 0 || b > 2 || seen[b]) return false;
    seen[b] = true;
  }
  return true;
}

int Transform::matrix(int b, int a) const {
  return (std::abs(t[a]) - 1 == b) ? (t[a] > 0 ? 1 : -1) : 0;
}

Ijk Transform::apply(const Ijk& d) const {
  Ijk r{0, 0, 0};
  for (int a = 0; a < 3; ++a) r[std::abs(t[a]) - 1] += (t[a] > 0 ? d[a] : -d[a]);
  return r;
}

Transform Transform::inverse() const {
  Transform inv;
  for (int a = 0; a < 3; ++a) {
    const int b = std::abs(t[a]) - 1;
    inv.t[b] = (t[a] > 0 ? 1 : -1) * (a + 1);
  }
  return inv;
}

Ijk IndexMap::map_node(const Ijk& n) const {
  const Ijk d = transform.apply({n[0] - begin[0], n[1] - begin[1], n[2] - begin[2]});
  return {d[0] + donor_begin[0], d[1] + donor_begin[1], d[2] + donor_begin[2]};
}

Ijk IndexMap::map_doubled(const Ijk& d2) const {
  const Ijk d =
      transform.apply({d2[0] - 2 * begin[0], d2[1] - 2 * begin[1], d2[2] - 2 * begin[2]});
  return {d[0] + 2 * donor_begin[0], d[1] + 2 * donor_begin[1], d[2] + 2 * donor_begin[2]};
}

}  // namespace flapwing::mesh

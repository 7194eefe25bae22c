#pragma once
// Template part of halo.hpp.
#include <string>

#include "mesh/error.hpp"

namespace flapwing::mesh {

template <class Fn>
void for_each_ghost(const Ijk& cells, const Interface& itf, const Ijk& donor_cells, Fn&& fn) {
  const int n = face_dir(itf.face);
  const bool hi = face_is_max(itf.face);
  const int t0 = (n + 1) % 3, t1 = (n + 2) % 3;
  const IndexMap map = itf.index_map();
  for (int depth = 1; depth <= kGhost; ++depth)
    for (int b = itf.range.lo[t1]; b < itf.range.hi[t1]; ++b)
      for (int a = itf.range.lo[t0]; a < itf.range.hi[t0]; ++a) {
        Ijk g{0, 0, 0};
        g[n] = hi ? cells[n] - 1 + depth : -depth;
        g[t0] = a;
        g[t1] = b;
        const Ijk d2 = map.map_doubled({2 * g[0] + 1, 2 * g[1] + 1, 2 * g[2] + 1});
        const Ijk d{(d2[0] - 1) / 2, (d2[1] - 1) / 2, (d2[2] - 1) / 2};
        for (int c = 0; c < 3; ++c)
          if (d2[c] < 1 || d[c] >= donor_cells[c])
            throw InputError("interface '" + itf.name + "' on face " + face_name(itf.face) +
                             ": ghost cell maps outside the donor's cells (donor too thin or "
                             "Transform inconsistent)");
        fn(g, d);
      }
}

}  // namespace flapwing::mesh

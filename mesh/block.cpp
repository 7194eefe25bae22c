#include "mesh/block.hpp"

#include <algorithm>
#include <sstream>

#include "mesh/error.hpp"

namespace flapwing::mesh {

const char* bc_name(BcKind k) {
  switch (k) {
    case BcKind::Wall: return "wall";
    case BcKind::Farfield: return "farfield";
    case BcKind::Symmetry: return "symmetry";
    case BcKind::Outlet: return "outlet";
    case BcKind::Inlet: return "inlet";
  }
  return "?";
}

NodeRange sorted(const NodeRange& r) {
  NodeRange s;
  for (int d = 0; d < 3; ++d) {
    s.lo[d] = std::min(r.lo[d], r.hi[d]);
    s.hi[d] = std::max(r.lo[d], r.hi[d]);
  }
  return s;
}

void normalize_interface(Interface& itf) {
  const IndexMap map = itf.index_map();
  itf.range = sorted(itf.range);
  itf.donor_range.lo = map.map_node(itf.range.lo);
  itf.donor_range.hi = map.map_node(itf.range.hi);
}

bool face_of_range(const NodeRange& r, const Ijk& cells, Face& face) {
  int found = 0;
  for (int d = 0; d < 3; ++d) {
    if (r.lo[d] != r.hi[d]) continue;
    if (r.lo[d] == 0 || r.lo[d] == cells[d]) {
      face = make_face(d, r.lo[d] == cells[d]);
      ++found;
    }
  }
  return found == 1;
}

namespace {

std::string where(const std::string& source, const Block& b, Face f) {
  return source + ": zone '" + b.name + "' face " + face_name(f);
}

// Tangential cell box of a face range: cells lo..hi-1 in the two directions other than `dir`.
struct FaceCells {
  int t0, t1;  // the tangential directions
  int lo0, hi0, lo1, hi1;
};

FaceCells face_cells(const NodeRange& r, int dir) {
  FaceCells c;
  c.t0 = (dir + 1) % 3;
  c.t1 = (dir + 2) % 3;
  if (c.t0 > c.t1) std::swap(c.t0, c.t1);
  c.lo0 = r.lo[c.t0];
  c.hi0 = r.hi[c.t0];
  c.lo1 = r.lo[c.t1];
  c.hi1 = r.hi[c.t1];
  return c;
}

void check_range_in_block(const NodeRange& r, const Block& b, Face f, const std::string& what,
                          const std::string& source) {
  for (int d = 0; d < 3; ++d) {
    if (r.lo[d] < 0 || r.hi[d] > b.cells[d] || r.lo[d] > r.hi[d])
      throw InputError(where(source, b, f) + ": " + what + " range " + to_string(r) +
                       " lies outside the zone (" + std::to_string(b.cells[0] + 1) + " x " +
                       std::to_string(b.cells[1] + 1) + " x " + std::to_string(b.cells[2] + 1) +
                       " nodes)");
  }
}

// Adds 1 to the coverage count of every face cell in `r`; reports overlaps.
void cover(std::vector<int>& count, int n0, const NodeRange& r, int dir, const Block& b, Face f,
           const std::string& what, const std::string& source) {
  const FaceCells c = face_cells(r, dir);
  for (int q = c.lo1; q < c.hi1; ++q)
    for (int p = c.lo0; p < c.hi0; ++p) {
      int& n = count[std::size_t(q) * n0 + p];
      if (++n > 1)
        throw InputError(where(source, b, f) + ": " + what + " range " + to_string(r) +
                         " overlaps another boundary condition or interface");
    }
}

void check_interface(const MultiBlock& mb, const Block& b, const Interface& itf,
                     const std::string& source) {
  const std::string w = where(source, b, itf.face) + ": interface '" + itf.name + "'";
  if (itf.donor < 0 || itf.donor >= int(mb.blocks.size()))
    throw InputError(w + ": unknown donor zone");
  if (!itf.transform.valid())
    throw InputError(w + ": Transform [" + std::to_string(itf.transform.t[0]) + ", " +
                     std::to_string(itf.transform.t[1]) + ", " +
                     std::to_string(itf.transform.t[2]) + "] is not a signed permutation");
  const Block& d = mb.blocks[itf.donor];
  const NodeRange dr = sorted(itf.donor_range);
  const Ijk ext = itf.transform.apply({itf.range.hi[0] - itf.range.lo[0],
                                       itf.range.hi[1] - itf.range.lo[1],
                                       itf.range.hi[2] - itf.range.lo[2]});
  for (int k = 0; k < 3; ++k) {
    if (ext[k] != itf.donor_range.hi[k] - itf.donor_range.lo[k])
      throw InputError(w + ": PointRange " + to_string(itf.range) + " does not match donor '" +
                       d.name + "' PointRangeDonor " + to_string(itf.donor_range) +
                       " under its Transform (sizes or orientation differ)");
  }
  Face df;
  if (!face_of_range(dr, d.cells, df))
    throw InputError(w + ": PointRangeDonor " + to_string(itf.donor_range) +
                     " is not on a face of donor zone '" + d.name + "'");
  check_range_in_block(dr, d, df, "donor", source);
  // Stepping out of this block across the face must step into the donor.
  const int n = face_dir(itf.face);
  Ijk out{0, 0, 0};
  out[n] = face_is_max(itf.face) ? 1 : -1;
  const Ijk into = itf.transform.apply(out);
  const int dn = face_dir(df);
  const int expect = face_is_max(df) ? -1 : 1;
  if (into[dn] != expect)
    throw InputError(w + ": Transform maps the outward direction of face " +
                     face_name(itf.face) + " out of donor face " + face_name(df) + " of '" +
                     d.name + "' instead of into it");
  if (d.cells[dn] < kGhost)
    throw InputError(w + ": donor zone '" + d.name + "' has fewer than " +
                     std::to_string(kGhost) + " cells normal to the interface");
}

}  // namespace

void validate_topology(const MultiBlock& mb, const std::string& source) {
  for (const Block& b : mb.blocks) {
    for (int d = 0; d < 3; ++d)
      if (b.cells[d] < 1)
        throw InputError(source + ": zone '" + b.name + "' has no cells in direction " +
                         std::string(1, "ijk"[d]));
    for (int f = 0; f < 6; ++f) {
      const Face face = static_cast<Face>(f);
      const int dir = face_dir(face);
      const int t0 = (dir == 0) ? 1 : 0, t1 = (dir == 2) ? 1 : 2;
      const int n0 = b.cells[t0], n1 = b.cells[t1];
      std::vector<int> count(std::size_t(n0) * n1, 0);
      for (const Patch& p : b.patches) {
        if (p.face != face) continue;
        check_range_in_block(p.range, b, face, "boundary condition '" + p.name + "'", source);
        cover(count, n0, p.range, dir, b, face, "boundary condition '" + p.name + "'", source);
      }
      for (const Interface& itf : b.interfaces) {
        if (itf.face != face) continue;
        check_range_in_block(itf.range, b, face, "interface '" + itf.name + "'", source);
        check_interface(mb, b, itf, source);
        cover(count, n0, itf.range, dir, b, face, "interface '" + itf.name + "'", source);
      }
      for (int q = 0; q < n1; ++q)
        for (int p = 0; p < n0; ++p) {
          if (count[std::size_t(q) * n0 + p] != 0) continue;
          Ijk c{0, 0, 0};
          c[dir] = face_is_max(face) ? b.cells[dir] + 1 : 1;
          c[t0] = p + 1;
          c[t1] = q + 1;
          std::ostringstream s;
          s << where(source, b, face) << ": face cell (" << c[0] << ", " << c[1] << ", " << c[2]
            << ") has no boundary condition or interface (missing BC on this face)";
          throw InputError(s.str());
        }
    }
  }
}

void complete_interfaces(MultiBlock& mb) {
  std::vector<std::pair<int, Interface>> added;
  for (const Block& b : mb.blocks) {
    for (const Interface& itf : b.interfaces) {
      if (itf.donor < 0 || itf.donor >= int(mb.blocks.size()) || !itf.transform.valid())
        continue;  // reported by validate_topology
      const NodeRange want_range = sorted(itf.donor_range);
      bool found = false;
      for (const Interface& r : mb.blocks[itf.donor].interfaces)
        if (r.donor == b.id && sorted(r.range) == want_range) found = true;
      for (const auto& [blk, r] : added)
        if (blk == itf.donor && r.donor == b.id && r.range == want_range) found = true;
      if (found) continue;
      Interface r;
      r.name = itf.name + "_reverse";
      r.donor = b.id;
      r.range = itf.donor_range;
      r.donor_range = itf.range;
      r.transform = itf.transform.inverse();
      normalize_interface(r);
      Face f;
      if (face_of_range(r.range, mb.blocks[itf.donor].cells, f)) r.face = f;
      r.donor_face = itf.face;
      added.emplace_back(itf.donor, r);
    }
  }
  for (auto& [blk, r] : added) mb.blocks[blk].interfaces.push_back(std::move(r));
}

}  // namespace flapwing::mesh

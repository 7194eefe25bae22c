#include "mesh/wing_blocks.hpp"

#include <algorithm>
#include <map>

#include "mesh/error.hpp"
#include "mesh/wing_grid.hpp"

namespace flapwing::mesh {

namespace {

struct Lattice {
  std::array<std::vector<int>, 3> planes;  // 0, cuts..., cells[d]
  int count(int d) const { return int(planes[d].size()) - 1; }
  int id(const Ijk& a) const { return (a[2] * count(1) + a[1]) * count(0) + a[0]; }
  Ijk lo(const Ijk& a) const { return {planes[0][a[0]], planes[1][a[1]], planes[2][a[2]]}; }
  Ijk hi(const Ijk& a) const {
    return {planes[0][a[0] + 1], planes[1][a[1] + 1], planes[2][a[2] + 1]};
  }
};

// Intersection of two node boxes; false when it has no positive extent in both tangential
// directions of a face of direction `dir`.
bool intersect(const NodeRange& a, const NodeRange& b, int dir, NodeRange& out) {
  for (int d = 0; d < 3; ++d) {
    out.lo[d] = std::max(a.lo[d], b.lo[d]);
    out.hi[d] = std::min(a.hi[d], b.hi[d]);
    if (out.lo[d] > out.hi[d]) return false;
    if (d != dir && out.lo[d] == out.hi[d]) return false;
  }
  return true;
}

NodeRange shift(const NodeRange& r, const Ijk& by) {
  NodeRange s = r;
  for (int d = 0; d < 3; ++d) {
    s.lo[d] -= by[d];
    s.hi[d] -= by[d];
  }
  return s;
}

// Node box of face f of a block occupying [lo, hi].
NodeRange face_box(const Ijk& lo, const Ijk& hi, Face f) {
  NodeRange r{lo, hi};
  const int d = face_dir(f);
  r.lo[d] = r.hi[d] = face_is_max(f) ? hi[d] : lo[d];
  return r;
}

void make_names_unique(Block& b) {
  std::map<std::string, int> seen;
  for (Patch& p : b.patches)
    if (int n = ++seen[p.name]; n > 1) p.name += "_" + std::to_string(n);
  for (Interface& i : b.interfaces)
    if (int n = ++seen[i.name]; n > 1) i.name += "_" + std::to_string(n);
}

// The zone interface `itf` restricted to the part of the zone face box `mine` of piece `self`,
// split by the pieces that hold its donor side.
void add_zone_interface(const Interface& itf, const NodeRange& mine, const Lattice& lat,
                        const std::vector<Block>& pieces, Block& self, const Ijk& self_lo) {
  const int dir = face_dir(itf.face);
  NodeRange part;
  if (!intersect(sorted(itf.range), mine, dir, part)) return;
  const IndexMap to_donor = itf.index_map();
  const NodeRange image = sorted({to_donor.map_node(part.lo), to_donor.map_node(part.hi)});
  const IndexMap back{itf.transform.inverse(), to_donor.map_node(part.lo), part.lo};
  const int ddir = face_dir(itf.donor_face);
  for (int ak = 0; ak < lat.count(2); ++ak)
    for (int aj = 0; aj < lat.count(1); ++aj)
      for (int ai = 0; ai < lat.count(0); ++ai) {
        const Ijk a{ai, aj, ak};
        NodeRange dpart;
        if (!intersect(image, face_box(lat.lo(a), lat.hi(a), itf.donor_face), ddir, dpart))
          continue;
        // Back to this side: the receiving sub-range and the donor nodes of its corners.
        const NodeRange recv = sorted({back.map_node(dpart.lo), back.map_node(dpart.hi)});
        Interface s;
        s.donor = lat.id(a);
        s.name = std::string(face_name(itf.face)) + "_to_" + pieces[s.donor].name;
        s.face = itf.face;
        s.range = shift(recv, self_lo);
        s.donor_face = itf.donor_face;
        const Ijk dlo = lat.lo(a);
        s.donor_range = shift({to_donor.map_node(recv.lo), to_donor.map_node(recv.hi)}, dlo);
        s.transform = itf.transform;
        self.interfaces.push_back(s);
      }
}

}  // namespace

namespace {

Lattice make_lattice(const Block& zone, const ZoneCuts& cuts) {
  Lattice lat;
  for (int d = 0; d < 3; ++d) {
    lat.planes[d] = {0};
    for (int c : cuts.at[d]) {
      if (c <= lat.planes[d].back() || c >= zone.cells[d])
        throw InputError("split_zone: cuts must be ascending and inside the zone");
      lat.planes[d].push_back(c);
    }
    lat.planes[d].push_back(zone.cells[d]);
  }
  return lat;
}

// The nodes of the piece at lattice position a.
Block make_piece(const Block& zone, const Lattice& lat, const Ijk& a, std::string name) {
  const Ijk lo = lat.lo(a), hi = lat.hi(a);
  Block b;
  b.id = b.zone = lat.id(a);
  b.name = std::move(name);
  b.cells = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  b.xyz.resize(std::size_t(3) * b.num_nodes());
  for (int k = 0; k <= b.cells[2]; ++k)
    for (int j = 0; j <= b.cells[1]; ++j)
      for (int i = 0; i <= b.cells[0]; ++i)
        std::copy_n(zone.node(lo[0] + i, lo[1] + j, lo[2] + k), 3, b.node(i, j, k));
  return b;
}

// Face `face` of the piece at a: an identity interface at a cut, else the zone's patches and
// interfaces restricted to it.
void piece_face(const Block& zone, const Lattice& lat, const Ijk& a, Face face,
                std::vector<Block>& pieces) {
  const Ijk lo = lat.lo(a);
  Block& b = pieces[lat.id(a)];
  const int d = face_dir(face);
  const NodeRange mine = face_box(lo, lat.hi(a), face);
  Ijk na = a;
  na[d] += face_is_max(face) ? 1 : -1;
  if (na[d] >= 0 && na[d] < lat.count(d)) {
    Interface s;
    s.donor = lat.id(na);
    s.name = std::string(face_name(face)) + "_to_" + pieces[s.donor].name;
    s.face = face;
    s.range = shift(mine, lo);
    s.donor_face = make_face(d, !face_is_max(face));
    s.donor_range = shift(mine, lat.lo(na));
    b.interfaces.push_back(s);
    return;
  }
  for (const Patch& p : zone.patches) {
    NodeRange part;
    if (p.face != face || !intersect(p.range, mine, d, part)) continue;
    Patch q = p;
    q.range = shift(part, lo);
    q.name = p.family + "_" + face_name(face);
    b.patches.push_back(q);
  }
  for (const Interface& itf : zone.interfaces)
    if (itf.face == face) add_zone_interface(itf, mine, lat, pieces, b, lo);
}

}  // namespace

MultiBlock split_zone(const Block& zone, const ZoneCuts& cuts,
                      const std::function<std::string(int, int, int)>& name) {
  const Lattice lat = make_lattice(zone, cuts);
  for (const Interface& itf : zone.interfaces) FLAPWING_ASSERT(itf.donor == zone.id);
  MultiBlock mb;
  mb.blocks.resize(std::size_t(lat.count(0)) * lat.count(1) * lat.count(2));
  auto each = [&](auto&& f) {
    for (int ak = 0; ak < lat.count(2); ++ak)
      for (int aj = 0; aj < lat.count(1); ++aj)
        for (int ai = 0; ai < lat.count(0); ++ai) f(Ijk{ai, aj, ak});
  };
  each([&](const Ijk& a) {
    mb.blocks[lat.id(a)] = make_piece(zone, lat, a, name(a[0], a[1], a[2]));
  });
  each([&](const Ijk& a) {
    for (int f = 0; f < 6; ++f) piece_face(zone, lat, a, static_cast<Face>(f), mb.blocks);
    make_names_unique(mb.blocks[lat.id(a)]);
  });
  return mb;
}

MultiBlock split_wing_zone(const Block& zone, const WingGridSpec& s, const std::string& beyond) {
  ZoneCuts cuts;
  const int ni = zone.cells[0];
  cuts.at[0] = {s.n_wake, ni / 2, ni - s.n_wake};
  for (int q = 1; q < s.normal_blocks; ++q) cuts.at[1].push_back(q * s.n_normal / s.normal_blocks);
  for (int q = 1; q < s.span_blocks; ++q) cuts.at[2].push_back(q * s.n_span / s.span_blocks);
  cuts.at[2].push_back(s.n_span);
  auto name = [&](int ai, int aj, int ak) {
    static const char* seg[] = {"wake_upper", "wing_upper", "wing_lower", "wake_lower"};
    std::string n = seg[ai];
    n += ak < s.span_blocks ? "_span" + std::to_string(ak + 1) : "_" + beyond;
    if (s.normal_blocks > 1) n += "_layer" + std::to_string(aj + 1);
    return n;
  };
  return split_zone(zone, cuts, name);
}

}  // namespace flapwing::mesh

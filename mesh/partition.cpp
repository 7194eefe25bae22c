#include "mesh/partition.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "mesh/error.hpp"

namespace flapwing::mesh {

namespace {

long box_cells(const PieceBox& b) { return long(b.cells[0]) * b.cells[1] * b.cells[2]; }

// Longest-processing-time-first assignment: biggest piece to the least loaded rank.
std::vector<int> assign(const std::vector<PieceBox>& boxes, int ranks, std::vector<long>& load) {
  std::vector<int> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return box_cells(boxes[a]) > box_cells(boxes[b]); });
  load.assign(ranks, 0);
  std::vector<int> owner(boxes.size(), 0);
  for (int p : order) {
    const int r = int(std::min_element(load.begin(), load.end()) - load.begin());
    owner[p] = r;
    load[r] += box_cells(boxes[p]);
  }
  return owner;
}

double imbalance_of(const std::vector<long>& load) {
  const double total = std::accumulate(load.begin(), load.end(), 0.0);
  const double mean = total / double(load.size());
  return mean > 0 ? double(*std::max_element(load.begin(), load.end())) / mean - 1.0 : 0.0;
}

// Splits the largest splittable box in two along its longest splittable direction.
bool split_largest(std::vector<PieceBox>& boxes, int min_cells) {
  int best = -1, best_dir = -1;
  for (int p = 0; p < int(boxes.size()); ++p) {
    int dir = -1;
    for (int d = 0; d < 3; ++d)
      if (boxes[p].cells[d] >= 2 * min_cells && (dir < 0 || boxes[p].cells[d] > boxes[p].cells[dir]))
        dir = d;
    if (dir < 0) continue;
    if (best < 0 || box_cells(boxes[p]) > box_cells(boxes[best])) {
      best = p;
      best_dir = dir;
    }
  }
  if (best < 0) return false;
  PieceBox a = boxes[best], b = boxes[best];
  a.cells[best_dir] = boxes[best].cells[best_dir] / 2;
  b.cells[best_dir] = boxes[best].cells[best_dir] - a.cells[best_dir];
  b.offset[best_dir] += a.cells[best_dir];
  boxes[best] = a;
  boxes.insert(boxes.begin() + best + 1, b);
  return true;
}

// Does the piece contain the zone face on which `r` (zone node range) lies?
bool piece_has_face(const PieceBox& p, const Block& zone, Face f) {
  const int d = face_dir(f);
  return face_is_max(f) ? p.offset[d] + p.cells[d] == zone.cells[d] : p.offset[d] == 0;
}

// Clips a sorted zone face range to the tangential extent of a piece; false if no cell remains.
bool clip(const NodeRange& r, Face f, const PieceBox& p, NodeRange& out) {
  const int d = face_dir(f);
  out = r;
  for (int t = 0; t < 3; ++t) {
    if (t == d) continue;
    out.lo[t] = std::max(r.lo[t], p.offset[t]);
    out.hi[t] = std::min(r.hi[t], p.offset[t] + p.cells[t]);
    if (out.lo[t] >= out.hi[t]) return false;
  }
  return true;
}

NodeRange shift(const NodeRange& r, const Ijk& off) {
  NodeRange s = r;
  for (int d = 0; d < 3; ++d) {
    s.lo[d] -= off[d];
    s.hi[d] -= off[d];
  }
  return s;
}

void add_zone_interfaces(const MultiBlock& zones, const std::vector<PieceBox>& boxes, int p,
                         Block& piece) {
  const PieceBox& bp = boxes[p];
  const Block& za = zones.blocks[bp.zone];
  for (const Interface& itf : za.interfaces) {
    if (!piece_has_face(bp, za, itf.face)) continue;
    NodeRange r;
    if (!clip(itf.range, itf.face, bp, r)) continue;
    const IndexMap fwd = itf.index_map();
    const IndexMap inv{itf.transform.inverse(), itf.donor_range.lo, itf.range.lo};
    const NodeRange d = sorted({fwd.map_node(r.lo), fwd.map_node(r.hi)});
    const Block& zb = zones.blocks[itf.donor];
    for (int q = 0; q < int(boxes.size()); ++q) {
      if (boxes[q].zone != itf.donor || !piece_has_face(boxes[q], zb, itf.donor_face)) continue;
      NodeRange dq;
      if (!clip(d, itf.donor_face, boxes[q], dq)) continue;
      const NodeRange rq = sorted({inv.map_node(dq.lo), inv.map_node(dq.hi)});
      Interface out;
      out.name = itf.name;
      out.donor = q;
      out.face = itf.face;
      out.donor_face = itf.donor_face;
      out.transform = itf.transform;
      out.range = shift(rq, bp.offset);
      out.donor_range = shift({fwd.map_node(rq.lo), fwd.map_node(rq.hi)}, boxes[q].offset);
      piece.interfaces.push_back(out);
    }
  }
}

void add_cut_interfaces(const std::vector<PieceBox>& boxes, int p, Block& piece) {
  const PieceBox& a = boxes[p];
  for (int q = 0; q < int(boxes.size()); ++q) {
    const PieceBox& b = boxes[q];
    if (q == p || b.zone != a.zone) continue;
    for (int d = 0; d < 3; ++d) {
      const bool a_below = a.offset[d] + a.cells[d] == b.offset[d];
      const bool a_above = b.offset[d] + b.cells[d] == a.offset[d];
      if (!a_below && !a_above) continue;
      NodeRange z;  // shared face in zone node indices
      bool overlap = true;
      for (int t = 0; t < 3; ++t) {
        if (t == d) {
          z.lo[t] = z.hi[t] = a_below ? b.offset[d] : a.offset[d];
          continue;
        }
        z.lo[t] = std::max(a.offset[t], b.offset[t]);
        z.hi[t] = std::min(a.offset[t] + a.cells[t], b.offset[t] + b.cells[t]);
        if (z.lo[t] >= z.hi[t]) overlap = false;
      }
      if (!overlap) continue;
      Interface itf;
      itf.name = "cut";
      itf.donor = q;
      itf.face = make_face(d, a_below);
      itf.donor_face = make_face(d, !a_below);
      itf.range = shift(z, a.offset);
      itf.donor_range = shift(z, b.offset);
      piece.interfaces.push_back(itf);
    }
  }
}

void copy_coordinates(const Block& zone, const PieceBox& box, Block& piece) {
  piece.xyz.resize(std::size_t(3) * piece.num_nodes());
  for (int k = 0; k <= box.cells[2]; ++k)
    for (int j = 0; j <= box.cells[1]; ++j)
      for (int i = 0; i <= box.cells[0]; ++i) {
        const double* s = zone.node(i + box.offset[0], j + box.offset[1], k + box.offset[2]);
        double* t = piece.node(i, j, k);
        t[0] = s[0];
        t[1] = s[1];
        t[2] = s[2];
      }
}

}  // namespace

std::vector<PieceBox> cut_zones(const MultiBlock& zones, const PartitionOptions& opt) {
  FLAPWING_ASSERT(opt.ranks >= 1);
  std::vector<PieceBox> boxes;
  for (const Block& z : zones.blocks) boxes.push_back({z.id, {0, 0, 0}, z.cells});
  if (opt.min_pieces > 0) {
    // Fixed pieces: cut only by size, never by the rank count, so that every rank count sees the
    // same pieces (and the same implicit lines).
    while (int(boxes.size()) < opt.min_pieces && split_largest(boxes, opt.min_cells)) {
    }
    return boxes;
  }
  for (int iter = 0; iter < 64 * opt.ranks + 64; ++iter) {
    std::vector<long> load;
    assign(boxes, opt.ranks, load);
    if (int(boxes.size()) >= opt.ranks && imbalance_of(load) <= opt.max_imbalance) break;
    if (!split_largest(boxes, opt.min_cells)) break;
  }
  return boxes;
}

Partition partition(const MultiBlock& zones, const PartitionOptions& opt, int rank) {
  const std::vector<PieceBox> boxes = cut_zones(zones, opt);
  Partition part;
  part.owner = assign(boxes, opt.ranks, part.load);
  part.imbalance = imbalance_of(part.load);
  std::vector<int> pieces_of_zone(zones.blocks.size(), 0), seen(zones.blocks.size(), 0);
  for (const PieceBox& b : boxes) ++pieces_of_zone[b.zone];
  for (int p = 0; p < int(boxes.size()); ++p) {
    const PieceBox& box = boxes[p];
    const Block& zone = zones.blocks[box.zone];
    Block piece;
    piece.id = p;
    piece.name = zone.name;
    if (pieces_of_zone[box.zone] > 1) piece.name += ".p" + std::to_string(seen[box.zone]);
    ++seen[box.zone];
    piece.cells = box.cells;
    piece.zone = box.zone;
    piece.zone_offset = box.offset;
    for (int zp = 0; zp < int(zone.patches.size()); ++zp) {
      const Patch& pt = zone.patches[zp];
      NodeRange r;
      if (!piece_has_face(box, zone, pt.face) || !clip(pt.range, pt.face, box, r)) continue;
      Patch local = pt;
      local.range = shift(r, box.offset);
      local.zone_patch = zp;
      piece.patches.push_back(local);
    }
    add_zone_interfaces(zones, boxes, p, piece);
    add_cut_interfaces(boxes, p, piece);
    if (part.owner[p] == rank) {
      if (zone.has_coordinates()) copy_coordinates(zone, box, piece);
      part.local.push_back(p);
    }
    part.pieces.blocks.push_back(std::move(piece));
  }
  return part;
}

std::string Partition::summary() const {
  std::ostringstream s;
  s << pieces.blocks.size() << " pieces on " << load.size() << " ranks; cells per rank:";
  for (long l : load) s << " " << l;
  s.precision(3);
  s << "; imbalance " << 100.0 * imbalance << " %";
  return s.str();
}

}  // namespace flapwing::mesh

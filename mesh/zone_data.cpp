#include "mesh/zone_data.hpp"

#include "mesh/error.hpp"

namespace flapwing::mesh {

namespace {

long zone_cell(const Block& zone, int i, int j, int k) {
  return (long(k) * zone.cells[1] + j) * zone.cells[0] + i;
}

constexpr int kAllZones = -1;

bool in_zone(const Block& piece, int zone) {
  return zone == kAllZones || piece.zone == zone;
}

// Unpacks the root's gathered buffer: pieces of `zone` (or of all zones) in rank order,
// ascending ids within a rank.
template <class Size, class Place>
void unpack(const Partition& part, int zone, const std::vector<double>& all,
            const std::vector<int>& counts, const Comm& comm, Size&& piece_size, Place&& place) {
  long offset = 0;
  for (int r = 0; r < comm.size(); ++r) {
    long used = 0;
    for (const Block& p : part.pieces.blocks) {
      if (part.owner[p.id] != r || !in_zone(p, zone)) continue;
      place(p, all.data() + offset + used);
      used += piece_size(p);
    }
    FLAPWING_ASSERT(used == counts[r]);
    offset += counts[r];
  }
}

// The pieces' cells of `zone` (or of all zones) gathered on the root into zone arrays.
std::vector<std::vector<double>> gather_cells(const Partition& part, const MultiBlock& zones,
                                              const std::vector<const CellField*>& fields,
                                              const Comm& comm, int zone) {
  FLAPWING_ASSERT(fields.size() == part.local.size());
  const int nvar = comm.max(fields.empty() ? 0 : fields[0]->nvar());
  std::vector<double> mine;
  for (std::size_t l = 0; l < part.local.size(); ++l) {
    const Block& p = part.pieces.blocks[part.local[l]];
    if (!in_zone(p, zone)) continue;
    for (int k = 0; k < p.cells[2]; ++k)
      for (int j = 0; j < p.cells[1]; ++j)
        for (int i = 0; i < p.cells[0]; ++i) {
          const double* v = (*fields[l])(i, j, k);
          mine.insert(mine.end(), v, v + nvar);
        }
  }
  std::vector<int> counts;
  const std::vector<double> all = comm.gather(mine, &counts);
  std::vector<double>().swap(mine);  // the root then holds the gathered and the zone arrays only
  std::vector<std::vector<double>> out(zones.blocks.size());
  if (!comm.is_root()) return out;
  for (const Block& z : zones.blocks)
    if (zone == kAllZones || z.id == zone) out[z.id].assign(std::size_t(z.num_cells()) * nvar, 0.0);
  unpack(
      part, zone, all, counts, comm, [nvar](const Block& p) { return p.num_cells() * nvar; },
      [&](const Block& p, const double* src) {
        const Block& z = zones.blocks[p.zone];
        for (int k = 0; k < p.cells[2]; ++k)
          for (int j = 0; j < p.cells[1]; ++j)
            for (int i = 0; i < p.cells[0]; ++i, src += nvar) {
              double* dst = &out[p.zone][zone_cell(z, i + p.zone_offset[0], j + p.zone_offset[1],
                                                   k + p.zone_offset[2]) *
                                         nvar];
              for (int v = 0; v < nvar; ++v) dst[v] = src[v];
            }
      });
  return out;
}

// The same for node arrays (3 per node).
std::vector<std::vector<double>> gather_nodes(
    const Partition& part, const MultiBlock& zones,
    const std::vector<const std::vector<double>*>& piece_xyz, const Comm& comm, int zone) {
  FLAPWING_ASSERT(piece_xyz.size() == part.local.size());
  std::vector<double> mine;
  for (std::size_t l = 0; l < part.local.size(); ++l) {
    const Block& p = part.pieces.blocks[part.local[l]];
    FLAPWING_ASSERT(long(piece_xyz[l]->size()) == 3 * p.num_nodes());
    if (in_zone(p, zone)) mine.insert(mine.end(), piece_xyz[l]->begin(), piece_xyz[l]->end());
  }
  std::vector<int> counts;
  const std::vector<double> all = comm.gather(mine, &counts);
  std::vector<double>().swap(mine);  // the root then holds the gathered and the zone arrays only
  std::vector<std::vector<double>> out(zones.blocks.size());
  if (!comm.is_root()) return out;
  for (const Block& z : zones.blocks)
    if (zone == kAllZones || z.id == zone) out[z.id].assign(std::size_t(3) * z.num_nodes(), 0.0);
  unpack(
      part, zone, all, counts, comm, [](const Block& p) { return 3 * p.num_nodes(); },
      [&](const Block& p, const double* src) {
        const Block& z = zones.blocks[p.zone];
        for (int k = 0; k <= p.cells[2]; ++k)
          for (int j = 0; j <= p.cells[1]; ++j)
            for (int i = 0; i <= p.cells[0]; ++i, src += 3) {
              double* dst =
                  &out[p.zone][3 * z.node_index(i + p.zone_offset[0], j + p.zone_offset[1],
                                                k + p.zone_offset[2])];
              dst[0] = src[0];
              dst[1] = src[1];
              dst[2] = src[2];
            }
      });
  return out;
}

std::vector<const std::vector<double>*> piece_coordinates(const Partition& part) {
  std::vector<const std::vector<double>*> xyz;
  for (int id : part.local) xyz.push_back(&part.pieces.blocks[id].xyz);
  return xyz;
}

}  // namespace

std::vector<std::vector<double>> gather_zone_cells(const Partition& part, const MultiBlock& zones,
                                                   const std::vector<const CellField*>& fields,
                                                   const Comm& comm) {
  return gather_cells(part, zones, fields, comm, kAllZones);
}

std::vector<double> gather_zone_cells(const Partition& part, const MultiBlock& zones,
                                      const std::vector<const CellField*>& fields, const Comm& comm,
                                      int zone) {
  FLAPWING_ASSERT(zone >= 0 && zone < int(zones.blocks.size()));
  return std::move(gather_cells(part, zones, fields, comm, zone)[zone]);
}

std::vector<std::vector<double>> gather_zone_nodes(const Partition& part, const MultiBlock& zones,
                                                   const Comm& comm) {
  return gather_nodes(part, zones, piece_coordinates(part), comm, kAllZones);
}

std::vector<double> gather_zone_nodes(const Partition& part, const MultiBlock& zones,
                                      const Comm& comm, int zone) {
  return gather_zone_nodes(part, zones, piece_coordinates(part), comm, zone);
}

std::vector<std::vector<double>> gather_zone_nodes(
    const Partition& part, const MultiBlock& zones,
    const std::vector<const std::vector<double>*>& piece_xyz, const Comm& comm) {
  return gather_nodes(part, zones, piece_xyz, comm, kAllZones);
}

std::vector<double> gather_zone_nodes(const Partition& part, const MultiBlock& zones,
                                      const std::vector<const std::vector<double>*>& piece_xyz,
                                      const Comm& comm, int zone) {
  FLAPWING_ASSERT(zone >= 0 && zone < int(zones.blocks.size()));
  return std::move(gather_nodes(part, zones, piece_xyz, comm, zone)[zone]);
}

std::vector<double> extract_piece_nodes(const std::vector<double>& zone_xyz, const Block& zone,
                                        const Block& piece) {
  FLAPWING_ASSERT(long(zone_xyz.size()) == 3 * zone.num_nodes());
  std::vector<double> out(std::size_t(3) * piece.num_nodes());
  double* dst = out.data();
  for (int k = 0; k <= piece.cells[2]; ++k)
    for (int j = 0; j <= piece.cells[1]; ++j)
      for (int i = 0; i <= piece.cells[0]; ++i, dst += 3) {
        const double* src =
            &zone_xyz[3 * zone.node_index(i + piece.zone_offset[0], j + piece.zone_offset[1],
                                          k + piece.zone_offset[2])];
        dst[0] = src[0];
        dst[1] = src[1];
        dst[2] = src[2];
      }
  return out;
}

void extract_piece_cells(const std::vector<double>& zone_cells, const Block& zone,
                         const Block& piece, CellField& field) {
  const int nvar = field.nvar();
  FLAPWING_ASSERT(long(zone_cells.size()) == zone.num_cells() * nvar);
  for (int k = 0; k < piece.cells[2]; ++k)
    for (int j = 0; j < piece.cells[1]; ++j)
      for (int i = 0; i < piece.cells[0]; ++i) {
        const double* src =
            &zone_cells[zone_cell(zone, i + piece.zone_offset[0], j + piece.zone_offset[1],
                                  k + piece.zone_offset[2]) *
                        nvar];
        double* dst = field(i, j, k);
        for (int v = 0; v < nvar; ++v) dst[v] = src[v];
      }
}

}  // namespace flapwing::mesh

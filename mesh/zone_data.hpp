#pragma once
// Moving data between the pieces of a partition and whole zones (the input file's blocks):
// gathered on the root for output and checkpoints, extracted on every rank at restart. Zone
// arrays are cell-major with the components of a cell adjacent, i fastest, no ghosts.
#include <functional>
#include <vector>

#include "mesh/comm.hpp"
#include "mesh/field.hpp"
#include "mesh/partition.hpp"

namespace flapwing::mesh {

// fields[l] belongs to piece part.local[l]. Returns on the root one array per zone of
// `zones` (cells x nvar); empty vectors elsewhere.
std::vector<std::vector<double>> gather_zone_cells(const Partition& part, const MultiBlock& zones,
                                                   const std::vector<const CellField*>& fields,
                                                   const Comm& comm);
// Node coordinates of every zone on the root, from the pieces' coordinates (3 per node).
std::vector<std::vector<double>> gather_zone_nodes(const Partition& part, const MultiBlock& zones,
                                                   const Comm& comm);

// The same for one zone (index into zones.blocks): its array on the root, empty elsewhere. A
// writer that takes the zones one by one so holds one zone at a time, not the grid.
std::vector<double> gather_zone_cells(const Partition& part, const MultiBlock& zones,
                                      const std::vector<const CellField*>& fields, const Comm& comm,
                                      int zone);
std::vector<double> gather_zone_nodes(const Partition& part, const MultiBlock& zones,
                                      const Comm& comm, int zone);
// A zone array gathered when asked for (collective: every rank asks for the same zones in the
// same order; the root gets the array, the others an empty one).
using ZoneGather = std::function<std::vector<double>(int zone)>;

// The same for node arrays other than the pieces' own coordinates (e.g. earlier time levels of
// a moving grid): piece_xyz[l] belongs to piece part.local[l] (3 per node).
std::vector<std::vector<double>> gather_zone_nodes(
    const Partition& part, const MultiBlock& zones,
    const std::vector<const std::vector<double>*>& piece_xyz, const Comm& comm);
std::vector<double> gather_zone_nodes(const Partition& part, const MultiBlock& zones,
                                      const std::vector<const std::vector<double>*>& piece_xyz,
                                      const Comm& comm, int zone);
// The nodes of piece `piece` cut from its zone's node array (3 per node).
std::vector<double> extract_piece_nodes(const std::vector<double>& zone_xyz, const Block& zone,
                                        const Block& piece);

// Fills the interior of `field` (piece `piece`) from its zone's array.
void extract_piece_cells(const std::vector<double>& zone_cells, const Block& zone,
                         const Block& piece, CellField& field);

}  // namespace flapwing::mesh

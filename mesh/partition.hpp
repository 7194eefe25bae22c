#pragma once
// Blocks to ranks. Zones of the input are first cut into pieces (split along their longest
// index direction) until every rank can get work and the load imbalance is within tolerance;
// pieces are then assigned to ranks by cell count (longest processing time first). The pieces
// carry the patches and 1-to-1 interfaces of their zone, plus identity interfaces at the cuts.
//
// The pieces depend only on the grid, the rank count and the settings, never on timing, so
// every rank computes the same partition without communication. Implicit line solves end at
// piece boundaries: runs that must agree to round-off across rank counts fix the pieces with
// `min_pieces`: then zones are cut (largest first) until there are that many pieces, whatever
// the rank count, and only the assignment to ranks changes.
#include <string>
#include <vector>

#include "mesh/block.hpp"

namespace flapwing::mesh {

struct PartitionOptions {
  int ranks = 1;
  int min_pieces = 0;          // > 0: exactly these pieces for any rank count (see above)
  double max_imbalance = 0.10; // max load / mean load - 1
  int min_cells = 4;           // a cut never leaves a piece thinner than this many cells
};

struct Partition {
  MultiBlock pieces;       // all pieces, topology on every rank; coordinates where owned
  std::vector<int> owner;  // owner[piece] = rank
  std::vector<long> load;  // cells per rank
  double imbalance = 0.0;  // max load / mean load - 1
  std::vector<int> local;  // pieces owned by this rank, ascending
  std::string summary() const;
};

// Partitions `zones` (with coordinates; every rank passes the same zones) and keeps the node
// coordinates of the pieces owned by `rank` only.
Partition partition(const MultiBlock& zones, const PartitionOptions& opt, int rank);

// The cell boxes only: piece p of zone zone_of[p] covers cells [offset, offset + cells).
struct PieceBox {
  int zone;
  Ijk offset;
  Ijk cells;
};
std::vector<PieceBox> cut_zones(const MultiBlock& zones, const PartitionOptions& opt);

}  // namespace flapwing::mesh

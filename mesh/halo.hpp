#pragma once
// Halo exchange of cell data across 1-to-1 interfaces: the kGhost ghost layers next to every
// interface are filled from the donor's interior cells (through the CGNS Transform, so rotated
// and flipped neighbours and self-connections work). Between ranks: non-blocking MPI; inside a
// rank: direct copies. Ghosts next to physical boundaries are the flow solver's business
// (ghost states); edge and corner ghosts (outside two faces at once) are not filled.
#include <vector>

#include "mesh/comm.hpp"
#include "mesh/field.hpp"
#include "mesh/partition.hpp"

namespace flapwing::mesh {

class HaloExchange {
 public:
  HaloExchange(const Partition& part, const Comm& comm);

  // fields[l] belongs to piece part.local[l]; all must have the same nvar.
  void exchange(std::vector<CellField>& fields) const;
  void exchange(std::vector<CellField*>& fields) const;

  long ghost_cells() const;  // ghost cells filled per exchange on this rank

 private:
  struct Copy {  // receive (local piece slot, cell offset) <- donor (local piece slot, cell)
    int recv_slot;
    long recv_cell;
    int donor_slot;
    long donor_cell;
  };
  struct Channel {  // one neighbour rank
    int rank;
    std::vector<std::pair<int, long>> send;  // (local slot, cell) packed in this order
    std::vector<std::pair<int, long>> recv;  // (local slot, cell) unpacked in this order
  };
  Comm comm_;
  std::vector<Copy> local_;
  std::vector<Channel> channels_;
};

// Linear cell offset (in cells, as CellView::cell) of cell (i, j, k) of a block with `cells`.
long cell_offset(const Ijk& cells, int i, int j, int k);

// Calls fn(ghost_cell, donor_cell) for every ghost cell next to interface `itf` of a block with
// `cells`, donor of `donor_cells`, in a canonical order. Throws InputError if a mapped donor
// cell falls outside the donor's interior.
template <class Fn>
void for_each_ghost(const Ijk& cells, const Interface& itf, const Ijk& donor_cells, Fn&& fn);

}  // namespace flapwing::mesh

#include "mesh/halo_impl.hpp"

#pragma once
// Cutting one structured zone into blocks: the zone's patches and 1-to-1 interfaces (also
// those onto the zone itself, as a C-grid wake cut) are distributed over the blocks, and the
// cuts become identity interfaces.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "mesh/block.hpp"

namespace flapwing::mesh {

// cuts[d]: the interior cut planes along direction d (cell-node indices, ascending, excluding
// 0 and cells[d]). The zone's interfaces may only point at the zone itself (donor 0).
// Block names come from name(ai, aj, ak), the block's position in the cut lattice.
struct ZoneCuts {
  std::array<std::vector<int>, 3> at;
};
MultiBlock split_zone(const Block& zone, const ZoneCuts& cuts,
                      const std::function<std::string(int, int, int)>& name);

}  // namespace flapwing::mesh

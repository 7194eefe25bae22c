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

// A wing zone (C-H or C-O) cut at both trailing edges and the leading edge, at the tip and
// at spec.span_blocks / spec.normal_blocks: blocks wake_upper, wing_upper, wing_lower,
// wake_lower + "_span<n>" along the wing, + "_" + beyond past the tip, + "_layer<n>".
struct WingGridSpec;
MultiBlock split_wing_zone(const Block& zone, const WingGridSpec& spec, const std::string& beyond);

}  // namespace flapwing::mesh

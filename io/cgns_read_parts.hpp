#pragma once
// Private: the pieces of read_case (boundary conditions and connectivity of one zone).
#include <cgnslib.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/cgns_file.hpp"
#include "mesh/block.hpp"

namespace flapwing::io::detail {

struct BaseRef {
  const CgnsFile& file;
  int B = 1;
  std::string path;  // "/<base name>"
  std::string zone_path(const mesh::Block& b) const { return path + "/" + b.name; }
};

// Family name -> BC type of its FamilyBC_t (nullopt if the family has none).
using FamilyTypes = std::map<std::string, std::optional<CGNS_ENUMT(BCType_t)>>;
FamilyTypes read_families(const BaseRef& base);

// Reads ZoneBC of zone Z into block.patches (block.cells must be set).
void read_patches(const BaseRef& base, int Z, const FamilyTypes& families, mesh::Block& block);

// Reads the GridConnectivity1to1 nodes of zone Z into block.interfaces; `blocks` gives the
// names and sizes of all zones (donors). Rejects general GridConnectivity_t nodes.
void read_interfaces(const BaseRef& base, int Z, const std::vector<mesh::Block>& blocks,
                     mesh::Block& block);

}  // namespace flapwing::io::detail

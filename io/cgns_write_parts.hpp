#pragma once
// Private: writers of the CGNS nodes shared by case files and solution files.
#include <cgnslib.h>

#include <map>
#include <string>
#include <vector>

#include "io/cgns_file.hpp"
#include "mesh/block.hpp"

namespace flapwing::io::detail {

int write_base(const CgnsFile& f, int cell_dim);  // base "Base", physical dimension 3
// Zone of `nodes` vertices (2 or 3 directions). Returns the zone index.
int write_zone(const CgnsFile& f, int B, const std::string& name, const std::vector<int>& nodes);
// Coordinates (3 interleaved values per node, i fastest) as CoordinateX/Y/Z in grid `grid`;
// "GridCoordinates" is the zone's default grid.
void write_coordinates(const CgnsFile& f, int B, int Z, const std::string& zone,
                       const std::string& grid, const std::vector<int>& nodes,
                       const std::vector<double>& xyz);

// DimensionalExponents of the DataArray at `path` ("/Base/<zone>/<parent>/<name>") when its
// name is a SIDS quantity flapwing writes (coordinates, density, velocity, pressure, ...); the
// data themselves are nondimensional (DataClass NormalizedByUnknownDimensional of the base).
void write_exponents(const CgnsFile& f, const std::string& path);

// Family of a patch as written: its own, or one family per BC kind when it has none.
std::string family_of(const mesh::Patch& p);
// Family_t with FamilyBC_t for every family of the patches; InputError if a family name is
// used for two BC kinds.
void write_families(const CgnsFile& f, int B, const std::map<std::string, mesh::BcKind>& families);
std::map<std::string, mesh::BcKind> families_of(const CgnsFile& f, const mesh::MultiBlock& grid);

// BC_t and GridConnectivity1to1_t names are made unique within the zone ("_2", "_3" appended).
void write_patches(const CgnsFile& f, int B, int Z, const mesh::Block& block);
void write_interfaces(const CgnsFile& f, int B, int Z, const mesh::MultiBlock& grid,
                      const mesh::Block& block);
// Writes the settings Descriptor_t of base B (unless the text is empty); with `replace` (files
// opened for modification) an existing one is deleted first.
void write_settings_descriptor(const CgnsFile& f, int B, const std::string& text, bool replace);
// FamilyName_t under the node cg_goto points to.
void write_family_name(const CgnsFile& f, const std::string& node, const std::string& family);

}  // namespace flapwing::io::detail

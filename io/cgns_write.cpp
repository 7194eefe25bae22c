// write_case and write_settings.
#include <set>

#include "io/cgns_case.hpp"
#include "io/cgns_write_parts.hpp"
#include "mesh/error.hpp"

namespace flapwing::io {

using detail::CgnsFile;

namespace {

// Checked before the file is created, so that a bad grid leaves no file behind.
void check_zone_names(const std::string& path, const mesh::MultiBlock& grid) {
  std::set<std::string> names;
  for (const auto& b : grid.blocks) {
    if (b.name.empty() || b.name.size() > 32 || b.name.find('/') != std::string::npos) {
      throw InputError(path + ": /Base: zone name '" + b.name + "' is not a valid CGNS name");
    }
    if (!names.insert(b.name).second) {
      throw InputError(path + ": /Base/" + b.name + ": zone name used twice");
    }
  }
}

std::vector<int> node_counts(const mesh::Block& b) {
  const mesh::Ijk n = b.nodes();
  return {n[0], n[1], n[2]};
}

}  // namespace

void write_case(const std::string& path, const mesh::MultiBlock& grid,
                const std::string& settings_toml) {
  mesh::MultiBlock complete = grid;
  mesh::complete_interfaces(complete);
  check_zone_names(path, complete);
  CgnsFile f(path, CG_MODE_WRITE);
  const int B = detail::write_base(f, 3);
  detail::write_families(f, B, detail::families_of(f, complete));
  for (const auto& b : complete.blocks) {
    FLAPWING_ASSERT(b.has_coordinates());
    const int Z = detail::write_zone(f, B, b.name, node_counts(b));
    detail::write_coordinates(f, B, Z, b.name, "GridCoordinates", node_counts(b), b.xyz);
    detail::write_patches(f, B, Z, b);
    detail::write_interfaces(f, B, Z, complete, b);
  }
  detail::write_settings_descriptor(f, B, settings_toml, false);
  f.close();
}

void write_settings(const std::string& path, const std::string& settings_toml) {
  CgnsFile f(path, CG_MODE_MODIFY);
  int nbases = 0;
  f.check(cg_nbases(f.fn(), &nbases), "/", "cannot count CGNSBase_t nodes");
  if (nbases < 1) f.fail("/", "no CGNSBase_t node");
  detail::write_settings_descriptor(f, 1, settings_toml, true);
  f.close();
}

}  // namespace flapwing::io

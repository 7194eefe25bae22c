#include "io/cgns_write_parts.hpp"

#include <array>
#include <set>

#include "io/cgns_bc.hpp"
#include "io/cgns_case.hpp"
#include "io/cgns_ranges.hpp"
#include "mesh/error.hpp"

namespace flapwing::io::detail {

int write_base(const CgnsFile& f, int cell_dim) {
  int B = 0;
  f.check(cg_base_write(f.fn(), "Base", cell_dim, 3, &B), "/Base", "cannot write CGNSBase_t");
  // flapwing works in nondimensional quantities; the base-level DataClass applies to all data.
  f.check(cg_goto(f.fn(), B, "end"), "/Base", "cannot open the base");
  f.check(cg_dataclass_write(CGNS_ENUMV(NormalizedByUnknownDimensional)), "/Base/DataClass",
          "cannot write DataClass");
  return B;
}

int write_zone(const CgnsFile& f, int B, const std::string& name, const std::vector<int>& nodes) {
  const int dim = int(nodes.size());
  std::vector<cgsize_t> size(3 * dim, 0);
  for (int d = 0; d < dim; ++d) {
    size[d] = nodes[d];
    size[dim + d] = nodes[d] - 1;
  }
  int Z = 0;
  f.check(cg_zone_write(f.fn(), B, name.c_str(), size.data(), CGNS_ENUMV(Structured), &Z),
          "/Base/" + name, "cannot write Zone_t");
  return Z;
}

void write_coordinates(const CgnsFile& f, int B, int Z, const std::string& zone,
                       const std::string& grid, const std::vector<int>& nodes,
                       const std::vector<double>& xyz) {
  std::vector<cgsize_t> dims(nodes.begin(), nodes.end());
  long n = 1;
  for (int v : nodes) n *= v;
  FLAPWING_ASSERT(long(xyz.size()) == 3 * n);
  const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  const std::string node = "/Base/" + zone + "/" + grid;
  int G = 0;
  if (grid != "GridCoordinates") {
    f.check(cg_grid_write(f.fn(), B, Z, grid.c_str(), &G), node, "cannot write GridCoordinates_t");
  }
  std::vector<double> values(n);
  for (int d = 0; d < 3; ++d) {
    for (long p = 0; p < n; ++p) values[p] = xyz[3 * p + d];
    if (G == 0) {
      int C = 0;
      f.check(cg_coord_write(f.fn(), B, Z, CGNS_ENUMV(RealDouble), names[d], values.data(), &C),
              node, "cannot write coordinates");
      continue;
    }
    f.check(cg_goto(f.fn(), B, "Zone_t", Z, "GridCoordinates_t", G, "end"), node,
            "cannot open GridCoordinates_t");
    f.check(cg_array_write(names[d], CGNS_ENUMV(RealDouble), int(dims.size()), dims.data(),
                           values.data()),
            node, "cannot write coordinates");
  }
  for (const char* name : names) write_exponents(f, node + "/" + name);
}

namespace {

// Exponents of mass, length, time, temperature, angle.
const std::map<std::string, std::array<float, 5>>& sids_exponents() {
  static const std::map<std::string, std::array<float, 5>> table = {
      {"CoordinateX", {0, 1, 0, 0, 0}},
      {"CoordinateY", {0, 1, 0, 0, 0}},
      {"CoordinateZ", {0, 1, 0, 0, 0}},
      {"Density", {1, -3, 0, 0, 0}},
      {"VelocityX", {0, 1, -1, 0, 0}},
      {"VelocityY", {0, 1, -1, 0, 0}},
      {"VelocityZ", {0, 1, -1, 0, 0}},
      {"MomentumX", {1, -2, -1, 0, 0}},
      {"MomentumY", {1, -2, -1, 0, 0}},
      {"MomentumZ", {1, -2, -1, 0, 0}},
      {"Pressure", {1, -1, -2, 0, 0}},
      {"Temperature", {0, 0, 0, 1, 0}},
      {"EnergyStagnationDensity", {1, -1, -2, 0, 0}},
      {"ViscosityEddy", {1, -1, -1, 0, 0}},
      {"Mach", {0, 0, 0, 0, 0}},
      {"CoefPressure", {0, 0, 0, 0, 0}},
      {"SkinFrictionX", {1, -1, -2, 0, 0}},
      {"SkinFrictionY", {1, -1, -2, 0, 0}},
      {"SkinFrictionZ", {1, -1, -2, 0, 0}}};
  return table;
}

}  // namespace

void write_exponents(const CgnsFile& f, const std::string& path) {
  const auto it = sids_exponents().find(path.substr(path.find_last_of('/') + 1));
  if (it == sids_exponents().end()) return;
  f.check(cg_gopath(f.fn(), path.c_str()), path, "cannot open DataArray_t");
  f.check(cg_exponents_write(CGNS_ENUMV(RealSingle), it->second.data()),
          path + "/DimensionalExponents", "cannot write");
}

std::string family_of(const mesh::Patch& p) {
  return valid_node_name(p.family.empty() ? default_family(p.kind) : p.family);
}

std::map<std::string, mesh::BcKind> families_of(const CgnsFile& f, const mesh::MultiBlock& grid) {
  std::map<std::string, mesh::BcKind> families;
  for (const auto& b : grid.blocks) {
    for (const auto& p : b.patches) {
      const auto [it, added] = families.emplace(family_of(p), p.kind);
      if (!added && it->second != p.kind) {
        f.fail("/Base/" + it->first,
               "family used for two BC kinds (" + std::string(mesh::bc_name(it->second)) + ", " +
                   mesh::bc_name(p.kind) + "; patch " + b.name + "/" + p.name + ")");
      }
    }
  }
  return families;
}

void write_families(const CgnsFile& f, int B, const std::map<std::string, mesh::BcKind>& families) {
  for (const auto& [name, kind] : families) {
    int F = 0, BC = 0;
    f.check(cg_family_write(f.fn(), B, name.c_str(), &F), "/Base/" + name, "cannot write Family_t");
    f.check(cg_fambc_write(f.fn(), B, F, "FamilyBC", bc_type_of(kind), &BC),
            "/Base/" + name + "/FamilyBC", "cannot write FamilyBC_t");
  }
}

void write_family_name(const CgnsFile& f, const std::string& node, const std::string& family) {
  f.check(cg_famname_write(family.c_str()), node + "/FamilyName", "cannot write FamilyName_t");
}

namespace {

// Valid CGNS names, unique among siblings: repeated names get "_2", "_3", ... appended.
template <class Item>
std::vector<std::string> unique_names(const std::vector<Item>& items, const char* fallback) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const std::string base =
        valid_node_name(items[k].name.empty() ? fallback + std::to_string(k + 1) : items[k].name);
    std::string name = base;
    for (int n = 2; used.count(name); ++n) {
      const std::string suffix = "_" + std::to_string(n);
      name = base.substr(0, 32 - suffix.size()) + suffix;
    }
    used.insert(name);
    names.push_back(name);
  }
  return names;
}

}  // namespace

void write_patches(const CgnsFile& f, int B, int Z, const mesh::Block& block) {
  const std::vector<std::string> names = unique_names(block.patches, "bc");
  for (std::size_t k = 0; k < block.patches.size(); ++k) {
    const mesh::Patch& p = block.patches[k];
    const std::string& name = names[k];
    const std::string node = "/Base/" + block.name + "/ZoneBC/" + name;
    const CgnsRange r = to_cgns(p.range);
    int BC = 0;
    f.check(cg_boco_write(f.fn(), B, Z, name.c_str(), CGNS_ENUMV(FamilySpecified),
                          CGNS_ENUMV(PointRange), 2, r.data(), &BC),
            node, "cannot write BC_t");
    f.check(cg_goto(f.fn(), B, "Zone_t", Z, "ZoneBC_t", 1, "BC_t", BC, "end"), node,
            "cannot open BC_t");
    write_family_name(f, node, family_of(p));
  }
}

void write_interfaces(const CgnsFile& f, int B, int Z, const mesh::MultiBlock& grid,
                      const mesh::Block& block) {
  const std::vector<std::string> names = unique_names(block.interfaces, "conn");
  for (std::size_t k = 0; k < block.interfaces.size(); ++k) {
    const mesh::Interface& c = block.interfaces[k];
    const std::string& name = names[k];
    const std::string node = "/Base/" + block.name + "/ZoneGridConnectivity/" + name;
    if (!valid_transform(c.transform.t)) f.fail(node, "invalid Transform");
    if (c.donor < 0 || c.donor >= int(grid.blocks.size())) f.fail(node, "invalid donor block");
    const CgnsRange r = to_cgns(c.range), d = donor_range_for_writing(c);
    const std::string donor = grid.blocks[c.donor].name;
    int I = 0;
    f.check(cg_1to1_write(f.fn(), B, Z, name.c_str(), donor.c_str(), r.data(), d.data(),
                          c.transform.t.data(), &I),
            node, "cannot write GridConnectivity1to1_t");
  }
}

void write_settings_descriptor(const CgnsFile& f, int B, const std::string& text, bool replace) {
  const std::string node = std::string("/Base/") + kSettingsDescriptor;
  f.check(cg_goto(f.fn(), B, "end"), "/Base", "cannot open the base");
  int n = 0;
  if (replace) {
    f.check(cg_ndescriptors(&n), "/Base", "cannot count Descriptor_t nodes");
    for (int D = 1; D <= n; ++D) {
      char name[33] = {0};
      char* old = nullptr;
      f.check(cg_descriptor_read(D, name, &old), "/Base", "cannot read Descriptor_t");
      cg_free(old);
      if (cgns_name(name) != kSettingsDescriptor) continue;
      f.check(cg_delete_node(kSettingsDescriptor), node, "cannot replace Descriptor_t");
      break;
    }
  }
  if (text.empty()) return;
  f.check(cg_descriptor_write(kSettingsDescriptor, text.c_str()), node,
          "cannot write Descriptor_t");
}

}  // namespace flapwing::io::detail

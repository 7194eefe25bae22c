// read_case: zones, coordinates, reference values and settings of the first CGNS base; the BCs
// and connectivity come from cgns_read_bc.cpp and cgns_read_conn.cpp.
#include <cstring>
#include <string>
#include <vector>

#include "io/cgns_case.hpp"
#include "io/cgns_read_parts.hpp"

namespace flapwing::io {

using detail::BaseRef;
using detail::cgns_name;
using detail::CgnsFile;

namespace {

std::string open_first_base(const CgnsFile& f) {
  int nbases = 0;
  f.check(cg_nbases(f.fn(), &nbases), "/", "cannot count CGNSBase_t nodes");
  if (nbases < 1) f.fail("/", "no CGNSBase_t node");
  char name[33] = {0};
  int cell_dim = 0, phys_dim = 0;
  f.check(cg_base_read(f.fn(), 1, name, &cell_dim, &phys_dim), "/", "cannot read CGNSBase_t 1");
  const std::string path = "/" + cgns_name(name);
  if (cell_dim == 3 && phys_dim == 3) return path;
  // The base sets the dimensions of all its zones: name the first zone too.
  std::string node = path;
  int nzones = 0;
  char zone[33] = {0};
  cgsize_t size[9] = {0};
  if (cg_nzones(f.fn(), 1, &nzones) == CG_OK && nzones > 0 &&
      cg_zone_read(f.fn(), 1, 1, zone, size) == CG_OK) {
    node += "/" + cgns_name(zone);
  }
  f.fail(node, "cell dimension " + std::to_string(cell_dim) + " and physical dimension " +
                   std::to_string(phys_dim) + " are not supported (flapwing needs 3D zones)");
}

mesh::Block read_zone_header(const BaseRef& base, int Z) {
  const CgnsFile& f = base.file;
  const std::string what = "cannot read Zone_t number " + std::to_string(Z);
  char name[33] = {0};
  cgsize_t size[9] = {0};
  f.check(cg_zone_read(f.fn(), base.B, Z, name, size), base.path, what);
  mesh::Block b;
  b.id = b.zone = Z - 1;
  b.name = cgns_name(name);
  const std::string node = base.path + "/" + b.name;
  CGNS_ENUMT(ZoneType_t) type;
  f.check(cg_zone_type(f.fn(), base.B, Z, &type), node, "cannot read ZoneType");
  if (type != CGNS_ENUMV(Structured)) {
    f.fail(node, std::string(ZoneTypeName[type]) +
                     " zone is not supported (flapwing needs structured zones)");
  }
  int index_dim = 0;
  f.check(cg_index_dim(f.fn(), base.B, Z, &index_dim), node, "cannot read the index dimension");
  if (index_dim != 3) {
    f.fail(node, "cell dimension " + std::to_string(index_dim) + " is not supported (need 3)");
  }
  for (int d = 0; d < 3; ++d) {
    if (size[d] < 2) f.fail(node, std::string("fewer than 2 nodes in direction ") + "ijk"[d]);
    b.cells[d] = int(size[d]) - 1;
  }
  return b;
}

void read_coordinates(const BaseRef& base, int Z, mesh::Block& b) {
  const CgnsFile& f = base.file;
  const std::string node = base.zone_path(b) + "/GridCoordinates";
  int ncoords = 0;
  f.check(cg_ncoords(f.fn(), base.B, Z, &ncoords), node, "cannot count coordinates");
  const mesh::Ijk n = b.nodes();
  cgsize_t rmin[3] = {1, 1, 1}, rmax[3] = {n[0], n[1], n[2]};
  std::vector<double> values(b.num_nodes());
  b.xyz.assign(3 * values.size(), 0.0);
  const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  for (int d = 0; d < 3; ++d) {
    bool found = false;
    for (int C = 1; C <= ncoords && !found; ++C) {
      char name[33] = {0};
      CGNS_ENUMT(DataType_t) type;
      f.check(cg_coord_info(f.fn(), base.B, Z, C, &type, name), node, "cannot read coordinates");
      found = cgns_name(name) == names[d];
    }
    if (!found) f.fail(node + "/" + names[d], "missing (flapwing needs Cartesian coordinates)");
    f.check(cg_coord_read(f.fn(), base.B, Z, names[d], CGNS_ENUMV(RealDouble), rmin, rmax,
                          values.data()),
            node + "/" + names[d], "cannot read coordinates");
    for (std::size_t p = 0; p < values.size(); ++p) b.xyz[3 * p + d] = values[p];
  }
}

// Value of the DataArray `name` under the current cg_goto node, if present.
std::optional<double> array_value(const CgnsFile& f, const std::string& node, const char* name) {
  int narrays = 0;
  if (cg_narrays(&narrays) != CG_OK) return std::nullopt;
  for (int A = 1; A <= narrays; ++A) {
    char aname[33] = {0};
    CGNS_ENUMT(DataType_t) type;
    int rank = 0;
    cgsize_t dims[12] = {0};
    f.check(cg_array_info(A, aname, &type, &rank, dims), node, "cannot read DataArray_t");
    if (cgns_name(aname) != name) continue;
    long size = 1;
    for (int r = 0; r < rank; ++r) size *= dims[r];
    if (size < 1 || type == CGNS_ENUMV(Character)) f.fail(node + "/" + name, "not a number");
    std::vector<double> v(size);
    f.check(cg_array_read_as(A, CGNS_ENUMV(RealDouble), v.data()), node + "/" + name,
            "cannot read");
    return v[0];
  }
  return std::nullopt;
}

void read_values_at(const BaseRef& base, const std::string& relative,
                    const std::vector<std::pair<const char*, std::optional<double>*>>& wanted) {
  const std::string node = base.path + "/" + relative;
  if (cg_gopath(base.file.fn(), node.c_str()) != CG_OK) return;
  for (const auto& [name, value] : wanted) {
    if (!*value) *value = array_value(base.file, node, name);
  }
}

ReferenceValues read_reference(const BaseRef& base) {
  ReferenceValues r;
  read_values_at(base, "ReferenceState",
                 {{"Mach", &r.mach},
                  {"Reynolds", &r.reynolds},
                  {"SpecificHeatRatio", &r.gamma},
                  {"Prandtl", &r.prandtl}});
  read_values_at(base, "FlowEquationSet/GasModel", {{"SpecificHeatRatio", &r.gamma}});
  read_values_at(base, "FlowEquationSet/ThermalConductivityModel", {{"Prandtl", &r.prandtl}});
  return r;
}

std::string read_settings(const BaseRef& base) {
  const CgnsFile& f = base.file;
  f.check(cg_goto(f.fn(), base.B, "end"), base.path, "cannot open the base");
  int n = 0;
  f.check(cg_ndescriptors(&n), base.path, "cannot count Descriptor_t nodes");
  for (int D = 1; D <= n; ++D) {
    char name[33] = {0};
    char* text = nullptr;
    f.check(cg_descriptor_read(D, name, &text), base.path, "cannot read Descriptor_t");
    const std::string value = text ? text : "";
    cg_free(text);
    if (cgns_name(name) == kSettingsDescriptor) return value;
  }
  return {};
}

}  // namespace

CaseFile read_case_unchecked(const std::string& path) {
  CgnsFile f(path, CG_MODE_READ);
  const BaseRef base{f, 1, open_first_base(f)};
  int nzones = 0;
  f.check(cg_nzones(f.fn(), base.B, &nzones), base.path, "cannot count zones");
  if (nzones < 1) f.fail(base.path, "no zones");
  CaseFile c;
  c.path = path;
  for (int Z = 1; Z <= nzones; ++Z) c.grid.blocks.push_back(read_zone_header(base, Z));
  const detail::FamilyTypes families = detail::read_families(base);
  for (int Z = 1; Z <= nzones; ++Z) {
    mesh::Block& b = c.grid.blocks[Z - 1];
    read_coordinates(base, Z, b);
    detail::read_patches(base, Z, families, b);
    detail::read_interfaces(base, Z, c.grid.blocks, b);
  }
  c.reference = read_reference(base);
  c.settings_toml = read_settings(base);
  f.close();
  return c;
}

CaseFile read_case(const std::string& path) {
  CaseFile c = read_case_unchecked(path);
  mesh::complete_interfaces(c.grid);
  mesh::validate_topology(c.grid, path);
  return c;
}

}  // namespace flapwing::io

#include "io/solution_series.hpp"

#include <cgns_io.h>
#include <cgnslib.h>

#include <cerrno>

#include <cstring>
#include <map>

#include "io/cgns_write_parts.hpp"
#include "mesh/error.hpp"
#include "mesh/fault.hpp"

namespace flapwing::io::detail {

std::string grid_name(int step) {
  return "GridCoordinates_" + std::to_string(step);
}
std::string solution_name(int step) {
  return "FlowSolution_" + std::to_string(step);
}

long SeriesZone::num_nodes() const {
  long n = 1;
  for (int v : nodes) n *= v;
  return n;
}

long SeriesZone::num_cells() const {
  long n = 1;
  for (int v : nodes) n *= v - 1;
  return n;
}

namespace {

void check_sizes(const SeriesZone& zone, const std::vector<std::string>& variables,
                 const ZoneSolution& data) {
  FLAPWING_ASSERT(long(data.xyz.size()) == 3 * zone.num_nodes());
  FLAPWING_ASSERT(data.fields.size() == variables.size());
  for (const auto& v : data.fields) FLAPWING_ASSERT(long(v.size()) == zone.num_cells());
}

void write_solution(const CgnsFile& f, int B, int Z, const std::string& node, int step,
                    const std::vector<std::string>& variables, const ZoneSolution& data) {
  int S = 0;
  f.check(cg_sol_write(f.fn(), B, Z, solution_name(step).c_str(), CGNS_ENUMV(CellCenter), &S), node,
          "cannot write FlowSolution_t");
  for (std::size_t v = 0; v < variables.size(); ++v) {
    int F = 0;
    f.check(cg_field_write(f.fn(), B, Z, S, CGNS_ENUMV(RealDouble), variables[v].c_str(),
                           data.fields[v].data(), &F),
            node + "/" + variables[v], "cannot write DataArray_t");
    write_exponents(f, node + "/" + variables[v]);
  }
}

// Blank-padded 32-character names, one per step, as the pointer arrays of ZoneIterativeData.
std::vector<char> name_array(const std::vector<int>& steps, std::string (*name)(int)) {
  std::vector<char> chars(32 * steps.size(), ' ');
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const std::string n = name(steps[s]);
    std::memcpy(&chars[32 * s], n.data(), std::min<std::size_t>(n.size(), 32));
  }
  return chars;
}

// Replaces data and dimensions of the existing node `path` through the low-level cgio calls.
// Deleting and recreating the node (cg_delete_node) costs time growing with the file: HDF5
// then scans every open object, which made each output step slower than the one before.
// False if there is no such node.
bool rewrite_data(const CgnsFile& f, const std::string& path, const char* type,
                  const std::vector<cgsize_t>& dims, const void* data) {
  int cgio = 0;
  double root = 0, id = 0;
  if (cg_get_cgio(f.fn(), &cgio) != CG_OK || cg_root_id(f.fn(), &root) != CG_OK ||
      cgio_get_node_id(cgio, root, path.c_str(), &id) != CG_OK) {
    return false;
  }
  const bool ok = cgio_set_dimensions(cgio, id, type, int(dims.size()), dims.data()) == CG_OK &&
                  cgio_write_all_data(cgio, id, data) == CG_OK;
  cgio_release_id(cgio, id);
  if (!ok) f.fail(path, "cannot write");
  return true;
}

// Rewrites the values of BaseIterativeData in place when it exists.
bool rewrite_base_iterative(const CgnsFile& f, const std::string& node,
                            const std::vector<int>& steps, const std::vector<double>& times) {
  const int n = int(steps.size());
  const std::vector<cgsize_t> dims{cgsize_t(n)};
  return rewrite_data(f, node, "I4", {1}, &n) &&
         rewrite_data(f, node + "/TimeValues", "R8", dims, times.data()) &&
         rewrite_data(f, node + "/IterationValues", "I4", dims, steps.data());
}

void write_base_iterative(const CgnsFile& f, int B, const std::vector<int>& steps,
                          const std::vector<double>& times) {
  const std::string node = "/Base/BaseIterativeData";
  char old[33] = {0};
  int nsteps = 0;
  const bool exists = cg_biter_read(f.fn(), B, old, &nsteps) == CG_OK;
  if (exists && rewrite_base_iterative(f, "/Base/" + cgns_name(old), steps, times)) return;
  f.check(cg_goto(f.fn(), B, "end"), "/Base", "cannot open the base");
  if (exists) f.check(cg_delete_node(old), node, "cannot replace BaseIterativeData_t");
  f.check(cg_biter_write(f.fn(), B, "BaseIterativeData", int(steps.size())), node,
          "cannot write BaseIterativeData_t");
  f.check(cg_goto(f.fn(), B, "BaseIterativeData_t", 1, "end"), node, "cannot open it");
  const cgsize_t n = cgsize_t(steps.size());
  f.check(cg_array_write("TimeValues", CGNS_ENUMV(RealDouble), 1, &n, times.data()),
          node + "/TimeValues", "cannot write");
  f.check(cg_array_write("IterationValues", CGNS_ENUMV(Integer), 1, &n, steps.data()),
          node + "/IterationValues", "cannot write");
}

void write_zone_iterative(const CgnsFile& f, int B, int Z, const std::string& zone_node,
                          const std::vector<int>& steps) {
  const std::string node = zone_node + "/ZoneIterativeData";
  const std::vector<char> grids = name_array(steps, grid_name);
  const std::vector<char> sols = name_array(steps, solution_name);
  char old[33] = {0};
  const bool exists = cg_ziter_read(f.fn(), B, Z, old) == CG_OK;
  const std::string old_node = zone_node + "/" + cgns_name(old);
  const std::vector<cgsize_t> shape{32, cgsize_t(steps.size())};
  if (exists && rewrite_data(f, old_node + "/GridCoordinatesPointers", "C1", shape, grids.data()) &&
      rewrite_data(f, old_node + "/FlowSolutionPointers", "C1", shape, sols.data())) {
    return;
  }
  f.check(cg_goto(f.fn(), B, "Zone_t", Z, "end"), zone_node, "cannot open the zone");
  if (exists) f.check(cg_delete_node(old), node, "cannot replace ZoneIterativeData_t");
  f.check(cg_ziter_write(f.fn(), B, Z, "ZoneIterativeData"), node,
          "cannot write ZoneIterativeData_t");
  f.check(cg_goto(f.fn(), B, "Zone_t", Z, "ZoneIterativeData_t", 1, "end"), node, "cannot open it");
  const cgsize_t dims[2] = {32, cgsize_t(steps.size())};
  f.check(cg_array_write("GridCoordinatesPointers", CGNS_ENUMV(Character), 2, dims, grids.data()),
          node + "/GridCoordinatesPointers", "cannot write");
  f.check(cg_array_write("FlowSolutionPointers", CGNS_ENUMV(Character), 2, dims, sols.data()),
          node + "/FlowSolutionPointers", "cannot write");
}

// File index of every zone, found by name: cgnslib lists the zones of a file it opens sorted
// by name, not in the order they were written. InputError (with `why`) if one is missing.
std::vector<int> zone_indices(const CgnsFile& f, const std::vector<SeriesZone>& zones,
                              const std::string& why) {
  int nzones = 0;
  f.check(cg_nzones(f.fn(), 1, &nzones), "/Base", "cannot count zones");
  std::map<std::string, int> index;
  for (int Z = 1; Z <= nzones; ++Z) {
    char name[33] = {0};
    cgsize_t size[9] = {0};
    f.check(cg_zone_read(f.fn(), 1, Z, name, size), "/Base", "cannot read Zone_t");
    index[cgns_name(name)] = Z;
  }
  std::vector<int> out;
  for (const auto& z : zones) {
    const auto it = index.find(z.name);
    if (it == index.end()) f.fail("/Base/" + z.name, "zone missing from the file" + why);
    out.push_back(it->second);
  }
  return out;
}

// Deletes GridCoordinates_<step> and FlowSolution_<step> of zone Z, if present.
void delete_level(const CgnsFile& f, int B, int Z, const std::string& zone_node, int step) {
  for (const std::string& name : {grid_name(step), solution_name(step)}) {
    f.check(cg_goto(f.fn(), B, "Zone_t", Z, "end"), zone_node, "cannot open the zone");
    const int ier = cg_delete_node(name.c_str());
    if (ier != CG_OK && ier != CG_NODE_NOT_FOUND)
      f.check(ier, zone_node + "/" + name, "cannot delete");
  }
}

void append_level(const CgnsFile& f, const std::vector<SeriesZone>& zones,
                  const std::vector<std::string>& variables, const std::vector<int>& steps,
                  const std::vector<double>& times, const std::vector<int>& dropped,
                  const ZoneSource& source) {
  const int step = steps.back();
  const int B = 1;
  const std::vector<int> indices = zone_indices(f, zones, "");
  for (std::size_t z = 0; z < zones.size(); ++z) {
    const int Z = indices[z];
    const std::string node = "/Base/" + zones[z].name;
    const ZoneSolution data = source(z);  // this zone only: freed before the next
    check_sizes(zones[z], variables, data);
    if (fault_injected("zone", f.path() + ":" + zones[z].name)) {  // a full disk mid-level
      errno = ENOSPC;
      f.fail(node, "cannot write " + grid_name(step) + " (injected fault)");
    }
    int ncoords = 0;
    f.check(cg_ncoords(f.fn(), B, Z, &ncoords), node, "cannot count coordinates");
    if (ncoords == 0) {  // the writer's constructor had no coordinates
      write_coordinates(f, B, Z, zones[z].name, "GridCoordinates", zones[z].nodes, data.xyz);
    }
    for (int old : dropped) delete_level(f, B, Z, node, old);
    write_coordinates(f, B, Z, zones[z].name, grid_name(step), zones[z].nodes, data.xyz);
    write_solution(f, B, Z, node + "/" + solution_name(step), step, variables, data);
    write_zone_iterative(f, B, Z, node, steps);
  }
  write_base_iterative(f, B, steps, times);
  f.flush();
}

}  // namespace

void write_level(const CgnsFile& f, const std::vector<SeriesZone>& zones,
                 const std::vector<std::string>& variables, std::vector<int>& steps,
                 std::vector<double>& times, int step, double time, const ZoneSource& data,
                 bool rewind) {
  if (!rewind && !steps.empty() && step < steps.back()) {
    throw InputError(f.path() + ": output step " + std::to_string(step) +
                     " lies before the last step written, " + std::to_string(steps.back()));
  }
  // Levels at or after `step` go (without rewind: at most the last one, repeated).
  std::vector<int> new_steps, dropped;
  std::vector<double> new_times;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    if (steps[s] >= step) {
      dropped.push_back(steps[s]);
      continue;
    }
    new_steps.push_back(steps[s]);
    new_times.push_back(times[s]);
  }
  new_steps.push_back(step);
  new_times.push_back(time);
  append_level(f, zones, variables, new_steps, new_times, dropped, data);
  steps = std::move(new_steps);
  times = std::move(new_times);
}

namespace {

template <class T>
std::vector<T> read_values(const CgnsFile& f, const std::string& node, const char* name,
                           CGNS_ENUMT(DataType_t) type, int n) {
  int narrays = 0;
  f.check(cg_narrays(&narrays), node, "cannot count DataArray_t nodes");
  for (int A = 1; A <= narrays; ++A) {
    char aname[33] = {0};
    CGNS_ENUMT(DataType_t) stored;
    int rank = 0;
    cgsize_t dims[12] = {0};
    f.check(cg_array_info(A, aname, &stored, &rank, dims), node, "cannot read DataArray_t");
    if (cgns_name(aname) != name) continue;
    if (rank != 1 || dims[0] != n) f.fail(node + "/" + name, "does not have NumberOfSteps values");
    std::vector<T> v(n);
    f.check(cg_array_read_as(A, type, v.data()), node + "/" + name, "cannot read");
    return v;
  }
  f.fail(node + "/" + name, "missing");
}

void check_zones(const CgnsFile& f, int cell_dim, const std::vector<SeriesZone>& zones) {
  const std::string why = " (the file was written for another case: remove it or write elsewhere)";
  char name[33] = {0};
  int dim = 0, phys = 0, nzones = 0;
  f.check(cg_base_read(f.fn(), 1, name, &dim, &phys), "/", "cannot read CGNSBase_t 1");
  if (dim != cell_dim) f.fail("/" + cgns_name(name), "cell dimension differs" + why);
  f.check(cg_nzones(f.fn(), 1, &nzones), "/Base", "cannot count zones");
  if (nzones != int(zones.size())) f.fail("/Base", "number of zones differs" + why);
  const std::vector<int> indices = zone_indices(f, zones, why);
  for (std::size_t z = 0; z < zones.size(); ++z) {
    cgsize_t size[9] = {0};
    f.check(cg_zone_read(f.fn(), 1, indices[z], name, size), "/Base", "cannot read Zone_t");
    bool same = true;
    for (std::size_t d = 0; d < zones[z].nodes.size(); ++d)
      same = same && size[d] == zones[z].nodes[d];
    if (!same) f.fail("/Base/" + zones[z].name, "zone size differs" + why);
  }
}

}  // namespace

void continue_series(const CgnsFile& f, int cell_dim, const std::vector<SeriesZone>& zones,
                     const std::string& settings_toml, std::vector<int>& steps,
                     std::vector<double>& times) {
  check_zones(f, cell_dim, zones);
  char name[33] = {0};
  int n = 0;
  steps.clear();
  times.clear();
  if (cg_biter_read(f.fn(), 1, name, &n) == CG_OK && n > 0) {
    const std::string node = "/Base/" + cgns_name(name);
    f.check(cg_goto(f.fn(), 1, "BaseIterativeData_t", 1, "end"), node, "cannot open");
    times = read_values<double>(f, node, "TimeValues", CGNS_ENUMV(RealDouble), n);
    steps = read_values<int>(f, node, "IterationValues", CGNS_ENUMV(Integer), n);
  }
  write_settings_descriptor(f, 1, settings_toml, true);
  f.flush();
}

}  // namespace flapwing::io::detail

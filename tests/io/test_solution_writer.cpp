// VolumeWriter / SurfaceWriter: three time levels with moving coordinates, read back with raw
// cgnslib calls; every file passes cgnscheck.
#include <cgnslib.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <thread>

#include "io/solution_writer.hpp"
#include "io_support.hpp"
#include "mesh/box_grid.hpp"
#include "raw_cgns.hpp"

using namespace flapwing;

namespace {

const std::vector<std::string> kVariables = {"Density", "VelocityX", "Pressure"};
const std::vector<int> kSteps = {10, 20, 30};
const std::vector<double> kTimes = {0.125, 0.25, 0.375};

// Every node moves between levels: a stretch and a translation growing with the level.
double moved(double x, int d, int level) {
  return x * (1.0 + 0.01 * level) + 0.05 * level * d;
}
double field_value(int zone, int var, long cell, int level) {
  return 1000.0 * zone + 100.0 * var + cell + 0.5 * level;
}

io::ZoneSolution make_data(std::vector<double> xyz, long ncells, int zone, int level) {
  io::ZoneSolution s;
  for (std::size_t p = 0; p < xyz.size(); ++p) xyz[p] = moved(xyz[p], int(p % 3), level);
  s.xyz = std::move(xyz);
  for (int v = 0; v < int(kVariables.size()); ++v) {
    std::vector<double> f(ncells);
    for (long c = 0; c < ncells; ++c) f[c] = field_value(zone, v, c, level);
    s.fields.push_back(f);
  }
  return s;
}

void check_clean(const std::string& path) {
  const auto r = test::cgnscheck(path);
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("ERROR") == std::string::npos);
}

// 32-character blank-padded names of a ZoneIterativeData pointer array.
std::vector<std::string> pointer_names(const char* array) {
  int narrays = 0;
  CG(cg_narrays(&narrays));
  for (int A = 1; A <= narrays; ++A) {
    char name[33] = {0};
    CGNS_ENUMT(DataType_t) type;
    int rank = 0;
    cgsize_t dims[3] = {0};
    CG(cg_array_info(A, name, &type, &rank, dims));
    if (std::strcmp(name, array) != 0) continue;
    REQUIRE(type == CGNS_ENUMV(Character));
    REQUIRE(rank == 2);
    REQUIRE(dims[0] == 32);
    std::vector<char> chars(dims[0] * dims[1]);
    CG(cg_array_read(A, chars.data()));
    std::vector<std::string> names;
    for (int s = 0; s < dims[1]; ++s) {
      std::string n(&chars[32 * s], 32);
      n.erase(n.find_last_not_of(' ') + 1);
      names.push_back(n);
    }
    return names;
  }
  FAIL("no array " << array);
  return {};
}

template <class T>
std::vector<T> read_array(const char* wanted, CGNS_ENUMT(DataType_t) as) {
  int narrays = 0;
  CG(cg_narrays(&narrays));
  for (int A = 1; A <= narrays; ++A) {
    char name[33] = {0};
    CGNS_ENUMT(DataType_t) type;
    int rank = 0;
    cgsize_t dims[3] = {1, 1, 1};
    CG(cg_array_info(A, name, &type, &rank, dims));
    if (std::strcmp(name, wanted) != 0) continue;
    std::vector<T> v(long(dims[0]) * (rank > 1 ? dims[1] : 1) * (rank > 2 ? dims[2] : 1));
    CG(cg_array_read_as(A, as, v.data()));
    return v;
  }
  FAIL("no array " << wanted);
  return {};
}

int grid_index(int fn, int Z, const std::string& name) {
  int ngrids = 0;
  CG(cg_ngrids(fn, 1, Z, &ngrids));
  for (int G = 1; G <= ngrids; ++G) {
    char n[33] = {0};
    CG(cg_grid_read(fn, 1, Z, G, n));
    if (name == n) return G;
  }
  return 0;
}

int solution_index(int fn, int Z, const std::string& name) {
  int nsols = 0;
  CG(cg_nsols(fn, 1, Z, &nsols));
  for (int S = 1; S <= nsols; ++S) {
    char n[33] = {0};
    CGNS_ENUMT(GridLocation_t) location;
    CG(cg_sol_info(fn, 1, Z, S, n, &location));
    if (name == n) {
      CHECK(location == CGNS_ENUMV(CellCenter));
      return S;
    }
  }
  return 0;
}

std::vector<std::string> names_of(const mesh::MultiBlock& grid) {
  std::vector<std::string> names;
  for (const auto& b : grid.blocks) names.push_back(b.name);
  return names;
}

// Surface zones are named "<zone>_<patch>".
std::vector<std::string> surface_names(const mesh::MultiBlock& grid,
                                       const std::vector<io::SurfaceWriter::WallPatch>& walls) {
  std::vector<std::string> names;
  for (const auto& w : walls) {
    names.push_back(grid.blocks[w.zone].name + "_" + grid.blocks[w.zone].patches[w.patch].name);
  }
  return names;
}

// Reads the time series of `path` back and compares it with what `expected` produces.
void check_series(const std::string& path, const std::vector<std::string>& names,
                  const std::function<io::ZoneSolution(int zone, int level)>& expected,
                  const std::vector<int>& steps = kSteps,
                  const std::vector<double>& times = kTimes) {
  const int n = int(steps.size());
  int fn = 0;
  CG(cg_open(path.c_str(), CG_MODE_READ, &fn));
  char name[33] = {0};
  int nsteps = 0;
  CG(cg_biter_read(fn, 1, name, &nsteps));
  REQUIRE(nsteps == n);
  CG(cg_goto(fn, 1, "BaseIterativeData_t", 1, "end"));
  CHECK(read_array<double>("TimeValues", CGNS_ENUMV(RealDouble)) == times);
  CHECK(read_array<int>("IterationValues", CGNS_ENUMV(Integer)) == steps);
  CGNS_ENUMT(SimulationType_t) sim;
  CG(cg_simulation_type_read(fn, 1, &sim));
  CHECK(sim == CGNS_ENUMV(TimeAccurate));
  int nz = 0;
  CG(cg_nzones(fn, 1, &nz));
  REQUIRE(nz == int(names.size()));
  for (int Z = 1; Z <= nz; ++Z) {
    // cgnslib lists zones sorted by name: find the writer's zone index by name.
    cgsize_t size[9];
    CG(cg_zone_read(fn, 1, Z, name, size));
    const auto it = std::find(names.begin(), names.end(), std::string(name));
    REQUIRE(it != names.end());
    const int zone = int(it - names.begin());
    CG(cg_ziter_read(fn, 1, Z, name));
    CG(cg_goto(fn, 1, "Zone_t", Z, "ZoneIterativeData_t", 1, "end"));
    const auto grids = pointer_names("GridCoordinatesPointers");
    const auto sols = pointer_names("FlowSolutionPointers");
    REQUIRE(int(grids.size()) == n);
    REQUIRE(int(sols.size()) == n);
    REQUIRE(grid_index(fn, Z, "GridCoordinates") > 0);
    for (int level = 0; level < n; ++level) {
      const io::ZoneSolution want = expected(zone, level);
      const int G = grid_index(fn, Z, grids[level]);
      REQUIRE(G > 0);
      CG(cg_goto(fn, 1, "Zone_t", Z, "GridCoordinates_t", G, "end"));
      const auto y = read_array<double>("CoordinateY", CGNS_ENUMV(RealDouble));
      REQUIRE(3 * y.size() == want.xyz.size());
      for (std::size_t p = 0; p < y.size(); ++p) REQUIRE(y[p] == want.xyz[3 * p + 1]);
      const int S = solution_index(fn, Z, sols[level]);
      REQUIRE(S > 0);
      for (int v = 0; v < int(kVariables.size()); ++v) {
        std::vector<double> f(want.fields[v].size());
        cgsize_t lo[3] = {1, 1, 1}, hi[3];
        int dim = 0;
        CG(cg_index_dim(fn, 1, Z, &dim));
        cgsize_t size[9];
        CG(cg_zone_read(fn, 1, Z, name, size));
        for (int d = 0; d < dim; ++d) hi[d] = size[dim + d];
        CG(cg_field_read(fn, 1, Z, S, kVariables[v].c_str(), CGNS_ENUMV(RealDouble), lo, hi,
                         f.data()));
        CHECK(f == want.fields[v]);
      }
    }
  }
  CG(cg_close(fn));
}

}  // namespace

TEST_CASE("VolumeWriter writes a ParaView time series with moving grids", "[io][cgns]") {
  const mesh::MultiBlock grid = test::sample_grid();
  const std::string path = test::scratch_dir("volume") + "/flow.cgns";
  mesh::MultiBlock topology = grid;  // what a writer rank without blocks passes
  for (auto& b : topology.blocks) b.xyz.clear();
  const bool with_coordinates = GENERATE(true, false);
  INFO("coordinates given to the constructor: " << with_coordinates);
  io::VolumeWriter writer(path, with_coordinates ? grid : topology, kVariables, "a = 1\n");
  CHECK(writer.path() == path);
  if (with_coordinates) check_clean(path);  // valid before the first write
  auto expected = [&](int z, int level) {
    const auto& b = grid.blocks[z];
    return make_data(b.xyz, b.num_cells(), z, level);
  };
  for (int level = 0; level < 3; ++level) {
    std::vector<io::ZoneSolution> data;
    for (int z = 0; z < int(grid.blocks.size()); ++z) data.push_back(expected(z, level));
    writer.write(kSteps[level], kTimes[level], data);
    check_clean(path);  // complete and valid after every write
  }
  check_series(path, names_of(grid), expected);

  // BCs through families, as ParaView needs them to show patches.
  int fn = 0;
  CG(cg_open(path.c_str(), CG_MODE_READ, &fn));
  int nbocos = 0;
  CG(cg_nbocos(fn, 1, 1, &nbocos));
  CHECK(nbocos == int(grid.blocks[0].patches.size()));
  char name[33];
  CGNS_ENUMT(BCType_t) type;
  CGNS_ENUMT(PointSetType_t) ptset;
  cgsize_t npnts, nl;
  int ni[3], nd;
  CGNS_ENUMT(DataType_t) dt;
  CG(cg_boco_info(fn, 1, 1, 1, name, &type, &ptset, &npnts, ni, &nl, &dt, &nd));
  CHECK(type == CGNS_ENUMV(FamilySpecified));
  CG(cg_close(fn));
}

TEST_CASE("SurfaceWriter writes the wall patches as 2D zones", "[io][cgns]") {
  const mesh::MultiBlock grid = test::sample_grid();
  const std::string path = test::scratch_dir("surface") + "/surface.cgns";
  io::SurfaceWriter writer(path, grid, kVariables, "a = 1\n");
  check_clean(path);
  const auto& walls = writer.wall_patches();
  REQUIRE(walls.size() == 4);  // every block touches the box jmin side (the wing)
  for (const auto& w : walls)
    CHECK(grid.blocks[w.zone].patches[w.patch].kind == mesh::BcKind::Wall);
  auto expected = [&](int p, int level) {
    const auto& b = grid.blocks[walls[p].zone];
    const auto& patch = b.patches[walls[p].patch];
    const auto dirs = io::patch_directions(patch.face);
    const long n0 = patch.range.hi[dirs[0]] - patch.range.lo[dirs[0]];
    const long n1 = patch.range.hi[dirs[1]] - patch.range.lo[dirs[1]];
    return make_data(io::patch_coordinates(b, patch), n0 * n1, p, level);
  };
  for (int level = 0; level < 3; ++level) {
    std::vector<io::ZoneSolution> data;
    for (int p = 0; p < int(walls.size()); ++p) data.push_back(expected(p, level));
    writer.write(kSteps[level], kTimes[level], data);
    check_clean(path);
  }
  check_series(path, surface_names(grid, walls), expected);
  int fn = 0, B = 1, cell_dim = 0, phys_dim = 0;
  char name[33];
  CG(cg_open(path.c_str(), CG_MODE_READ, &fn));
  CG(cg_base_read(fn, B, name, &cell_dim, &phys_dim));
  CHECK(cell_dim == 2);
  CHECK(phys_dim == 3);
  CG(cg_close(fn));
}

TEST_CASE("VolumeWriter replaces a repeated last step and refuses earlier steps", "[io][cgns]") {
  const mesh::MultiBlock grid = test::sample_grid();
  const std::string path = test::scratch_dir("volume_replace") + "/flow.cgns";
  io::VolumeWriter writer(path, grid, kVariables, "");
  auto data_at = [&](int level) {
    std::vector<io::ZoneSolution> data;
    for (int z = 0; z < int(grid.blocks.size()); ++z) {
      data.push_back(make_data(grid.blocks[z].xyz, grid.blocks[z].num_cells(), z, level));
    }
    return data;
  };
  writer.write(kSteps[0], kTimes[0], data_at(0));
  writer.write(kSteps[1], 99.0, data_at(7));  // replaced just below
  writer.write(kSteps[1], kTimes[1], data_at(1));
  CHECK_THROWS_WITH(writer.write(kSteps[0], kTimes[0], data_at(0)),
                    Catch::Contains(path) && Catch::Contains("lies before the last step"));
  writer.write(kSteps[2], kTimes[2], data_at(2));
  check_clean(path);
  check_series(path, names_of(grid), [&](int z, int level) {
    return make_data(grid.blocks[z].xyz, grid.blocks[z].num_cells(), z, level);
  });
}

TEST_CASE("writers continue the series of an existing file after a restart", "[io][cgns]") {
  const mesh::MultiBlock grid = test::sample_grid();
  const std::string dir = test::scratch_dir("volume_continue");
  const std::string path = dir + "/flow.cgns";
  auto data_at = [&](int level) {
    std::vector<io::ZoneSolution> data;
    for (int z = 0; z < int(grid.blocks.size()); ++z) {
      data.push_back(make_data(grid.blocks[z].xyz, grid.blocks[z].num_cells(), z, level));
    }
    return data;
  };
  {
    io::VolumeWriter first(path, grid, kVariables, "run = 1\n");
    for (int level = 0; level < 3; ++level)
      first.write(kSteps[level], kTimes[level], data_at(level));
  }
  // Restart from step 20: the levels at 20 and 30 of the first run go.
  io::VolumeWriter again(path, grid, kVariables, "run = 2\n", io::SeriesStart::Continue);
  again.write(20, 0.5, data_at(5));
  again.write(40, 0.75, data_at(6));
  check_clean(path);
  const std::vector<int> levels = {0, 5, 6};
  check_series(path, names_of(grid),
               [&](int z, int level) {
                 return make_data(grid.blocks[z].xyz, grid.blocks[z].num_cells(), z, levels[level]);
               },
               {10, 20, 40}, {0.125, 0.5, 0.75});
  // After the first write the usual rule holds again.
  CHECK_THROWS_WITH(again.write(30, 0.6, data_at(7)), Catch::Contains("lies before"));

  SECTION("a file of another case is refused") {
    mesh::MultiBlock other = grid;
    other.blocks[1].name = "renamed";
    CHECK_THROWS_WITH(io::VolumeWriter(path, other, kVariables, "", io::SeriesStart::Continue),
                      Catch::Contains(path) && Catch::Contains("/Base/renamed") &&
                          Catch::Contains("written for another case"));
  }
  SECTION("a missing file is started new") {
    const std::string fresh = dir + "/fresh.cgns";
    io::SurfaceWriter surface(fresh, grid, kVariables, "", io::SeriesStart::Continue);
    CHECK(test::cgnscheck(fresh).exit_code == 0);
  }
}

TEST_CASE("a reader holding the file open does not stop the writer", "[io][cgns]") {
  const mesh::MultiBlock grid = test::sample_grid();
  const std::string path = test::scratch_dir("volume_held") + "/flow.cgns";
  io::VolumeWriter writer(path, grid, kVariables, "");
  auto data_at = [&](int level) {
    std::vector<io::ZoneSolution> data;
    for (int z = 0; z < int(grid.blocks.size()); ++z) {
      data.push_back(make_data(grid.blocks[z].xyz, grid.blocks[z].num_cells(), z, level));
    }
    return data;
  };
  writer.write(kSteps[0], kTimes[0], data_at(0));
  // The holder runs in the background; wait (bounded) until it has the file open.
  REQUIRE(std::system(("'" FLAPWING_HDF5_HOLDER "' '" + path + "' 2 &").c_str()) == 0);
  const std::string marker = path + ".held";
  for (int i = 0; i < 100 && !std::filesystem::exists(marker); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  REQUIRE(std::filesystem::exists(marker));
  CHECK_NOTHROW(writer.write(kSteps[1], kTimes[1], data_at(1)));
  for (int i = 0; i < 200 && std::filesystem::exists(marker); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  CHECK_FALSE(std::filesystem::exists(marker));
  writer.write(kSteps[2], kTimes[2], data_at(2));
  check_clean(path);
  check_series(path, names_of(grid), [&](int z, int level) {
    return make_data(grid.blocks[z].xyz, grid.blocks[z].num_cells(), z, level);
  });
}

TEST_CASE("more than nine zones keep their data (cgnslib lists zones sorted by name)",
          "[io][cgns]") {
  mesh::BoxGridSpec spec;
  spec.cells = {6, 4, 4};
  spec.blocks = {3, 2, 2};  // blk1 ... blk12: sorted, blk10 comes before blk2
  const mesh::MultiBlock grid = mesh::make_box_grid(spec);
  const std::string path = test::scratch_dir("volume_twelve") + "/flow.cgns";
  io::VolumeWriter writer(path, grid, kVariables, "");
  auto expected = [&](int z, int level) {
    return make_data(grid.blocks[z].xyz, grid.blocks[z].num_cells(), z, level);
  };
  for (int level = 0; level < 3; ++level) {
    std::vector<io::ZoneSolution> data;
    for (int z = 0; z < int(grid.blocks.size()); ++z) data.push_back(expected(z, level));
    writer.write(kSteps[level], kTimes[level], data);
  }
  check_clean(path);
  check_series(path, names_of(grid), expected);
}

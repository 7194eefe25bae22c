// The solution files as ParaView 5.11 sees them (tools/check_paraview.py through pvpython):
// every time step, the cell arrays, the boundary patches through their families, moving grids.
#include <catch2/catch.hpp>

#include "io/solution_writer.hpp"
#include "io_support.hpp"

using namespace flapwing;

namespace {

const std::vector<std::string> kVariables = {"Density", "VelocityX", "Pressure"};

io::ZoneSolution level_data(std::vector<double> xyz, long cells, int level) {
  io::ZoneSolution s;
  for (std::size_t p = 0; p < xyz.size(); ++p) xyz[p] += 0.1 * level * double(p % 3 + 1);
  s.xyz = std::move(xyz);
  for (std::size_t v = 0; v < kVariables.size(); ++v) {
    s.fields.emplace_back(cells, 1.0 + 0.1 * double(v) + 0.01 * level);
  }
  return s;
}

void check_in_paraview(const std::string& path, const std::string& options) {
  const auto r = test::run_command(std::string("'") + FLAPWING_PVPYTHON + "' '" +
                                   FLAPWING_PARAVIEW_CHECK + "' '" + path + "' " + options);
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("check_paraview: OK") != std::string::npos);
}

}  // namespace

TEST_CASE("ParaView reads the volume and surface time series with moving grids",
          "[io][cgns][paraview]") {
  const mesh::MultiBlock grid = test::sample_grid();
  const std::string dir = test::scratch_dir("paraview");
  io::VolumeWriter volume(dir + "/run.volume.cgns", grid, kVariables, "a = 1\n");
  io::SurfaceWriter surface(dir + "/run.surface.cgns", grid, kVariables, "a = 1\n");
  for (int level = 0; level < 3; ++level) {
    std::vector<io::ZoneSolution> v, s;
    for (const auto& b : grid.blocks) v.push_back(level_data(b.xyz, b.num_cells(), level));
    for (const auto& w : surface.wall_patches()) {
      const auto& b = grid.blocks[w.zone];
      const auto& p = b.patches[w.patch];
      const auto t = io::patch_directions(p.face);
      const long faces =
          long(p.range.hi[t[0]] - p.range.lo[t[0]]) * (p.range.hi[t[1]] - p.range.lo[t[1]]);
      s.push_back(level_data(io::patch_coordinates(b, p), faces, level));
    }
    volume.write(100 * (level + 1), 0.5 * level, v);
    surface.write(100 * (level + 1), 0.5 * level, s);
  }
  check_in_paraview(volume.path(),
                    "--steps 3 --moving --families far,inflow,outflow,sym,wing "
                    "--arrays Density,VelocityX,Pressure");
  check_in_paraview(dir + "/run.surface.cgns", "--steps 3 --moving --arrays Density,Pressure");
}

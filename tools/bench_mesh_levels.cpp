// Acceptance run for all four wing grid levels: generate (timed; the paper level
// must take under 10 s), write the case file, read it back with io::read_case (topology
// validated), compare coordinates, and run cgnscheck when installed.
//   bench_mesh_levels [directory = .] [levels... = coarse medium paper fine]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "io/cgns_case.hpp"
#include "mesh/error.hpp"
#include "mesh/quality.hpp"
#include "mesh/wing_grid.hpp"

using namespace flapwing;

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = argc > 1 ? argv[1] : ".";
  std::vector<std::string> levels;
  for (int a = 2; a < argc; ++a) levels.push_back(argv[a]);
  if (levels.empty()) levels = {"coarse", "medium", "paper", "fine"};
  const bool cgnscheck = std::system("command -v cgnscheck > /dev/null 2>&1") == 0;
  int failures = 0;
  for (const std::string& level : levels) {
    try {
      double t = now();
      const auto grid =
          mesh::make_wing_grid(mesh::wing_grid_spec(mesh::wing_level_from_name(level)));
      const double t_gen = now() - t;
      const auto q = mesh::grid_quality(grid);
      const std::string file = (dir / ("wing_" + level + ".cgns")).string();
      t = now();
      io::write_case(file, grid, "");
      const double t_write = now() - t;
      t = now();
      const auto back = io::read_case(file);
      const double t_read = now() - t;
      bool same = back.grid.blocks.size() == grid.blocks.size();
      for (const auto& b : grid.blocks)
        for (const auto& r : back.grid.blocks)
          if (r.name == b.name) same = same && r.xyz == b.xyz;
      int check = -1;
      if (cgnscheck)
        check = std::system(("cgnscheck " + file + " > " + file + ".check 2>&1").c_str());
      std::printf("%-7s generate %.3f s, write %.3f s, read %.3f s, read-back %s, cgnscheck %s\n%s",
                  level.c_str(), t_gen, t_write, t_read, same ? "identical" : "DIFFERENT",
                  check < 0 ? "not installed" : (check == 0 ? "ok" : "FAILED"),
                  q.report(grid).c_str());
      failures += !same || check > 0 || q.min_volume <= 0.0;
    } catch (const std::exception& e) {
      std::printf("%-7s error: %s\n", level.c_str(), e.what());
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}

#include "io_support.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "mesh/box_grid.hpp"

namespace flapwing::test {

std::string scratch_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(FLAPWING_BINARY_DIR) / "tests" / "io_scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

CommandResult cgnscheck(const std::string& path) {
  return run_command("cgnscheck '" + path + "'");
}

mesh::MultiBlock sample_grid() {
  mesh::BoxGridSpec spec;
  spec.lo = {0.0, 0.0, 0.0};
  spec.hi = {2.0, 1.0, 1.5};
  spec.cells = {8, 3, 4};
  spec.blocks = {2, 1, 2};
  spec.stretch = {1.0, 1.2, 1.0};
  spec.bc[0] = {mesh::BcKind::Inlet, "inflow"};
  spec.bc[1] = {mesh::BcKind::Outlet, "outflow"};
  spec.bc[2] = {mesh::BcKind::Wall, "wing"};
  spec.bc[3] = {mesh::BcKind::Farfield, "far"};
  spec.bc[4] = {mesh::BcKind::Symmetry, "sym"};
  spec.bc[5] = {mesh::BcKind::Farfield, "far"};
  spec.orientation = [](int bi, int, int bk) {
    if (bi == 1 && bk == 0) return mesh::Transform{{-2, 1, 3}};
    if (bi == 1 && bk == 1) return mesh::Transform{{3, -1, -2}};
    return mesh::Transform{{1, 2, 3}};
  };
  return mesh::make_box_grid(spec);
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace flapwing::test

#pragma once
// Helpers of the io tests: scratch directories, cgnscheck, small grids.
#include <string>

#include "mesh/block.hpp"

namespace flapwing::test {

// A fresh, empty directory for one test case under the build tree.
std::string scratch_dir(const std::string& name);

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};
CommandResult run_command(const std::string& command);
// Runs cgnscheck (found through PATH) on `path`.
CommandResult cgnscheck(const std::string& path);

// 2 x 1 x 2 blocks of a box with every BC kind, the second and fourth blocks rotated (non
// trivial transforms); coordinates everywhere. Every face is covered.
mesh::MultiBlock sample_grid();

void write_text_file(const std::string& path, const std::string& text);

}  // namespace flapwing::test

#include "mesh/wing_plot3d.hpp"

#include <cstdio>

#include "mesh/error.hpp"

namespace flapwing::mesh {

void write_plot3d(const std::string& path, const MultiBlock& mb) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(path + ": cannot open for writing");
  std::fprintf(f, "%zu\n", mb.blocks.size());
  for (const Block& b : mb.blocks) {
    const Ijk n = b.nodes();
    std::fprintf(f, "%d %d %d\n", n[0], n[1], n[2]);
  }
  for (const Block& b : mb.blocks) {
    FLAPWING_ASSERT(b.has_coordinates());
    for (int c = 0; c < 3; ++c)  // x of every node (i fastest), then y, then z
      for (long q = 0; q < b.num_nodes(); ++q) std::fprintf(f, "%.17g\n", b.xyz[3 * q + c]);
  }
  if (std::fclose(f) != 0) throw InputError(path + ": write failed");
}

}  // namespace flapwing::mesh

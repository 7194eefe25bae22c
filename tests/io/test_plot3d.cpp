// read_case on a grid converted by cgns-convert's plot3d_to_cgns: zones and coordinates only,
// no BCs.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>

#include "io/cgns_case.hpp"
#include "io_support.hpp"
#include "mesh/error.hpp"

using namespace flapwing;
using Catch::Contains;

namespace {

struct P3dBlock {
  int ni, nj, nk;
  double x0;
  double x(int i, int, int) const { return x0 + 0.25 * i; }
  double y(int, int j, int) const { return 0.5 * j * j; }
  double z(int i, int j, int k) const { return 0.1 * k + 0.01 * i * j; }
};

// Multi-block, whole, formatted (ASCII) Plot3D grid file.
void write_plot3d(const std::string& path, const std::vector<P3dBlock>& blocks) {
  std::ofstream out(path);
  out.precision(17);
  out << blocks.size() << "\n";
  for (const auto& b : blocks) out << b.ni << " " << b.nj << " " << b.nk << "\n";
  for (const auto& b : blocks)
    for (int d = 0; d < 3; ++d) {
      for (int k = 0; k < b.nk; ++k)
        for (int j = 0; j < b.nj; ++j)
          for (int i = 0; i < b.ni; ++i)
            out << (d == 0 ? b.x(i, j, k) : d == 1 ? b.y(i, j, k) : b.z(i, j, k)) << "\n";
    }
}

}  // namespace

TEST_CASE("a plot3d_to_cgns grid reads, and read_case reports its missing BCs", "[io][cgns]") {
  const std::string dir = test::scratch_dir("plot3d");
  const std::vector<P3dBlock> blocks = {{5, 4, 3, 0.0}, {3, 4, 3, 1.0}};
  write_plot3d(dir + "/grid.xyz", blocks);
  const std::string cgns = dir + "/grid.cgns";
  const auto conv = test::run_command("plot3d_to_cgns -f -d '" + dir + "/grid.xyz' '" + cgns + "'");
  INFO(conv.output);
  REQUIRE(conv.exit_code == 0);

  const io::CaseFile c = io::read_case_unchecked(cgns);
  REQUIRE(c.grid.blocks.size() == 2);
  for (int z = 0; z < 2; ++z) {
    const auto& b = c.grid.blocks[z];
    const auto& p = blocks[z];
    CHECK(b.cells == mesh::Ijk{p.ni - 1, p.nj - 1, p.nk - 1});
    CHECK(b.patches.empty());
    CHECK(b.interfaces.empty());
    for (int k = 0; k < p.nk; ++k)
      for (int j = 0; j < p.nj; ++j)
        for (int i = 0; i < p.ni; ++i) {
          INFO("zone " << z << " node " << i << " " << j << " " << k);
          CHECK(b.node(i, j, k)[0] == Approx(p.x(i, j, k)).margin(1e-12));
          CHECK(b.node(i, j, k)[1] == Approx(p.y(i, j, k)).margin(1e-12));
          CHECK(b.node(i, j, k)[2] == Approx(p.z(i, j, k)).margin(1e-12));
        }
  }
  const std::string zone = c.grid.blocks[0].name;
  CHECK_THROWS_AS(io::read_case(cgns), InputError);
  CHECK_THROWS_WITH(io::read_case(cgns),
                    Contains(cgns) && Contains(zone) && Contains("imin") && Contains("missing BC"));
}

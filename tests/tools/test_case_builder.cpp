// flapwing-case's builder: the box generator, an imported Plot3D grid (converted by
// cgns-convert's plot3d_to_cgns, which writes no BCs and no connectivity) completed by
// [[grid.patch]] entries and geometric face matching, and the errors a user sees.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "mesh/box_grid.hpp"
#include "mesh/error.hpp"
#include "mesh/wing_plot3d.hpp"
#include "tools/case_builder.hpp"

using namespace flapwing;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
const char* kSettings = "[flow]\nmach = 0.1\n";
}

TEST_CASE("case builder: box generator with BCs through families", "[unit]") {
  const std::string toml = std::string(R"(
[grid]
generator = "box"
cells = [8, 4, 2]
blocks = [2, 1, 1]
[grid.bc]
imin = "inlet"
imax = "outlet"
jmin = { kind = "wall", family = "plate" }
jmax = "farfield"
kmin = "symmetry"
kmax = "symmetry"
)") + kSettings;
  const auto built = tools::build_case(toml, "case.toml", ".", {"flow.reynolds=500"});
  REQUIRE(built.grid.blocks.size() == 2);
  CHECK(built.grid.blocks[0].interfaces.size() == 1);
  CHECK(built.settings_toml.find("reynolds = 500.0") != std::string::npos);
  CHECK(built.settings_toml.find("mach = 0.1") != std::string::npos);
  bool plate = false;
  for (const auto& p : built.grid.blocks[1].patches)
    plate |= p.family == "plate" && p.kind == mesh::BcKind::Wall;
  CHECK(plate);
}

TEST_CASE("case builder: Plot3D grid from plot3d_to_cgns gets patches and interfaces", "[unit]") {
  REQUIRE(std::system("command -v plot3d_to_cgns > /dev/null") == 0);
  const fs::path dir = fs::path(FLAPWING_BINARY_DIR) / "test_case_builder";
  fs::create_directories(dir);
  mesh::BoxGridSpec s;
  s.cells = {8, 6, 4};
  s.blocks = {2, 1, 1};
  mesh::write_plot3d((dir / "box.xyz").string(), mesh::make_box_grid(s));
  REQUIRE(std::system(("plot3d_to_cgns -f -d " + (dir / "box.xyz").string() + " " +
                       (dir / "box.cgns").string() + " > /dev/null")
                          .c_str()) == 0);
  std::string toml = R"(
[grid]
generator = "file"
path = "box.cgns"
)";
  // plot3d_to_cgns names its zones Zone1, Zone2 ...: BCs on every outer face.
  for (const char* z : {"Zone1", "Zone2"})
    for (const char* f : {"jmin", "jmax", "kmin", "kmax"})
      toml += std::string("[[grid.patch]]\nzone = \"") + z + "\"\nface = \"" + f +
              "\"\nkind = \"farfield\"\n";
  toml += "[[grid.patch]]\nzone = \"Zone1\"\nface = \"imin\"\nkind = \"inlet\"\n";
  toml += "[[grid.patch]]\nzone = \"Zone2\"\nface = \"imax\"\nkind = \"outlet\"\n";
  const auto built = tools::build_case(toml + kSettings, "case.toml", dir.string(), {});
  REQUIRE(built.grid.blocks.size() == 2);
  long interfaces = 0;
  for (const auto& b : built.grid.blocks) interfaces += long(b.interfaces.size());
  CHECK(interfaces == 2);  // the shared face, found geometrically, both sides

  SECTION("a face without BC is named") {
    const std::string partial = toml.substr(0, toml.rfind("[[grid.patch]]"));
    CHECK_THROWS_WITH(tools::build_case(partial + kSettings, "case.toml", dir.string(), {}),
                      Contains("face imax") && Contains("missing BC"));
  }
  SECTION("an unknown zone is named") {
    CHECK_THROWS_WITH(
        tools::build_case(toml + "[[grid.patch]]\nzone = \"Zone9\"\nface = \"imin\"\nkind = "
                                 "\"wall\"\n" + kSettings,
                          "case.toml", dir.string(), {}),
        Contains("zone = \"Zone9\" is not a zone"));
  }
}

TEST_CASE("case builder: errors name the key and the value", "[unit]") {
  CHECK_THROWS_WITH(tools::build_case("[flow]\nmach = 0.1\n", "c.toml", ".", {}),
                    Contains("c.toml: the [grid] table is missing"));
  CHECK_THROWS_WITH(tools::build_case("[grid]\ngenerator = \"sphere\"\n", "c.toml", ".", {}),
                    Contains("generator = \"sphere\" is not known"));
  CHECK_THROWS_WITH(
      tools::build_case("[grid]\ngenerator = \"box\"\ncells = [4, 4]\n", "c.toml", ".", {}),
      Contains("[grid] cells must be an array of 3 numbers"));
  CHECK_THROWS_WITH(tools::build_case(R"([grid]
generator = "box"
[grid.bc]
imin = "wal"
)",
                                      "c.toml", ".", {}),
                    Contains("[grid] bc.imin = \"wal\" is not a BC kind"));
  CHECK_THROWS_WITH(tools::build_case(R"([grid]
generator = "box"
[grid.bc]
imin = "wall"
imax = "wall"
jmin = "wall"
jmax = "wall"
kmin = "wall"
)",
                                      "c.toml", ".", {}),
                    Contains("[grid] bc.kmax is missing"));
  CHECK_THROWS_WITH(
      tools::build_case("[grid]\ngenerator = \"box\"\nstrech = [1, 1, 1]\n", "c.toml", ".", {}),
      Contains("strech: unknown grid key"));
}

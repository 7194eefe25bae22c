// read_case on a file written with raw cgnslib calls (raw_cgns.cpp), as a grid generator would.
#include <catch2/catch.hpp>

#include "io/cgns_case.hpp"
#include "io_support.hpp"
#include "raw_cgns.hpp"

using namespace flapwing;
using mesh::BcKind;
using mesh::Face;
using mesh::NodeRange;

namespace {

const std::string kSettings = "[flow]\nmach = 0.3\n# written by a raw writer\n";

std::string raw_case_file() {
  const std::string path = test::scratch_dir("read_raw") + "/raw.cgns";
  test::write_raw_case(path, kSettings);
  return path;
}

NodeRange range(int i0, int j0, int k0, int i1, int j1, int k1) {  // 0-based
  return {{i0, j0, k0}, {i1, j1, k1}};
}

const mesh::Patch& patch(const mesh::Block& b, const std::string& name) {
  for (const auto& p : b.patches)
    if (p.name == name) return p;
  FAIL("no patch " << name << " in " << b.name);
  throw;
}

void check_coordinates(const mesh::Block& b, char zone, bool single) {
  for (int k = 0; k <= b.cells[2]; ++k)
    for (int j = 0; j <= b.cells[1]; ++j)
      for (int i = 0; i <= b.cells[0]; ++i) {
        const auto x = test::raw_node(zone, i, j, k);
        for (int d = 0; d < 3; ++d) {
          const double want = single ? double(float(x[d])) : x[d];
          INFO("zone " << zone << " node " << i << " " << j << " " << k << " d " << d);
          REQUIRE(b.node(i, j, k)[d] == want);
        }
      }
}

}  // namespace

TEST_CASE("read_case reads zones, coordinates, families and reference values of a raw file",
          "[io][cgns]") {
  const io::CaseFile c = io::read_case(raw_case_file());
  REQUIRE(c.grid.blocks.size() == 3);
  const auto& A = c.grid.blocks[0];
  const auto& B = c.grid.blocks[1];
  const auto& C = c.grid.blocks[2];
  CHECK(A.name == "A");
  CHECK(B.name == "B");
  CHECK(C.name == "C");
  CHECK(A.cells == mesh::Ijk{4, 3, 2});
  CHECK(B.cells == mesh::Ijk{3, 2, 2});
  CHECK(C.cells == mesh::Ijk{4, 3, 2});
  for (int z = 0; z < 3; ++z) CHECK(c.grid.blocks[z].id == z);
  check_coordinates(A, 'A', false);
  check_coordinates(B, 'B', true);
  check_coordinates(C, 'C', false);
  CHECK(c.settings_toml == kSettings);
  REQUIRE(c.reference.mach);
  CHECK(*c.reference.mach == 0.3);
  REQUIRE(c.reference.reynolds);
  CHECK(*c.reference.reynolds == 1e4);
  REQUIRE(c.reference.gamma);
  CHECK(*c.reference.gamma == 1.4);
  REQUIRE(c.reference.prandtl);
  CHECK(*c.reference.prandtl == double(0.72f));
}

TEST_CASE("read_case maps BC types directly and through Family_t / FamilyBC_t", "[io][cgns]") {
  const io::CaseFile c = io::read_case(raw_case_file());
  const auto& A = c.grid.blocks[0];
  const auto& B = c.grid.blocks[1];
  REQUIRE(A.patches.size() == 4);
  REQUIRE(B.patches.size() == 5);
  REQUIRE(c.grid.blocks[2].patches.size() == 5);

  const auto& inlet = patch(A, "inlet");
  CHECK(inlet.kind == BcKind::Inlet);
  CHECK(inlet.family == "Inflow");
  CHECK(inlet.face == Face::IMin);
  CHECK(inlet.range == range(0, 0, 0, 0, 3, 2));
  const auto& wing = patch(A, "wing");
  CHECK(wing.kind == BcKind::Wall);
  CHECK(wing.family == "Wing");
  CHECK(wing.face == Face::JMin);
  CHECK(wing.range == range(0, 0, 0, 4, 0, 2));
  CHECK(patch(A, "top").kind == BcKind::Farfield);
  CHECK(patch(A, "top").face == Face::JMax);
  const auto& sym = patch(A, "symmetry");  // BCType given directly, no family
  CHECK(sym.kind == BcKind::Symmetry);
  CHECK(sym.family.empty());
  CHECK(sym.face == Face::KMin);
  CHECK(sym.range == range(0, 0, 0, 4, 3, 0));

  CHECK(patch(B, "outlet").kind == BcKind::Outlet);
  CHECK(patch(B, "outlet").face == Face::JMax);
  CHECK(patch(B, "outlet").range == range(0, 2, 0, 3, 2, 2));
  CHECK(patch(B, "wing_y0").face == Face::IMax);
  const auto& slip = patch(B, "slip");  // BCWallInviscid, FaceCenter range -> node range
  CHECK(slip.kind == BcKind::Symmetry);
  CHECK(slip.face == Face::KMin);
  CHECK(slip.range == range(0, 0, 0, 3, 2, 0));
}

TEST_CASE("read_case reads 1-to-1 interfaces and completes one-sided ones", "[io][cgns]") {
  const std::string path = raw_case_file();
  SECTION("as in the file") {
    const io::CaseFile raw = io::read_case_unchecked(path);
    CHECK(raw.grid.blocks[0].interfaces.size() == 1);  // A_C only: B_A is on B's side only
    REQUIRE(raw.grid.blocks[1].interfaces.size() == 1);
    const auto& ba = raw.grid.blocks[1].interfaces[0];
    CHECK(ba.name == "B_A");
    CHECK(ba.donor == 0);
    CHECK(ba.face == Face::JMin);
    CHECK(ba.donor_face == Face::IMax);
    CHECK(ba.range == range(0, 0, 0, 3, 0, 2));
    // donor_range.lo / hi are the donor nodes of range.lo / hi.
    CHECK(ba.donor_range == range(4, 3, 0, 4, 0, 2));
    CHECK(ba.transform.t == std::array<int, 3>{-2, 1, 3});
  }
  SECTION("completed by read_case") {
    const io::CaseFile c = io::read_case(path);
    const auto& A = c.grid.blocks[0];
    REQUIRE(A.interfaces.size() == 2);
    const auto& ac = A.interfaces[0];
    CHECK(ac.name == "A_C");
    CHECK(ac.donor == 2);
    CHECK(ac.face == Face::KMax);
    CHECK(ac.donor_face == Face::KMin);
    CHECK(ac.range == range(0, 0, 2, 4, 3, 2));
    CHECK(ac.donor_range == range(0, 0, 0, 4, 3, 0));
    CHECK(ac.transform.t == std::array<int, 3>{1, 2, 3});
    const auto& ab = A.interfaces[1];  // added reverse of B_A
    CHECK(ab.donor == 1);
    CHECK(ab.face == Face::IMax);
    CHECK(ab.donor_face == Face::JMin);
    CHECK(ab.range == range(4, 0, 0, 4, 3, 2));
    CHECK(ab.donor_range == range(3, 0, 0, 0, 0, 2));
    CHECK(ab.transform.t == std::array<int, 3>{2, -1, 3});
    CHECK(c.grid.blocks[2].interfaces.size() == 1);
  }
}

TEST_CASE("read_case reads ADF files like HDF5 files", "[io][cgns]") {
  const std::string dir = test::scratch_dir("read_adf");
  test::write_raw_case(dir + "/adf.cgns", kSettings, true);
  test::write_raw_case(dir + "/hdf5.cgns", kSettings, false);
  const io::CaseFile adf = io::read_case(dir + "/adf.cgns");
  const io::CaseFile hdf5 = io::read_case(dir + "/hdf5.cgns");
  REQUIRE(adf.grid.blocks.size() == hdf5.grid.blocks.size());
  for (std::size_t z = 0; z < adf.grid.blocks.size(); ++z) {
    CHECK(adf.grid.blocks[z].xyz == hdf5.grid.blocks[z].xyz);
    CHECK(adf.grid.blocks[z].patches.size() == hdf5.grid.blocks[z].patches.size());
    CHECK(adf.grid.blocks[z].interfaces.size() == hdf5.grid.blocks[z].interfaces.size());
  }
  CHECK(adf.settings_toml == kSettings);
}

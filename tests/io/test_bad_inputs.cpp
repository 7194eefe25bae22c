// Bad input files: every one an InputError whose text names the file and the node at fault.
#include <cgns_io.h>
#include <cgnslib.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "io/cgns_case.hpp"
#include "io_support.hpp"
#include "mesh/error.hpp"
#include "raw_cgns.hpp"

using namespace flapwing;
using Catch::Contains;

namespace {

// Two 3 x 3 x 3-node zones "L" and "R"; every face of both gets a farfield family BC except
// L imax / R imin, joined by a 1-to-1 interface L_R (on L's side only).
void write_pair(const std::string& path) {
  int B = 0;
  const int fn = test::raw_open(path, 3, B);
  int F = 0, FB = 0;
  CG(cg_family_write(fn, B, "Far", &F));
  CG(cg_fambc_write(fn, B, F, "FamilyBC", CGNS_ENUMV(BCFarfield), &FB));
  const int L = test::raw_box_zone(fn, B, "L", 3, 3, 3);
  const int R = test::raw_box_zone(fn, B, "R", 3, 3, 3);
  for (int Z : {L, R}) {
    test::raw_family_bc(fn, B, Z, "jmin", {1, 1, 1, 3, 1, 3}, "Far");
    test::raw_family_bc(fn, B, Z, "jmax", {1, 3, 1, 3, 3, 3}, "Far");
    test::raw_family_bc(fn, B, Z, "kmin", {1, 1, 1, 3, 3, 1}, "Far");
    test::raw_family_bc(fn, B, Z, "kmax", {1, 1, 3, 3, 3, 3}, "Far");
  }
  test::raw_family_bc(fn, B, L, "imin", {1, 1, 1, 1, 3, 3}, "Far");
  test::raw_family_bc(fn, B, R, "imax", {3, 1, 1, 3, 3, 3}, "Far");
  const cgsize_t range[6] = {3, 1, 1, 3, 3, 3};
  const cgsize_t d[6] = {1, 1, 1, 1, 3, 3};
  const int t[3] = {1, 2, 3};
  int I = 0;
  CG(cg_1to1_write(fn, B, L, "L_R", "R", range, d, t, &I));
  test::raw_close(fn);
}

}  // namespace

TEST_CASE("missing, truncated and non-CGNS files are reported with the file name", "[io][cgns]") {
  const std::string dir = test::scratch_dir("bad_files");
  const std::string missing = dir + "/does_not_exist.cgns";
  CHECK_THROWS_WITH(io::read_case(missing), Contains(missing) && Contains("does not exist"));

  const std::string text = dir + "/notes.cgns";
  test::write_text_file(text, "this is not a CGNS file\n");
  CHECK_THROWS_WITH(io::read_case(text), Contains(text) && Contains("not a readable CGNS file"));

  const std::string whole = dir + "/whole.cgns";
  io::write_case(whole, test::sample_grid(), "a = 1\n");
  REQUIRE_NOTHROW(io::read_case(whole));
  for (const double fraction : {0.5, 0.02, 0.9, 0.99}) {
    INFO("truncated to " << fraction);
    const std::string truncated = dir + "/truncated.cgns";
    std::filesystem::copy_file(whole, truncated, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(truncated,
                                 std::uintmax_t(fraction * std::filesystem::file_size(whole)));
    CHECK_THROWS_AS(io::read_case(truncated), InputError);
    CHECK_THROWS_WITH(io::read_case(truncated), Contains(truncated));
  }

  CHECK_THROWS_WITH(io::read_case(dir), Contains(dir) && Contains("not a regular file"));
  CHECK_THROWS_WITH(io::write_settings(missing, "x"), Contains(missing));
}

TEST_CASE("write_case refuses zone names CGNS cannot hold, before creating the file",
          "[io][cgns]") {
  const std::string path = test::scratch_dir("bad_names") + "/case.cgns";
  mesh::MultiBlock grid = test::sample_grid();
  grid.blocks[2].name = grid.blocks[0].name;
  CHECK_THROWS_WITH(io::write_case(path, grid, ""),
                    Contains(path) && Contains("/Base/blk1") && Contains("used twice"));
  grid.blocks[2].name = std::string(33, 'z');
  CHECK_THROWS_WITH(io::write_case(path, grid, ""), Contains("not a valid CGNS name"));
  CHECK_FALSE(std::filesystem::exists(path));
}

TEST_CASE("unstructured and 2D zones are rejected naming the node", "[io][cgns]") {
  const std::string dir = test::scratch_dir("bad_zones");
  SECTION("unstructured") {
    const std::string path = dir + "/unstructured.cgns";
    int B = 0;
    const int fn = test::raw_open(path, 3, B);
    cgsize_t size[3] = {8, 1, 0};
    int Z = 0;
    CG(cg_zone_write(fn, B, "tets", size, CGNS_ENUMV(Unstructured), &Z));
    test::raw_close(fn);
    CHECK_THROWS_WITH(io::read_case(path), Contains(path) && Contains("/Base/tets") &&
                                               Contains("Unstructured zone is not supported"));
  }
  SECTION("cell dimension 2") {
    const std::string path = dir + "/surface.cgns";
    int B = 0;
    const int fn = test::raw_open(path, 2, B);
    cgsize_t size[6] = {3, 3, 2, 2, 0, 0};
    int Z = 0;
    CG(cg_zone_write(fn, B, "plate", size, CGNS_ENUMV(Structured), &Z));
    test::raw_close(fn);
    CHECK_THROWS_WITH(io::read_case(path),
                      Contains(path) && Contains("/Base/plate") && Contains("cell dimension 2"));
  }
}

TEST_CASE("a face without BC is reported naming zone and face", "[io][cgns]") {
  mesh::MultiBlock grid = test::sample_grid();
  auto& patches = grid.blocks[0].patches;
  const auto it = std::find_if(patches.begin(), patches.end(),
                               [](const auto& p) { return p.face == mesh::Face::JMax; });
  REQUIRE(it != patches.end());
  patches.erase(it);
  const std::string path = test::scratch_dir("missing_bc") + "/case.cgns";
  io::write_case(path, grid, "");
  CHECK_NOTHROW(io::read_case_unchecked(path));
  CHECK_THROWS_WITH(io::read_case(path), Contains(path) && Contains("blk1") && Contains("jmax") &&
                                             Contains("missing BC"));
}

TEST_CASE("1-to-1 interfaces whose ranges do not match are rejected", "[io][cgns]") {
  const std::string dir = test::scratch_dir("bad_interface");
  const std::string good = dir + "/good.cgns";
  write_pair(good);
  CHECK_NOTHROW(io::read_case(good));
  // cgnslib refuses to write mismatched ranges: overwrite PointRangeDonor at the node level.
  const std::string bad = dir + "/bad.cgns";
  write_pair(bad);
  int cgio = 0;
  double root = 0, id = 0;
  REQUIRE(cgio_open_file(bad.c_str(), CGIO_MODE_MODIFY, CGIO_FILE_NONE, &cgio) == CG_OK);
  REQUIRE(cgio_get_root_id(cgio, &root) == CG_OK);
  REQUIRE(cgio_get_node_id(cgio, root, "/Base/L/ZoneGridConnectivity/L_R/PointRangeDonor", &id) ==
          CG_OK);
  const cgsize_t donor[6] = {1, 1, 1, 1, 2, 3};  // 3 x 3 nodes against 2 x 3
  REQUIRE(cgio_write_all_data(cgio, id, donor) == CG_OK);
  REQUIRE(cgio_close_file(cgio) == CG_OK);
  CHECK_THROWS_WITH(io::read_case(bad), Contains(bad) &&
                                            Contains("/Base/L/ZoneGridConnectivity/L_R") &&
                                            Contains("differ in size"));
}

TEST_CASE("unsupported BC types, point lists and overset connectivity are rejected", "[io][cgns]") {
  const std::string dir = test::scratch_dir("bad_content");
  const std::string path = dir + "/case.cgns";
  write_pair(path);
  int fn = 0;
  SECTION("BCType") {
    CG(cg_open(path.c_str(), CG_MODE_MODIFY, &fn));
    const cgsize_t r[6] = {1, 1, 1, 1, 1, 1};
    int BC = 0;
    CG(cg_boco_write(fn, 1, 1, "odd", CGNS_ENUMV(BCExtrapolate), CGNS_ENUMV(PointRange), 2, r,
                     &BC));
    test::raw_close(fn);
    CHECK_THROWS_WITH(io::read_case(path), Contains(path) && Contains("/Base/L/ZoneBC/odd") &&
                                               Contains("BCType BCExtrapolate is not supported"));
  }
  SECTION("FamilyBC type") {
    CG(cg_open(path.c_str(), CG_MODE_MODIFY, &fn));
    int F = 0, FB = 0;
    CG(cg_family_write(fn, 1, "Odd", &F));
    CG(cg_fambc_write(fn, 1, F, "FamilyBC", CGNS_ENUMV(BCDegeneratePoint), &FB));
    const cgsize_t r[6] = {1, 1, 1, 1, 1, 1};
    int BC = 0;
    CG(cg_boco_write(fn, 1, 2, "odd", CGNS_ENUMV(FamilySpecified), CGNS_ENUMV(PointRange), 2, r,
                     &BC));
    CG(cg_goto(fn, 1, "Zone_t", 2, "ZoneBC_t", 1, "BC_t", BC, "end"));
    CG(cg_famname_write("Odd"));
    test::raw_close(fn);
    CHECK_THROWS_WITH(io::read_case(path), Contains("/Base/Odd/FamilyBC") &&
                                               Contains("BCDegeneratePoint is not supported"));
  }
  SECTION("unknown family") {
    CG(cg_open(path.c_str(), CG_MODE_MODIFY, &fn));
    const cgsize_t r[6] = {1, 1, 1, 1, 1, 1};
    int BC = 0;
    CG(cg_boco_write(fn, 1, 1, "lost", CGNS_ENUMV(FamilySpecified), CGNS_ENUMV(PointRange), 2, r,
                     &BC));
    CG(cg_goto(fn, 1, "Zone_t", 1, "ZoneBC_t", 1, "BC_t", BC, "end"));
    CG(cg_famname_write("Nowhere"));
    test::raw_close(fn);
    CHECK_THROWS_WITH(io::read_case(path), Contains("/Base/L/ZoneBC/lost") &&
                                               Contains("FamilyName Nowhere names no Family_t"));
  }
  SECTION("family without FamilyBC") {
    CG(cg_open(path.c_str(), CG_MODE_MODIFY, &fn));
    int F = 0;
    CG(cg_family_write(fn, 1, "Bare", &F));
    CG(cg_goto(fn, 1, "Zone_t", 2, "ZoneBC_t", 1, "BC_t", 1, "end"));
    CG(cg_delete_node("FamilyName"));
    CG(cg_famname_write("Bare"));
    test::raw_close(fn);
    CHECK_THROWS_WITH(io::read_case(path), Contains("/Base/Bare") && Contains("has no FamilyBC_t"));
  }
  SECTION("range inside the zone") {
    CG(cg_open(path.c_str(), CG_MODE_MODIFY, &fn));
    const cgsize_t r[6] = {2, 1, 1, 2, 3, 3};
    int BC = 0;
    CG(cg_boco_write(fn, 1, 1, "inner", CGNS_ENUMV(BCWall), CGNS_ENUMV(PointRange), 2, r, &BC));
    test::raw_close(fn);
    CHECK_THROWS_WITH(io::read_case(path),
                      Contains("/Base/L/ZoneBC/inner") && Contains("does not lie on a face of L"));
  }
  SECTION("PointList") {
    CG(cg_open(path.c_str(), CG_MODE_MODIFY, &fn));
    const cgsize_t pts[6] = {1, 1, 1, 1, 2, 1};
    int BC = 0;
    CG(cg_boco_write(fn, 1, 1, "listed", CGNS_ENUMV(BCWall), CGNS_ENUMV(PointList), 2, pts, &BC));
    test::raw_close(fn);
    CHECK_THROWS_WITH(io::read_case(path),
                      Contains("/Base/L/ZoneBC/listed") && Contains("PointList is not supported"));
  }
  SECTION("overset") {
    CG(cg_open(path.c_str(), CG_MODE_MODIFY, &fn));
    const cgsize_t pts[3] = {2, 2, 2};
    int I = 0;
    CG(cg_conn_write(fn, 1, 1, "chimera", CGNS_ENUMV(CellCenter), CGNS_ENUMV(Overset),
                     CGNS_ENUMV(PointList), 1, pts, "R", CGNS_ENUMV(Structured),
                     CGNS_ENUMV(CellListDonor), CGNS_ENUMV(Integer), 1, pts, &I));
    test::raw_close(fn);
    CHECK_THROWS_WITH(io::read_case(path),
                      Contains("/Base/L/ZoneGridConnectivity/chimera") && Contains("overset"));
  }
  SECTION("non-matching abutting") {
    CG(cg_open(path.c_str(), CG_MODE_MODIFY, &fn));
    const cgsize_t range[6] = {1, 1, 1, 1, 3, 3};
    const cgsize_t donor[9] = {3, 1, 1, 3, 2, 1, 3, 3, 1};
    int I = 0;
    CG(cg_conn_write(fn, 1, 1, "sliding", CGNS_ENUMV(Vertex), CGNS_ENUMV(Abutting),
                     CGNS_ENUMV(PointRange), 2, range, "R", CGNS_ENUMV(Structured),
                     CGNS_ENUMV(PointListDonor), CGNS_ENUMV(Integer), 3, donor, &I));
    test::raw_close(fn);
    CHECK_THROWS_WITH(io::read_case(path), Contains("/Base/L/ZoneGridConnectivity/sliding") &&
                                               Contains("non-matching (Abutting)"));
  }
}

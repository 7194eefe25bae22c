// Case files: the flapwing-wing-grid tool's output reads back (families, interfaces, settings)
// and passes cgnscheck; a Plot3D grid converted by plot3d_to_cgns gets its BCs as the case
// builder's [[grid.patch]] entries give them, its interfaces from connect_matching_faces, and
// then partitions and deforms.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/cgns_case.hpp"
#include "mesh/deform.hpp"
#include "mesh/deform_connect.hpp"
#include "mesh/error.hpp"
#include "mesh/partition.hpp"
#include "mesh/quality.hpp"
#include "mesh/wing_grid.hpp"
#include "mesh/wing_plot3d.hpp"
#include "tests/mesh_wing/wing_shapes.hpp"

using namespace flapwing;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(FLAPWING_BINARY_DIR) / "tests" / "mesh_wing" / "scratch";
  fs::create_directories(d);
  return d / name;
}

// Runs a shell command; returns its exit status and puts stdout + stderr into `out`.
int run(const std::string& cmd, std::string& out) {
  const fs::path log = scratch("command.log");
  const int rc = std::system((cmd + " > " + log.string() + " 2>&1").c_str());
  std::ifstream f(log);
  std::stringstream s;
  s << f.rdbuf();
  out = s.str();
  return rc;
}

bool have(const std::string& program) {
  std::string out;
  return run("command -v " + program, out) == 0;
}

}  // namespace

TEST_CASE("wing case: flapwing-wing-grid output reads back and passes cgnscheck", "[unit]") {
  const fs::path file = scratch("wing_coarse.cgns");
  std::string out;
  const std::string tool = std::string(FLAPWING_BINARY_DIR) + "/tools/flapwing-wing-grid";
  REQUIRE(run(tool + " --level coarse -o " + file.string() + " --set case.title=ci", out) == 0);
  INFO(out);
  CHECK_THAT(out, Catch::Matchers::Contains("cells 77064 in 8 blocks"));
  const io::CaseFile c = io::read_case(file.string());
  const auto ref = mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Coarse));
  REQUIRE(c.grid.blocks.size() == ref.blocks.size());
  std::size_t itfs = 0, ref_itfs = 0;
  for (const auto& r : ref.blocks) {  // the file may order the zones differently
    const auto z = std::find_if(c.grid.blocks.begin(), c.grid.blocks.end(),
                                [&](const mesh::Block& b) { return b.name == r.name; });
    REQUIRE(z != c.grid.blocks.end());
    CHECK(z->xyz == r.xyz);
    CHECK(z->patches.size() == r.patches.size());
    itfs += z->interfaces.size();
    ref_itfs += r.interfaces.size();
  }
  CHECK(itfs == ref_itfs);
  CHECK_THAT(c.settings_toml, Catch::Matchers::Contains("reynolds = 30000"));
  CHECK_THAT(c.settings_toml, Catch::Matchers::Contains("title = \"ci\""));
  if (have("cgnscheck")) {
    REQUIRE(run("cgnscheck " + file.string(), out) == 0);
    INFO(out);
    CHECK(out.find("ERROR") == std::string::npos);
    CHECK(out.find("WARNING") == std::string::npos);
  } else {
    WARN("cgnscheck not installed: check skipped");
  }
}

TEST_CASE("wing case: Plot3D import, BCs by face, geometric interfaces, partition, deform",
          "[unit]") {
  if (!have("plot3d_to_cgns")) {
    WARN("plot3d_to_cgns (cgns-convert) not installed: test skipped");
    return;
  }
  const auto ref = mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Coarse));
  const fs::path xyz = scratch("wing.xyz"), cgns = scratch("wing_plot3d.cgns");
  mesh::write_plot3d(xyz.string(), ref);
  std::string out;
  REQUIRE(run("plot3d_to_cgns -f -d " + xyz.string() + " " + cgns.string(), out) == 0);
  io::CaseFile f = io::read_case_unchecked(cgns.string());
  REQUIRE(f.grid.blocks.size() == ref.blocks.size());
  // [[grid.patch]] {zone, face, kind, family} as tools/case_builder.cpp applies them.
  for (std::size_t b = 0; b < ref.blocks.size(); ++b) {
    auto& blk = f.grid.blocks[b];
    CHECK(blk.patches.empty());
    CHECK(blk.interfaces.empty());
    for (const auto& p : ref.blocks[b].patches) {
      mesh::Patch q = p;
      q.range = {{0, 0, 0}, blk.cells};
      const int d = mesh::face_dir(p.face);
      q.range.lo[d] = q.range.hi[d] = mesh::face_is_max(p.face) ? blk.cells[d] : 0;
      REQUIRE(q.range == p.range);  // all BCs of the wing grid are whole faces
      blk.patches.push_back(q);
    }
  }
  const int added = mesh::connect_matching_faces(f.grid, 1e-9);
  // 13 pairs: 3 i-cuts in 2 span layers, 4 at the tip, the wake cut and 2 outboard cuts.
  CHECK(added == 26);
  try {
    mesh::validate_topology(f.grid, cgns.string());
  } catch (const InputError& e) {
    FAIL(e.what());
  }
  mesh::PartitionOptions po;
  po.ranks = 3;
  const auto part = mesh::partition(f.grid, po, 0);
  REQUIRE_NOTHROW(mesh::validate_topology(part.pieces, "pieces"));
  // Deform the zones and the pieces of rank 0: the same displacement on every node.
  // The mirror plane of the whole grid, as coupling/wing_grid.cpp gives it to every rank: the
  // pieces of one rank need not touch the symmetry plane (then they would find none and fit a
  // different interpolant).
  mesh::DeformOptions o;
  mesh::SymmetryPlane plane;
  REQUIRE(mesh::symmetry_plane_of(f.grid, plane));
  o.plane = plane;
  mesh::GridDeformer whole(f.grid, o);
  mesh::GridDeformer pieces(part.pieces, whole.wall_points(), o);
  test::WingBending shape;
  shape.tip_deflection = 0.03;
  const auto d = shape.on(whole.wall_points());
  auto zones_out = f.grid;
  auto pieces_out = part.pieces;
  whole.deform(d, zones_out);
  pieces.deform(d, pieces_out);
  CHECK(mesh::min_volume_ratio(zones_out, f.grid) > 0.5);
  double worst = 0.0;
  for (const auto& p : pieces_out.blocks) {
    if (!p.has_coordinates()) continue;
    const auto& z = zones_out.blocks[p.zone];
    for (int k = 0; k <= p.cells[2]; ++k)
      for (int j = 0; j <= p.cells[1]; ++j)
        for (int i = 0; i <= p.cells[0]; ++i)
          for (int r = 0; r < 3; ++r)
            worst = std::max(worst, std::abs(p.node(i, j, k)[r] - z.node(i + p.zone_offset[0],
                                                                         j + p.zone_offset[1],
                                                                         k + p.zone_offset[2])[r]));
  }
  CHECK(worst == 0.0);
}

// write_case -> read_case round trip and cgnscheck on the written file.
#include <algorithm>
#include <catch2/catch.hpp>
#include <map>

#include "io/cgns_case.hpp"
#include "io_support.hpp"
#include "mesh/box_grid.hpp"

using namespace flapwing;

namespace {

const std::string kSettings =
    "[flow]\nmach = 0.25\nreynolds = 5.0e4\n\n[output]\nprefix = \"wing\" # comment\n";

template <class T>
std::vector<T> by_name(std::vector<T> v) {
  std::sort(v.begin(), v.end(), [](const T& a, const T& b) { return a.name < b.name; });
  return v;
}

void check_patches_equal(const mesh::Block& got, const mesh::Block& want) {
  const auto g = by_name(got.patches), w = by_name(want.patches);
  REQUIRE(g.size() == w.size());
  for (std::size_t p = 0; p < g.size(); ++p) {
    INFO("zone " << want.name << " patch " << w[p].name);
    CHECK(g[p].name == w[p].name);
    CHECK(g[p].family == w[p].family);
    CHECK(g[p].kind == w[p].kind);
    CHECK(g[p].face == w[p].face);
    CHECK(g[p].range == w[p].range);
  }
}

void check_interfaces_equal(const mesh::Block& got, const mesh::Block& want) {
  const auto g = by_name(got.interfaces), w = by_name(want.interfaces);
  REQUIRE(g.size() == w.size());
  for (std::size_t q = 0; q < g.size(); ++q) {
    INFO("zone " << want.name << " interface " << w[q].name);
    CHECK(g[q].name == w[q].name);
    CHECK(g[q].donor == w[q].donor);
    CHECK(g[q].face == w[q].face);
    CHECK(g[q].donor_face == w[q].donor_face);
    CHECK(g[q].range == w[q].range);
    CHECK(g[q].donor_range == w[q].donor_range);
    CHECK(g[q].transform == w[q].transform);
  }
}

// The sample grid has the same BC name on several faces of a block; the writer makes names
// unique within a zone: rename the same way to compare.
mesh::MultiBlock with_unique_patch_names(mesh::MultiBlock grid) {
  for (auto& b : grid.blocks) {
    std::map<std::string, int> seen;
    for (auto& p : b.patches) {
      const int n = ++seen[p.name];
      if (n > 1) p.name += "_" + std::to_string(n);
    }
  }
  return grid;
}

}  // namespace

TEST_CASE("write_case -> read_case round trips grid, BCs, interfaces and settings", "[io][cgns]") {
  const mesh::MultiBlock grid = test::sample_grid();
  REQUIRE_NOTHROW(mesh::validate_topology(grid, "sample grid"));
  const std::string path = test::scratch_dir("case_roundtrip") + "/case.cgns";
  io::write_case(path, grid, kSettings);

  const io::CaseFile c = io::read_case(path);
  CHECK(c.path == path);
  CHECK(c.settings_toml == kSettings);
  const mesh::MultiBlock want = with_unique_patch_names(grid);
  REQUIRE(c.grid.blocks.size() == want.blocks.size());
  for (std::size_t z = 0; z < want.blocks.size(); ++z) {
    const auto& g = c.grid.blocks[z];
    const auto& w = want.blocks[z];
    CHECK(g.name == w.name);
    CHECK(g.id == int(z));
    CHECK(g.cells == w.cells);
    CHECK(g.xyz == w.xyz);  // bit for bit
    check_patches_equal(g, w);
    check_interfaces_equal(g, w);
  }

  const auto check = test::cgnscheck(path);
  INFO(check.output);
  CHECK(check.exit_code == 0);
  CHECK(check.output.find("ERROR") == std::string::npos);
  CHECK(check.output.find("WARNING") == std::string::npos);
}

TEST_CASE("write_case writes missing interface reverses; write_settings replaces the settings",
          "[io][cgns]") {
  mesh::MultiBlock one_sided = test::sample_grid();
  mesh::MultiBlock complete = one_sided;
  for (auto& b : one_sided.blocks) {
    auto& itf = b.interfaces;
    itf.erase(std::remove_if(itf.begin(), itf.end(), [&](const auto& c) { return c.donor < b.id; }),
              itf.end());
  }
  const std::string path = test::scratch_dir("case_settings") + "/case.cgns";
  io::write_case(path, one_sided, "a = 1\n");
  const io::CaseFile c = io::read_case_unchecked(path);
  for (std::size_t z = 0; z < complete.blocks.size(); ++z) {
    CHECK(c.grid.blocks[z].interfaces.size() == complete.blocks[z].interfaces.size());
  }
  CHECK(c.settings_toml == "a = 1\n");
  io::write_settings(path, kSettings);
  CHECK(io::read_case(path).settings_toml == kSettings);
  io::write_settings(path, "");
  CHECK(io::read_case(path).settings_toml.empty());
  CHECK(test::cgnscheck(path).exit_code == 0);
}

namespace {

// One C-grid block around a slit: (u, v) in [-1.5, 1.5] x [0, 1] mapped by (u + i v)^2, so the
// jmin face folds onto itself (wake cut, Transform [-1, -2, 3], written on one side only).
mesh::MultiBlock c_grid() {
  mesh::Block b;
  b.id = b.zone = 0;
  b.name = "cgrid";
  b.cells = {8, 3, 2};
  b.xyz.resize(3 * b.num_nodes());
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 8; ++i) {
        const double u = -1.5 + 1.5 * i / 4.0, v = j / 3.0;
        double* x = b.node(i, j, k);
        x[0] = u * u - v * v;
        x[1] = 2 * u * v;
        x[2] = 0.2 * k;
      }
  using mesh::Face;
  b.patches.push_back(
      {"outflow_lower", "outflow", mesh::BcKind::Outlet, Face::IMin, {{0, 0, 0}, {0, 3, 2}}});
  b.patches.push_back(
      {"outflow_upper", "outflow", mesh::BcKind::Outlet, Face::IMax, {{8, 0, 0}, {8, 3, 2}}});
  b.patches.push_back({"far", "far", mesh::BcKind::Farfield, Face::JMax, {{0, 3, 0}, {8, 3, 2}}});
  b.patches.push_back({"sym0", "sym", mesh::BcKind::Symmetry, Face::KMin, {{0, 0, 0}, {8, 3, 0}}});
  b.patches.push_back({"sym1", "sym", mesh::BcKind::Symmetry, Face::KMax, {{0, 0, 2}, {8, 3, 2}}});
  mesh::Interface wake;
  wake.name = "wake";
  wake.donor = 0;
  wake.face = wake.donor_face = Face::JMin;
  wake.range = {{0, 0, 0}, {4, 0, 2}};
  wake.donor_range = {{8, 0, 0}, {4, 0, 2}};
  wake.transform.t = {-1, -2, 3};
  b.interfaces.push_back(wake);
  mesh::MultiBlock grid;
  grid.blocks.push_back(b);
  return grid;
}

}  // namespace

TEST_CASE("a zone connected to itself (C-grid wake cut) round trips", "[io][cgns]") {
  mesh::MultiBlock grid = c_grid();
  const std::string path = test::scratch_dir("case_cgrid") + "/cgrid.cgns";
  io::write_case(path, grid, "");
  const io::CaseFile c = io::read_case(path);
  mesh::complete_interfaces(grid);
  REQUIRE(grid.blocks[0].interfaces.size() == 2);
  REQUIRE(c.grid.blocks.size() == 1);
  CHECK(c.grid.blocks[0].xyz == grid.blocks[0].xyz);
  check_patches_equal(c.grid.blocks[0], grid.blocks[0]);
  check_interfaces_equal(c.grid.blocks[0], grid.blocks[0]);
  const auto check = test::cgnscheck(path);
  INFO(check.output);
  CHECK(check.exit_code == 0);
  CHECK(check.output.find("ERROR") == std::string::npos);
  CHECK(check.output.find("WARNING") == std::string::npos);
}

TEST_CASE("a case of twelve zones round trips; zone ids follow cgnslib's order by name",
          "[io][cgns]") {
  mesh::BoxGridSpec spec;
  spec.cells = {6, 4, 4};
  spec.blocks = {3, 2, 2};
  spec.orientation = [](int bi, int bj, int) {
    return (bi + bj) % 2 ? mesh::Transform{{2, -1, 3}} : mesh::Transform{{1, 2, 3}};
  };
  const mesh::MultiBlock grid = mesh::make_box_grid(spec);
  const std::string path = test::scratch_dir("case_twelve") + "/case.cgns";
  io::write_case(path, grid, "");
  const io::CaseFile c = io::read_case(path);
  REQUIRE(c.grid.blocks.size() == 12);
  CHECK(c.grid.blocks[1].name == "blk10");  // sorted by name
  auto find = [](const mesh::MultiBlock& mb, const std::string& name) -> const mesh::Block& {
    for (const auto& b : mb.blocks)
      if (b.name == name) return b;
    FAIL("no zone " << name);
    throw;
  };
  const mesh::MultiBlock want = with_unique_patch_names(grid);
  for (const auto& w : want.blocks) {
    const mesh::Block& g = find(c.grid, w.name);
    CHECK(g.cells == w.cells);
    CHECK(g.xyz == w.xyz);
    check_patches_equal(g, w);
    const auto gi = by_name(g.interfaces), wi = by_name(w.interfaces);
    REQUIRE(gi.size() == wi.size());
    for (std::size_t q = 0; q < gi.size(); ++q) {
      INFO("zone " << w.name << " interface " << wi[q].name);
      CHECK(c.grid.blocks[gi[q].donor].name == want.blocks[wi[q].donor].name);
      CHECK(gi[q].range == wi[q].range);
      CHECK(gi[q].donor_range == wi[q].donor_range);
      CHECK(gi[q].transform == wi[q].transform);
    }
  }
}

// Topology checks: transforms, interface completion, partition and the input errors of
// validate_topology.
#include <catch2/catch.hpp>

#include "mesh/error.hpp"
#include "mesh/partition.hpp"
#include "tests/mesh/grids.hpp"

using namespace flapwing;
using Catch::Matchers::Contains;

TEST_CASE("transform: inverse and index maps", "[unit]") {
  for (const auto& t : test::all_orientations()) {
    REQUIRE(t.valid());
    const auto inv = t.inverse();
    const mesh::Ijk d{3, -5, 7};
    CHECK(inv.apply(t.apply(d)) == d);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) CHECK(t.matrix(b, a) == inv.matrix(a, b));
  }
  CHECK_FALSE(mesh::Transform{{1, 1, 3}}.valid());
  CHECK_FALSE(mesh::Transform{{0, 2, 3}}.valid());
}

TEST_CASE("topology: box grid is valid and interfaces come in pairs", "[unit]") {
  const auto zones = mesh::make_box_grid(test::rotated_box_spec(1));
  REQUIRE_NOTHROW(mesh::validate_topology(zones, "box"));
  long n = 0;
  for (const auto& b : zones.blocks) n += b.interfaces.size();
  CHECK(n == 24);  // 12 shared faces in a 2x2x2 box, both sides
  mesh::MultiBlock one_sided = zones;
  for (auto& b : one_sided.blocks)
    std::erase_if(b.interfaces, [&](const mesh::Interface& i) { return i.donor < b.id; });
  mesh::complete_interfaces(one_sided);
  long m = 0;
  for (const auto& b : one_sided.blocks) m += b.interfaces.size();
  CHECK(m == 24);
  REQUIRE_NOTHROW(mesh::validate_topology(one_sided, "box"));
}

TEST_CASE("topology: missing BC and mismatched interface are reported", "[unit]") {
  auto zones = mesh::make_box_grid(test::rotated_box_spec(2));
  SECTION("missing BC names zone and face") {
    auto& b = zones.blocks[3];
    const auto face = b.patches[0].face;
    b.patches.erase(b.patches.begin());
    CHECK_THROWS_WITH(mesh::validate_topology(zones, "case.cgns"),
                      Contains("case.cgns: zone 'blk4' face " + std::string(mesh::face_name(face))) &&
                          Contains("missing BC"));
  }
  SECTION("interface ranges that do not match") {
    auto& itf = zones.blocks[0].interfaces[0];
    const int t = (mesh::face_dir(itf.face) + 1) % 3;
    itf.donor_range.hi[t] += (itf.donor_range.hi[t] > itf.donor_range.lo[t]) ? -1 : 1;
    CHECK_THROWS_WITH(mesh::validate_topology(zones, "case.cgns"),
                      Contains("blk1") && Contains("does not match donor"));
  }
  SECTION("overlapping patches") {
    auto& b = zones.blocks[0];
    b.patches.push_back(b.patches[0]);
    CHECK_THROWS_WITH(mesh::validate_topology(zones, "case.cgns"), Contains("overlaps"));
  }
}

TEST_CASE("partition: splits when blocks are fewer than ranks, balances within 10 %", "[unit]") {
  mesh::BoxGridSpec s;
  s.cells = {40, 24, 16};
  const auto zones = mesh::make_box_grid(s);
  for (int ranks = 1; ranks <= 8; ++ranks) {
    mesh::PartitionOptions opt;
    opt.ranks = ranks;
    long total = 0;
    const auto part = mesh::partition(zones, opt, 0);
    for (long l : part.load) total += l;
    INFO(part.summary());
    CHECK(total == zones.num_cells());
    CHECK(part.imbalance <= 0.10 + 1e-12);
    CHECK(int(part.pieces.blocks.size()) >= ranks);
    REQUIRE_NOTHROW(mesh::validate_topology(part.pieces, "pieces"));
  }
}

TEST_CASE("partition: pieces of a rotated multiblock grid stay valid", "[unit]") {
  const auto zones = mesh::make_box_grid(test::rotated_box_spec(3));
  for (int pieces : {9, 13, 20}) {
    mesh::PartitionOptions opt;
    opt.ranks = 3;
    opt.min_pieces = pieces;
    opt.min_cells = 2;
    const auto part = mesh::partition(zones, opt, 0);
    CHECK(int(part.pieces.blocks.size()) >= pieces);
    REQUIRE_NOTHROW(mesh::validate_topology(part.pieces, "pieces"));
  }
}

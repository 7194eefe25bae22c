// Geometric 1-to-1 connectivity: interfaces found from coincident faces must reproduce the
// generator's own interfaces, in every one of the 48 relative block orientations.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <tuple>

#include "mesh/box_grid.hpp"
#include "mesh/deform_connect.hpp"
#include "mesh/wing_grid.hpp"
#include "tests/mesh/grids.hpp"

using namespace flapwing;

namespace {

using Key =
    std::tuple<int, int, int, int, std::array<int, 3>, std::array<int, 3>, std::array<int, 3>>;

// Interfaces as comparable keys (names differ): block, face, donor, donor face, transform,
// range corners.
std::vector<Key> keys(const mesh::MultiBlock& mb) {
  std::vector<Key> k;
  for (const auto& b : mb.blocks)
    for (auto itf : b.interfaces) {
      mesh::normalize_interface(itf);
      k.emplace_back(b.id, int(itf.face), itf.donor, int(itf.donor_face), itf.transform.t,
                     itf.range.lo, itf.donor_range.lo);
    }
  std::sort(k.begin(), k.end());
  return k;
}

mesh::MultiBlock without_interfaces(mesh::MultiBlock mb) {
  for (auto& b : mb.blocks) b.interfaces.clear();
  return mb;
}

}  // namespace

TEST_CASE("connect: wing grid interfaces (wake and outboard cuts) are recovered", "[unit]") {
  const auto mb = mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Coarse));
  auto bare = without_interfaces(mb);
  const int n = mesh::connect_matching_faces(bare, 1e-9);
  CHECK(n == int(keys(mb).size()));
  REQUIRE_NOTHROW(mesh::validate_topology(bare, "reconnected"));
  CHECK(keys(bare) == keys(mb));
}

TEST_CASE("connect: rotated box blocks in all orientations", "[unit]") {
  for (int seed = 0; seed < 6; ++seed) {
    const auto mb = mesh::make_box_grid(test::rotated_box_spec(seed));
    auto bare = without_interfaces(mb);
    mesh::connect_matching_faces(bare, 1e-9);
    INFO("seed " << seed);
    REQUIRE_NOTHROW(mesh::validate_topology(bare, "reconnected"));
    CHECK(keys(bare) == keys(mb));
  }
}

TEST_CASE("connect: faces that only nearly coincide are not connected", "[unit]") {
  auto mb = without_interfaces(mesh::make_box_grid(test::rotated_box_spec(1)));
  // Move block 0's corner node at the box centre (shared by its three interface faces).
  auto& b0 = mb.blocks[0];
  double* centre = nullptr;
  for (int q = 0; q < 8; ++q) {
    double* p = b0.node(q & 1 ? b0.cells[0] : 0, q & 2 ? b0.cells[1] : 0, q & 4 ? b0.cells[2] : 0);
    if (p[0] > 0.0 && p[0] < 1.0 && p[1] > 0.0 && p[1] < 1.7 && p[2] > 0.0 && p[2] < 0.6)
      centre = p;
  }
  REQUIRE(centre != nullptr);
  centre[0] += 1e-6;
  const int n = mesh::connect_matching_faces(mb, 1e-9);
  CHECK(n == 24 - 2 * 3);  // block 0 touches three neighbours through that corner
  CHECK_THROWS(mesh::validate_topology(mb, "reconnected"));
}

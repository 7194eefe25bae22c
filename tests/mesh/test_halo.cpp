// Halo exchange: every interface ghost cell must hold the analytic field evaluated at the
// ghost's true position, which is computed from the grid's analytic node formula continued
// beyond the block (independent of the exchange). Runs at np = 1..4, with and without splitting.
#include <catch2/catch.hpp>

#include "mesh/comm.hpp"
#include "mesh/halo.hpp"
#include "mesh/partition.hpp"
#include "tests/mesh/grids.hpp"

using namespace flapwing;
using flapwing::test::Vec3;

namespace {

double analytic(const Vec3& x) { return 1.0 + 2.0 * x[0] - 3.0 * x[1] + 0.5 * x[2] + 0.25 * x[0] * x[1]; }

Vec3 virtual_centre(const test::VirtualNodes& nodes, const mesh::Block& piece, const mesh::Ijk& c) {
  Vec3 s{0, 0, 0};
  for (int q = 0; q < 8; ++q) {
    const mesh::Ijk g{c[0] + (q & 1) + piece.zone_offset[0], c[1] + ((q >> 1) & 1) + piece.zone_offset[1],
                      c[2] + ((q >> 2) & 1) + piece.zone_offset[2]};
    const Vec3 x = nodes(piece.zone, g);
    for (int r = 0; r < 3; ++r) s[r] += 0.125 * x[r];
  }
  return s;
}

// Returns the number of ghost cells checked on this rank; failures counted in `bad`.
long check_exchange(const mesh::MultiBlock& zones, const test::VirtualNodes& nodes, int min_pieces,
                    long& bad, double& worst) {
  const mesh::Comm comm = mesh::Comm::world();
  mesh::PartitionOptions opt;
  opt.ranks = comm.size();
  opt.min_pieces = min_pieces;
  opt.min_cells = 2;
  const mesh::Partition part = mesh::partition(zones, opt, comm.rank());
  std::vector<mesh::CellField> f;
  for (int p : part.local) {
    const mesh::Block& b = part.pieces.blocks[p];
    f.emplace_back(b.cells, 2, -999.0);
    for (int k = 0; k < b.cells[2]; ++k)
      for (int j = 0; j < b.cells[1]; ++j)
        for (int i = 0; i < b.cells[0]; ++i) {
          const Vec3 x = virtual_centre(nodes, b, {i, j, k});
          f.back()(i, j, k, 0) = analytic(x);
          f.back()(i, j, k, 1) = double(b.zone);
        }
  }
  mesh::HaloExchange halo(part, comm);
  halo.exchange(f);
  long checked = 0;
  for (int l = 0; l < int(part.local.size()); ++l) {
    const mesh::Block& b = part.pieces.blocks[part.local[l]];
    for (const auto& itf : b.interfaces) {
      const mesh::Block& d = part.pieces.blocks[itf.donor];
      mesh::for_each_ghost(b.cells, itf, d.cells, [&](const mesh::Ijk& g, const mesh::Ijk&) {
        const double want = analytic(virtual_centre(nodes, b, g));
        const double got = f[l](g[0], g[1], g[2], 0);
        const double err = std::abs(got - want);
        worst = std::max(worst, err);
        if (err > 1e-12 || f[l](g[0], g[1], g[2], 1) != double(d.zone)) ++bad;
        ++checked;
      });
    }
  }
  return checked;
}

void run_case(const mesh::MultiBlock& zones, const test::VirtualNodes& nodes, int min_pieces) {
  const mesh::Comm comm = mesh::Comm::world();
  long bad = 0;
  double worst = 0.0;
  const long checked = comm.sum(check_exchange(zones, nodes, min_pieces, bad, worst));
  INFO("min_pieces " << min_pieces << ", ghost cells checked " << checked << ", worst error "
                     << comm.max(worst));
  CHECK(checked > 0);
  CHECK(comm.sum(bad) == 0);
}

}  // namespace

TEST_CASE("halo: rotated and flipped 2x2x2 box reproduces an analytic field", "[halo]") {
  for (int seed = 0; seed < 6; ++seed) {  // 6 x 8 blocks: each of the 48 orientations once
    const auto spec = test::rotated_box_spec(seed);
    const mesh::MultiBlock zones = mesh::make_box_grid(spec);
    mesh::validate_topology(zones, "box");
    const auto nodes = test::box_virtual_nodes(spec);
    run_case(zones, nodes, 0);   // no splitting beyond what the rank count needs
    run_case(zones, nodes, 13);  // zones split into pieces of differing shapes
  }
}

TEST_CASE("halo: C-grid wake cut (self-connection with flip) and O-grid periodic", "[halo]") {
  const test::CGrid c;
  const mesh::MultiBlock cz = c.make();
  mesh::validate_topology(cz, "cgrid");
  const test::VirtualNodes cn = [c](int, const mesh::Ijk& g) { return c.node(g); };
  run_case(cz, cn, 0);
  run_case(cz, cn, 5);
  const test::OGrid o;
  const mesh::MultiBlock oz = o.make();
  mesh::validate_topology(oz, "ogrid");
  const test::VirtualNodes on = [o](int, const mesh::Ijk& g) { return o.node(g); };
  run_case(oz, on, 0);
  run_case(oz, on, 4);
}

TEST_CASE("halo: a wrong transform is detected by the analytic check", "[halo]") {
  // Guard against a test that cannot fail: corrupt one interface's transform sign pattern in a
  // way that still passes the size checks (flip a tangential direction) and expect failures.
  auto spec = test::rotated_box_spec(0);
  spec.orientation = nullptr;
  mesh::MultiBlock zones = mesh::make_box_grid(spec);
  auto& itf = zones.blocks[0].interfaces[0];
  const int n = mesh::face_dir(itf.face);
  const int t = (n + 1) % 3;
  itf.transform.t[t] = -itf.transform.t[t];
  std::swap(itf.donor_range.lo[t], itf.donor_range.hi[t]);
  long bad = 0;
  double worst = 0.0;
  const mesh::Comm comm = mesh::Comm::world();
  check_exchange(zones, test::box_virtual_nodes(spec), 0, bad, worst);
  CHECK(comm.sum(bad) > 0);
}

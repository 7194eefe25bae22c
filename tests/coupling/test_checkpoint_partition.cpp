// Checkpoints are stored by zone: state gathered from one partition and extracted into another
// (different pieces and owners) must be identical to the bit, for np = 1..4.
#include <catch2/catch.hpp>
#include <filesystem>

#include "io/checkpoint.hpp"
#include "mesh/box_grid.hpp"
#include "mesh/zone_data.hpp"
#include "tests/mesh/grids.hpp"

using namespace flapwing;

namespace {
// A value unique to (zone, zone cell, component), exactly representable.
double tag(int zone, long cell, int v) {
  return zone * 1e6 + cell * 8.0 + v + 0.125;
}
}  // namespace

TEST_CASE("checkpoint: zone data survive a change of partition bit for bit", "[mpi]") {
  const mesh::Comm comm = mesh::Comm::world();
  const mesh::MultiBlock zones = mesh::make_box_grid(test::rotated_box_spec(4));
  mesh::PartitionOptions a_opt, b_opt;
  a_opt.ranks = b_opt.ranks = comm.size();
  a_opt.min_cells = b_opt.min_cells = 2;
  const auto a = mesh::partition(zones, a_opt, comm.rank());
  b_opt.min_pieces = int(a.pieces.blocks.size()) + 3;
  const auto b = mesh::partition(zones, b_opt, comm.rank());
  REQUIRE(a.pieces.blocks.size() != b.pieces.blocks.size());

  std::vector<mesh::CellField> fa;
  for (int p : a.local) {
    const auto& piece = a.pieces.blocks[p];
    const auto& z = zones.blocks[piece.zone];
    fa.emplace_back(piece.cells, 5);
    for (int k = 0; k < piece.cells[2]; ++k)
      for (int j = 0; j < piece.cells[1]; ++j)
        for (int i = 0; i < piece.cells[0]; ++i) {
          const long zc = (long(k + piece.zone_offset[2]) * z.cells[1] + j + piece.zone_offset[1]) *
                              z.cells[0] +
                          i + piece.zone_offset[0];
          for (int v = 0; v < 5; ++v) fa.back()(i, j, k, v) = tag(piece.zone, zc, v);
        }
  }
  std::vector<const mesh::CellField*> pa;
  for (auto& f : fa) pa.push_back(&f);
  io::Checkpoint c;
  c.step = 7;
  c.time = 0.1 + 0.2;
  for (const auto& z : zones.blocks) c.zone_names.push_back(z.name);
  c.zone_fields["q"] = mesh::gather_zone_cells(a, zones, pa, comm);
  const std::string path = std::string(FLAPWING_BINARY_DIR) + "/test_ckpt_partition_np" +
                           std::to_string(comm.size()) + ".h5";
  if (comm.is_root()) io::write_checkpoint(path, c);
  comm.barrier();
  const io::Checkpoint r = io::read_checkpoint(path);
  CHECK(r.step == 7);
  CHECK(r.time == 0.1 + 0.2);
  long bad = 0, checked = 0;
  for (int p : b.local) {
    const auto& piece = b.pieces.blocks[p];
    const auto& z = zones.blocks[piece.zone];
    mesh::CellField f(piece.cells, 5);
    mesh::extract_piece_cells(r.zone_fields.at("q")[piece.zone], z, piece, f);
    for (int k = 0; k < piece.cells[2]; ++k)
      for (int j = 0; j < piece.cells[1]; ++j)
        for (int i = 0; i < piece.cells[0]; ++i) {
          const long zc = (long(k + piece.zone_offset[2]) * z.cells[1] + j + piece.zone_offset[1]) *
                              z.cells[0] +
                          i + piece.zone_offset[0];
          for (int v = 0; v < 5; ++v, ++checked)
            if (f(i, j, k, v) != tag(piece.zone, zc, v)) ++bad;
        }
  }
  CHECK(comm.sum(checked) == 5 * zones.num_cells());
  CHECK(comm.sum(bad) == 0);
  comm.barrier();
  if (comm.is_root()) std::filesystem::remove(path);
}

TEST_CASE("checkpoint: zone fields gathered zone by zone as the writer asks give the same file",
          "[mpi]") {
  const mesh::Comm comm = mesh::Comm::world();
  const mesh::MultiBlock zones = mesh::make_box_grid(test::rotated_box_spec(4));
  mesh::PartitionOptions opt;
  opt.ranks = comm.size();
  opt.min_cells = 2;
  opt.min_pieces = 7;  // zones cut into pieces on several ranks
  const auto part = mesh::partition(zones, opt, comm.rank());
  std::vector<mesh::CellField> f;
  std::vector<const mesh::CellField*> ptrs;
  for (int p : part.local) {
    const auto& piece = part.pieces.blocks[p];
    f.emplace_back(piece.cells, 3);
    for (int k = 0; k < piece.cells[2]; ++k)
      for (int j = 0; j < piece.cells[1]; ++j)
        for (int i = 0; i < piece.cells[0]; ++i)
          for (int v = 0; v < 3; ++v)
            f.back()(i, j, k, v) = tag(piece.zone, (k * 131 + j) * 17 + i + p, v);
  }
  for (auto& x : f) ptrs.push_back(&x);
  const auto cells = mesh::gather_zone_cells(part, zones, ptrs, comm);
  const auto nodes = mesh::gather_zone_nodes(part, zones, comm);
  io::Checkpoint whole, streamed_part;
  for (const auto& z : zones.blocks) whole.zone_names.push_back(z.name);
  streamed_part.zone_names = whole.zone_names;
  whole.zone_fields["a_cells"] = cells;
  whole.zone_fields["b_nodes"] = nodes;
  whole.zone_fields["c_given"] = nodes;  // a field the Checkpoint holds, between streamed ones
  streamed_part.zone_fields["c_given"] = nodes;
  // Every rank gathers as the root's writer asks: the order is fixed (zone by zone, fields by
  // name), so the other ranks follow the same sequence.
  std::vector<std::pair<std::string, std::size_t>> asked;
  io::StreamedZoneFields s;
  s.names = {"d_nodes_again", "a_cells", "b_nodes"};  // any order: the writer sorts
  s.get = [&](const std::string& name, std::size_t z) {
    asked.emplace_back(name, z);
    if (name == "a_cells") return mesh::gather_zone_cells(part, zones, ptrs, comm, int(z));
    return mesh::gather_zone_nodes(part, zones, comm, int(z));
  };
  whole.zone_fields["d_nodes_again"] = nodes;
  const std::string dir =
      std::string(FLAPWING_BINARY_DIR) + "/test_ckpt_streamed_np" + std::to_string(comm.size());
  if (comm.is_root()) {
    std::filesystem::create_directories(dir);
    io::write_checkpoint(dir + "/whole.h5", whole);
    io::write_checkpoint(dir + "/streamed.h5", streamed_part, s);
  } else {
    for (std::size_t z = 0; z < zones.blocks.size(); ++z)
      for (const char* name : {"a_cells", "b_nodes", "d_nodes_again"}) s.get(name, z);
  }
  comm.barrier();
  std::vector<std::pair<std::string, std::size_t>> want;
  for (std::size_t z = 0; z < zones.blocks.size(); ++z)
    for (const char* name : {"a_cells", "b_nodes", "d_nodes_again"}) want.emplace_back(name, z);
  REQUIRE(zones.blocks.size() > 1);
  CHECK(asked == want);
  if (comm.is_root()) {
    const auto a = io::read_checkpoint(dir + "/whole.h5");
    const auto b = io::read_checkpoint(dir + "/streamed.h5");
    CHECK(a.zone_fields == b.zone_fields);
    CHECK(b.zone_fields.at("a_cells") == cells);
    CHECK(b.zone_fields.at("b_nodes") == nodes);
    std::filesystem::remove_all(dir);
  }
}

#pragma once
// Multiblock topology and geometry: blocks, boundary patches and 1-to-1 interfaces.
#include <string>
#include <vector>

#include "mesh/index.hpp"
#include "mesh/transform.hpp"

namespace flapwing::mesh {

// Physical boundary condition kinds. Each is realised by the flow solver as a ghost state.
enum class BcKind { Wall, Farfield, Symmetry, Outlet, Inlet };
const char* bc_name(BcKind k);

// A boundary condition on (part of) one block face.
struct Patch {
  std::string name;    // the BC_t node name
  std::string family;  // family name; every patch is written through a family
  BcKind kind = BcKind::Wall;
  Face face = Face::IMin;
  NodeRange range;  // node range on the face
  int zone_patch = -1;  // for pieces of a split zone: index of the zone patch this came from
};

// A 1-to-1 abutting interface seen from the receiving block: the ghost cells of the block next
// to `range` are filled from the interior cells of `donor` next to `donor_range`.
// `range` is sorted (lo <= hi); donor_range.lo is the donor node that coincides with range.lo
// and donor_range.hi the one that coincides with range.hi (so donor_range may be unsorted, as
// CGNS PointRangeDonor). The CGNS Transform maps node indices of this block to donor indices.
struct Interface {
  std::string name;
  int donor = -1;  // donor block id (index into MultiBlock::blocks)
  Face face = Face::IMin;
  NodeRange range;
  Face donor_face = Face::IMin;
  NodeRange donor_range;
  Transform transform;

  IndexMap index_map() const { return {transform, range.lo, donor_range.lo}; }
};

// Sorts an interface's range as CGNS files may give it (begin > end in some direction) and
// recomputes the donor range so that donor_range.lo/hi stay the images of range.lo/hi.
void normalize_interface(Interface& itf);

// The face a node range lies on, for a block of `cells`: the one direction where lo == hi and
// that lies on 0 or on cells[d]. Returns false when the range is not on exactly one face.
bool face_of_range(const NodeRange& r, const Ijk& cells, Face& face);

NodeRange sorted(const NodeRange& r);

// One structured block: ni x nj x nk cells, node coordinates (ni+1)(nj+1)(nk+1), i fastest,
// xyz interleaved per node.
struct Block {
  int id = -1;         // index in MultiBlock::blocks
  std::string name;    // zone name (pieces of a split zone get "name.p<k>")
  Ijk cells{0, 0, 0};  // ni, nj, nk
  std::vector<double> xyz;  // empty on ranks that do not own the block
  std::vector<Patch> patches;
  std::vector<Interface> interfaces;
  // Provenance: the zone of the input file this block comes from and its cell offset there.
  int zone = -1;
  Ijk zone_offset{0, 0, 0};

  Ijk nodes() const { return {cells[0] + 1, cells[1] + 1, cells[2] + 1}; }
  long num_cells() const { return long(cells[0]) * cells[1] * cells[2]; }
  long num_nodes() const { return long(cells[0] + 1) * (cells[1] + 1) * (cells[2] + 1); }
  long node_index(int i, int j, int k) const {
    return (long(k) * (cells[1] + 1) + j) * (cells[0] + 1) + i;
  }
  const double* node(int i, int j, int k) const { return &xyz[3 * node_index(i, j, k)]; }
  double* node(int i, int j, int k) { return &xyz[3 * node_index(i, j, k)]; }
  bool has_coordinates() const { return !xyz.empty(); }
};

// All blocks of a case. The topology (sizes, patches, interfaces) is known on every rank; the
// coordinates only where a block is owned.
struct MultiBlock {
  std::vector<Block> blocks;
  long num_cells() const {
    long n = 0;
    for (const auto& b : blocks) n += b.num_cells();
    return n;
  }
};

// Checks that every face cell of every block is covered exactly once by a patch or an
// interface, that interface ranges and donor ranges have matching sizes under their transform,
// and that each interface has its reverse. Throws InputError naming `source` (the file), the
// zone, face and range at fault.
void validate_topology(const MultiBlock& mb, const std::string& source);

// Adds the reverse of every interface that lacks one (files may list a connection only once).
void complete_interfaces(MultiBlock& mb);

}  // namespace flapwing::mesh

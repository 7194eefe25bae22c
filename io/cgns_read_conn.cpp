// Connectivity of a zone: GridConnectivity1to1 nodes become interfaces; general
// GridConnectivity_t nodes (overset, non-matching abutting) are rejected.
#include <string>

#include "io/cgns_ranges.hpp"
#include "io/cgns_read_parts.hpp"

namespace flapwing::io::detail {

namespace {

std::string transform_text(const std::array<int, 3>& t) {
  return "[" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) +
         "]";
}

int donor_index(const BaseRef& base, const std::vector<mesh::Block>& blocks,
                const std::string& donor, const std::string& node) {
  // Donor names may be qualified as "Base/Zone".
  const std::string zone = donor.substr(donor.find_last_of('/') + 1);
  for (const auto& b : blocks) {
    if (b.name == zone) return b.id;
  }
  base.file.fail(node, "donor zone " + donor + " does not exist in " + base.path);
}

mesh::Face face_or_fail(const BaseRef& base, const mesh::NodeRange& r, const mesh::Block& b,
                        const std::string& what, const std::string& node) {
  const auto face = face_of(r, b.nodes());
  if (!face) {
    base.file.fail(node, what + " " + mesh::to_string(r) + " does not lie on a face of " + b.name);
  }
  return *face;
}

// Builds the interface from the CGNS ranges after checking that they match under the transform.
mesh::Interface make_interface(const BaseRef& base, const CgnsRange& range, const CgnsRange& donor,
                               const std::array<int, 3>& t, const mesh::Block& block,
                               const mesh::Block& donor_block, const std::string& node) {
  if (!valid_transform(t)) base.file.fail(node, "Transform " + transform_text(t) + " is invalid");
  mesh::Interface c;
  c.donor = donor_block.id;
  c.transform.t = t;
  c.range = normalized(range);
  c.face = face_or_fail(base, c.range, block, "PointRange", node);
  const mesh::Ijk end{int(range[3]) - 1, int(range[4]) - 1, int(range[5]) - 1};
  const mesh::Ijk donor_end{int(donor[3]) - 1, int(donor[4]) - 1, int(donor[5]) - 1};
  if (donor_node(end, range, donor, t) != donor_end) {
    base.file.fail(node, "PointRange " + mesh::to_string(c.range) + " and PointRangeDonor " +
                             mesh::to_string(normalized(donor)) +
                             " differ in size under Transform " + transform_text(t));
  }
  c.donor_range.lo = donor_node(c.range.lo, range, donor, t);
  c.donor_range.hi = donor_node(c.range.hi, range, donor, t);
  c.donor_face = face_or_fail(base, normalized(donor), donor_block, "PointRangeDonor", node);
  return c;
}

void reject_general_connectivity(const BaseRef& base, int Z, const mesh::Block& block) {
  const CgnsFile& f = base.file;
  int nconns = 0;
  const std::string parent = base.zone_path(block) + "/ZoneGridConnectivity";
  f.check(cg_nconns(f.fn(), base.B, Z, &nconns), parent, "cannot count GridConnectivity_t nodes");
  if (nconns == 0) return;
  char name[33] = {0}, donor[66] = {0};
  CGNS_ENUMT(GridLocation_t) location;
  CGNS_ENUMT(GridConnectivityType_t) type;
  CGNS_ENUMT(PointSetType_t) ptset, donor_ptset;
  CGNS_ENUMT(ZoneType_t) donor_type;
  CGNS_ENUMT(DataType_t) donor_data;
  cgsize_t npnts = 0, ndonor = 0;
  f.check(cg_conn_info(f.fn(), base.B, Z, 1, name, &location, &type, &ptset, &npnts, donor,
                       &donor_type, &donor_ptset, &donor_data, &ndonor),
          parent, "cannot read GridConnectivity_t number 1");
  const std::string node = parent + "/" + cgns_name(name);
  if (type == CGNS_ENUMV(Overset)) f.fail(node, "overset connectivity is not supported");
  if (type == CGNS_ENUMV(Abutting)) {
    f.fail(node,
           "non-matching (Abutting) connectivity is not supported; flapwing needs "
           "point-matching 1-to-1 interfaces");
  }
  f.fail(node, "GridConnectivity_t of type " + std::string(GridConnectivityTypeName[type]) +
                   " is not supported; write 1-to-1 interfaces as GridConnectivity1to1_t");
}

}  // namespace

void read_interfaces(const BaseRef& base, int Z, const std::vector<mesh::Block>& blocks,
                     mesh::Block& block) {
  reject_general_connectivity(base, Z, block);
  const CgnsFile& f = base.file;
  int n = 0;
  const std::string parent = base.zone_path(block) + "/ZoneGridConnectivity";
  f.check(cg_n1to1(f.fn(), base.B, Z, &n), parent, "cannot count GridConnectivity1to1_t nodes");
  for (int I = 1; I <= n; ++I) {
    char name[33] = {0}, donor[66] = {0};
    CgnsRange range{}, donor_range{};
    std::array<int, 3> t{0, 0, 0};
    f.check(
        cg_1to1_read(f.fn(), base.B, Z, I, name, donor, range.data(), donor_range.data(), t.data()),
        parent, "cannot read GridConnectivity1to1_t number " + std::to_string(I));
    const std::string node = parent + "/" + cgns_name(name);
    const int d = donor_index(base, blocks, std::string(donor), node);
    mesh::Interface c = make_interface(base, range, donor_range, t, block, blocks[d], node);
    c.name = cgns_name(name);
    block.interfaces.push_back(c);
  }
}

}  // namespace flapwing::io::detail

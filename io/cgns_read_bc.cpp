// Boundary conditions of a zone: ZoneBC/BC_t nodes, their families and point ranges.
#include <string>

#include "io/cgns_bc.hpp"
#include "io/cgns_ranges.hpp"
#include "io/cgns_read_parts.hpp"

namespace flapwing::io::detail {

FamilyTypes read_families(const BaseRef& base) {
  const CgnsFile& f = base.file;
  int nfam = 0;
  f.check(cg_nfamilies(f.fn(), base.B, &nfam), base.path, "cannot count Family_t nodes");
  FamilyTypes families;
  for (int F = 1; F <= nfam; ++F) {
    char name[33] = {0};
    int nboco = 0, ngeo = 0;
    f.check(cg_family_read(f.fn(), base.B, F, name, &nboco, &ngeo), base.path,
            "cannot read Family_t number " + std::to_string(F));
    std::optional<CGNS_ENUMT(BCType_t)> type;
    if (nboco > 0) {
      char bcname[33] = {0};
      CGNS_ENUMT(BCType_t) t = CGNS_ENUMV(BCTypeNull);
      f.check(cg_fambc_read(f.fn(), base.B, F, 1, bcname, &t), base.path + "/" + cgns_name(name),
              "cannot read FamilyBC_t");
      type = t;
    }
    families[cgns_name(name)] = type;
  }
  return families;
}

namespace {

// FamilyName_t child of BC_t number BC, if any.
std::optional<std::string> family_name(const BaseRef& base, int Z, int BC,
                                       const std::string& node) {
  const CgnsFile& f = base.file;
  base.file.check(cg_goto(f.fn(), base.B, "Zone_t", Z, "ZoneBC_t", 1, "BC_t", BC, "end"), node,
                  "cannot open the BC node");
  // Family names may be family-tree paths ("/Base/Wing"): room for the deepest path.
  char name[CG_MAX_GOTO_DEPTH * 33 + 1] = {0};
  const int ier = cg_famname_read(name);
  if (ier == CG_NODE_NOT_FOUND) return std::nullopt;
  f.check(ier, node, "cannot read FamilyName");
  return std::string(name);
}

mesh::BcKind kind_of(const BaseRef& base, CGNS_ENUMT(BCType_t) type, const std::string& node) {
  const auto kind = bc_kind_of(type);
  if (!kind) {
    base.file.fail(node, "BCType " + bc_type_name(type) +
                             " is not supported (supported: walls, symmetry, farfield, inflow "
                             "and outflow types)");
  }
  return *kind;
}

// Sets patch.family and patch.kind from the BC type and FamilyName of the node.
void resolve_kind(const BaseRef& base, int Z, int BC, CGNS_ENUMT(BCType_t) type,
                  const FamilyTypes& families, const std::string& node, mesh::Patch& patch) {
  const std::optional<std::string> family = family_name(base, Z, BC, node);
  patch.family = family.value_or("");
  // A family-tree path names a family of this base as "/<base>/<family>".
  const std::string top = base.path + "/";
  if (patch.family.compare(0, top.size(), top) == 0) patch.family.erase(0, top.size());
  if (type != CGNS_ENUMV(FamilySpecified)) {
    patch.kind = kind_of(base, type, node);
    return;
  }
  if (!family) base.file.fail(node, "BCType FamilySpecified but no FamilyName");
  const auto it = families.find(patch.family);
  if (it == families.end()) {
    base.file.fail(node, "FamilyName " + *family + " names no Family_t of " + base.path);
  }
  const std::string family_node = base.path + "/" + patch.family;
  if (!it->second)
    base.file.fail(family_node, "Family_t has no FamilyBC_t (needed by " + node + ")");
  patch.kind = kind_of(base, *it->second, family_node + "/FamilyBC");
}

mesh::NodeRange node_range(const BaseRef& base, int Z, int BC, const mesh::Block& block,
                           const std::string& node) {
  const CgnsFile& f = base.file;
  CgnsRange r{};
  f.check(cg_boco_read(f.fn(), base.B, Z, BC, r.data(), nullptr), node, "cannot read PointRange");
  CGNS_ENUMT(GridLocation_t) location = CGNS_ENUMV(Vertex);
  f.check(cg_boco_gridlocation_read(f.fn(), base.B, Z, BC, &location), node,
          "cannot read GridLocation");
  if (location == CGNS_ENUMV(Vertex)) return normalized(r);
  if (location == CGNS_ENUMV(FaceCenter) || location == CGNS_ENUMV(IFaceCenter) ||
      location == CGNS_ENUMV(JFaceCenter) || location == CGNS_ENUMV(KFaceCenter)) {
    if (const auto nodes = face_centres_to_nodes(r, location, block.nodes())) return *nodes;
    f.fail(node, "PointRange " + mesh::to_string(normalized(r)) + " is no face range");
  }
  f.fail(node, std::string("GridLocation ") + GridLocationName[location] +
                   " is not supported (use Vertex or FaceCenter)");
}

mesh::Patch read_patch(const BaseRef& base, int Z, int BC, const FamilyTypes& families,
                       const mesh::Block& block) {
  const CgnsFile& f = base.file;
  char name[33] = {0};
  CGNS_ENUMT(BCType_t) type;
  CGNS_ENUMT(PointSetType_t) ptset;
  cgsize_t npnts = 0, normal_size = 0;
  int normal_index[3] = {0, 0, 0}, ndataset = 0;
  CGNS_ENUMT(DataType_t) normal_type;
  f.check(cg_boco_info(f.fn(), base.B, Z, BC, name, &type, &ptset, &npnts, normal_index,
                       &normal_size, &normal_type, &ndataset),
          base.zone_path(block) + "/ZoneBC", "cannot read BC_t number " + std::to_string(BC));
  mesh::Patch patch;
  patch.name = cgns_name(name);
  const std::string node = base.zone_path(block) + "/ZoneBC/" + patch.name;
  if (ptset != CGNS_ENUMV(PointRange) || npnts != 2) {
    f.fail(node, std::string("point set ") + PointSetTypeName[ptset] +
                     " is not supported (structured BCs need a PointRange)");
  }
  resolve_kind(base, Z, BC, type, families, node, patch);
  patch.range = node_range(base, Z, BC, block, node);
  const auto face = face_of(patch.range, block.nodes());
  if (!face) {
    f.fail(node, "PointRange " + mesh::to_string(patch.range) + " does not lie on a face of " +
                     block.name);
  }
  patch.face = *face;
  return patch;
}

}  // namespace

void read_patches(const BaseRef& base, int Z, const FamilyTypes& families, mesh::Block& block) {
  int nbocos = 0;
  base.file.check(cg_nbocos(base.file.fn(), base.B, Z, &nbocos), base.zone_path(block),
                  "cannot count BC_t nodes");
  for (int BC = 1; BC <= nbocos; ++BC) {
    block.patches.push_back(read_patch(base, Z, BC, families, block));
  }
}

}  // namespace flapwing::io::detail

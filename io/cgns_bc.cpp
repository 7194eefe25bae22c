#include "io/cgns_bc.hpp"

namespace flapwing::io::detail {

using mesh::BcKind;

std::optional<BcKind> bc_kind_of(CGNS_ENUMT(BCType_t) type) {
  switch (type) {
    case CGNS_ENUMV(BCWall):
    case CGNS_ENUMV(BCWallViscous):
    case CGNS_ENUMV(BCWallViscousHeatFlux):
    case CGNS_ENUMV(BCWallViscousIsothermal):
      return BcKind::Wall;
    case CGNS_ENUMV(BCWallInviscid):
    case CGNS_ENUMV(BCSymmetryPlane):
      return BcKind::Symmetry;
    case CGNS_ENUMV(BCFarfield):
    case CGNS_ENUMV(BCInflow):
    case CGNS_ENUMV(BCOutflow):
      return BcKind::Farfield;
    case CGNS_ENUMV(BCOutflowSubsonic):
    case CGNS_ENUMV(BCTunnelOutflow):
      return BcKind::Outlet;
    case CGNS_ENUMV(BCInflowSubsonic):
    case CGNS_ENUMV(BCTunnelInflow):
      return BcKind::Inlet;
    default:
      return std::nullopt;
  }
}

CGNS_ENUMT(BCType_t) bc_type_of(BcKind kind) {
  switch (kind) {
    case BcKind::Wall:
      return CGNS_ENUMV(BCWallViscous);
    case BcKind::Symmetry:
      return CGNS_ENUMV(BCSymmetryPlane);
    case BcKind::Farfield:
      return CGNS_ENUMV(BCFarfield);
    case BcKind::Outlet:
      return CGNS_ENUMV(BCOutflowSubsonic);
    case BcKind::Inlet:
      return CGNS_ENUMV(BCInflowSubsonic);
  }
  return CGNS_ENUMV(BCTypeNull);
}

std::string bc_type_name(CGNS_ENUMT(BCType_t) type) {
  const int t = static_cast<int>(type);
  if (t < 0 || t >= NofValidBCTypes) return "BCType(" + std::to_string(t) + ")";
  return BCTypeName[t];
}

std::string default_family(BcKind kind) {
  std::string name = mesh::bc_name(kind);  // "wall" -> "Wall"
  name[0] = char(name[0] - 'a' + 'A');
  return name;
}

}  // namespace flapwing::io::detail

#pragma once
// Private: mapping between CGNS BCType_t values and flapwing boundary-condition kinds.
#include <cgnslib.h>

#include <optional>
#include <string>

#include "mesh/block.hpp"

namespace flapwing::io::detail {

// The kind a CGNS BC type stands for; nullopt for types flapwing does not support.
std::optional<mesh::BcKind> bc_kind_of(CGNS_ENUMT(BCType_t) type);
// The BC type written into FamilyBC_t for a kind.
CGNS_ENUMT(BCType_t) bc_type_of(mesh::BcKind kind);
std::string bc_type_name(CGNS_ENUMT(BCType_t) type);
// Family name used for patches that have none: one family per kind.
std::string default_family(mesh::BcKind kind);

}  // namespace flapwing::io::detail

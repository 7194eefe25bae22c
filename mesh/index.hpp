#pragma once
// Structured index conventions used across flapwing.
//  - Cells of a block are (i, j, k), 0-based, i in [0, ni). Ghost cells extend this by kGhost
//    layers on each side: i in [-kGhost, ni + kGhost).
//  - Nodes are 0-based, i in [0, ni]. Node (i, j, k) is the low corner of cell (i, j, k).
//  - Ranges on block faces (patches, 1-to-1 interfaces) are node ranges, inclusive at both ends,
//    exactly CGNS PointRange minus one.
#include <array>
#include <string>

namespace flapwing::mesh {

inline constexpr int kGhost = 2;  // ghost layers: enough for MUSCL (2 cells each side)

using Ijk = std::array<int, 3>;

// The six faces of a block, in CGNS order.
enum class Face : int { IMin = 0, IMax = 1, JMin = 2, JMax = 3, KMin = 4, KMax = 5 };

inline constexpr int face_dir(Face f) { return static_cast<int>(f) / 2; }
inline constexpr bool face_is_max(Face f) { return static_cast<int>(f) % 2 == 1; }
inline constexpr Face make_face(int dir, bool is_max) {
  return static_cast<Face>(2 * dir + (is_max ? 1 : 0));
}
const char* face_name(Face f);  // "imin", ..., "kmax"

// Inclusive node range [lo, hi] on a block (one direction collapsed for face ranges).
struct NodeRange {
  Ijk lo{0, 0, 0};
  Ijk hi{0, 0, 0};
  bool operator==(const NodeRange&) const = default;
};

std::string to_string(const NodeRange& r);  // "[1:5, 1:1, 2:9]" in 1-based CGNS numbering

}  // namespace flapwing::mesh

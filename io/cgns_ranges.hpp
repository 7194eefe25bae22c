#pragma once
// Private: conversions between CGNS point ranges (1-based, begin/end) and flapwing node ranges
// (0-based, inclusive), and the block face a range lies on.
#include <cgnslib.h>

#include <array>
#include <optional>

#include "mesh/block.hpp"

namespace flapwing::io::detail {

using CgnsRange = std::array<cgsize_t, 6>;  // begin i j k, end i j k (1-based)

// 0-based node range with lo <= hi in every direction.
mesh::NodeRange normalized(const CgnsRange& r);
CgnsRange to_cgns(const mesh::NodeRange& r);

// The face a node range lies on: exactly one direction collapsed onto the first or last node
// and the other two spanning at least one cell. nullopt if the range is no face range.
std::optional<mesh::Face> face_of(const mesh::NodeRange& r, const mesh::Ijk& nodes);

// Converts a face-centred BC range (FaceCenter, IFaceCenter, ...) to its node range.
// nullopt if the range cannot be a face-centred range of a block face.
std::optional<mesh::NodeRange> face_centres_to_nodes(const CgnsRange& r,
                                                     CGNS_ENUMT(GridLocation_t) location,
                                                     const mesh::Ijk& nodes);

// Node of the donor that coincides with node `n` of the receiving block (CGNS 1-to-1 rule).
mesh::Ijk donor_node(const mesh::Ijk& n, const CgnsRange& range, const CgnsRange& donor,
                     const std::array<int, 3>& transform);
// True if the transform is a signed permutation of 1, 2, 3.
bool valid_transform(const std::array<int, 3>& t);

// PointRangeDonor for writing: the donor range ordered so that its begin is the donor node of
// range.lo (whatever order the donor range is stored in).
CgnsRange donor_range_for_writing(const mesh::Interface& c);

}  // namespace flapwing::io::detail

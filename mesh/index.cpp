#include "mesh/index.hpp"

#include <sstream>

namespace flapwing::mesh {

const char* face_name(Face f) {
  static const char* names[] = {"imin", "imax", "jmin", "jmax", "kmin", "kmax"};
  return names[static_cast<int>(f)];
}

std::string to_string(const NodeRange& r) {
  std::ostringstream s;
  s << "[" << r.lo[0] + 1 << ":" << r.hi[0] + 1 << ", " << r.lo[1] + 1 << ":" << r.hi[1] + 1
    << ", " << r.lo[2] + 1 << ":" << r.hi[2] + 1 << "]";
  return s.str();
}

}  // namespace flapwing::mesh

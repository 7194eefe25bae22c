#pragma once
// Symmetry plane / inviscid slip wall as a ghost state: the relative normal velocity is mirrored,
//   u_g = u_i - 2 (u_i . n - vgn/|S|) n,  p_g = p_i,  T_g = T_i,
// so the face (Roe-average) relative normal velocity vanishes and the Roe mass flux is zero.
// S: face area vector (either orientation), vgn = x_t . S the grid volume flux of the face.
#include "solver/types.hpp"

namespace flapwing::solver {

inline Vec5 ghost_symmetry(const Vec5& qi, const Vec3& S, double vgn) {
  const double area = S.norm();
  const Vec3 n = S / area;
  const double u_rel = velocity(qi).dot(n) - vgn / area;
  return primitive(qi[kP], velocity(qi) - 2.0 * u_rel * n, qi[kT]);
}

}  // namespace flapwing::solver

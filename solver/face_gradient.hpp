#pragma once
// Face gradient for the viscous flux from two cell gradients (the "averaged gradient with
// directional correction", Weiss, Maruszewski & Smith, AIAA J. 37(1), 1999; Blazek, CFD
// Principles and Applications, sec. 5.4.3):
//   grad_f = avg - (avg . t - (phi_R - phi_L)/|dr|) t,   avg = (grad_L + grad_R)/2, t = dr/|dr|,
// dr = x_R - x_L the vector between the cell centres. The correction replaces the component
// along t by the compact two-point difference, which suppresses odd-even decoupling; a linear
// field is reproduced exactly.
#include "solver/viscous_flux.hpp"

namespace flapwing::solver {

inline PrimitiveGradient corrected_face_gradient(const PrimitiveGradient& grad_l,
                                                 const PrimitiveGradient& grad_r, const Vec5& q_l,
                                                 const Vec5& q_r, const Vec3& dr) {
  const double len = dr.norm();
  const Vec3 t = dr / len;
  PrimitiveGradient g;
  for (int k = 0; k < 4; ++k) {
    const Vec3 avg = 0.5 * (grad_l[k] + grad_r[k]);
    const double diff = (q_r[kU + k] - q_l[kU + k]) / len;  // components u, v, w, T
    g[k] = avg - (avg.dot(t) - diff) * t;
  }
  return g;
}

}  // namespace flapwing::solver

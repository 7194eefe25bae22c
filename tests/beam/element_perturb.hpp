#pragma once
// Test helper: one DOF of a beam element perturbed by h, as the solver increments it
// (translations and warping additively, rotations as R <- exp(h e) R, spatial increments).
#include "beam/corotational_beam.hpp"

namespace flapwing::beam::test {

inline ElementConfig perturb(ElementConfig c, int k, double h) {
  const int node = k / 7, d = k % 7;
  Vec3& x = node == 0 ? c.x1 : c.x2;
  Mat3& R = node == 0 ? c.R1 : c.R2;
  double& a = node == 0 ? c.a1 : c.a2;
  if (d < 3) {
    x[d] += h;
  } else if (d < 6) {
    Vec3 e = Vec3::Zero();
    e[d - 3] = h;
    R = exp_so3(e) * R;
  } else {
    a += h;
  }
  return c;
}

}  // namespace flapwing::beam::test

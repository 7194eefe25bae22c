#pragma once
// Element-level vectors and the current configuration of a two-node beam element (7 DOF per
// node, order {u1, w1, alpha1, u2, w2, alpha2}; w_i spatial rotation increments).
#include <Eigen/Dense>

namespace flapwing::beam {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec14 = Eigen::Matrix<double, 14, 1>;
using Mat14 = Eigen::Matrix<double, 14, 14>;

// Current configuration of the two nodes of an element.
struct ElementConfig {
  Vec3 x1, x2;      // nodal centroid positions
  Mat3 R1, R2;      // nodal rotations from the initial configuration, R_G^i
  double a1 = 0.0;  // warping amplitudes
  double a2 = 0.0;
};

}  // namespace flapwing::beam

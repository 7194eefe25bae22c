#pragma once
// Finite rotations (paper section 3.1, eqs. 2-6): rotation vector <-> rotation matrix and the
// operator T_s relating spatial angular variations to variations of the rotation vector.
#include <Eigen/Dense>

namespace flapwing::beam {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Skew-symmetric matrix of v: skew(v) w = v x w (the tilde of eq. 3).
Mat3 skew(const Vec3& v);
// Rodrigues' formula, eq. (3).
Mat3 exp_so3(const Vec3& theta);
// Inverse of eq. (3): rotation vector of R with |theta| <= pi (via the unit quaternion, robust
// near 0 and near pi).
Vec3 log_so3(const Mat3& R);
// T_s(theta) of eq. (6): delta_phi = T_s delta_theta, with delta_phi the spatial spin.
Mat3 ts(const Vec3& theta);
// T_s^{-1}(theta) = I - skew/2 + eta skew^2 (Battini & Pacoste 2002, eq. 15).
Mat3 ts_inv(const Vec3& theta);
// d/dtheta [T_s^{-T}(theta) v] (Battini & Pacoste 2002, eq. 48): used in the K_h term.
Mat3 d_ts_inv_transpose(const Vec3& theta, const Vec3& v);
// Re-orthonormalises R (polar projection through the quaternion) against round-off drift.
Mat3 orthonormalize(const Mat3& R);

}  // namespace flapwing::beam

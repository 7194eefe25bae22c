#include "beam/rotation.hpp"

#include <cmath>

namespace flapwing::beam {

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

Mat3 exp_so3(const Vec3& theta) {
  const double t2 = theta.squaredNorm();
  const double t = std::sqrt(t2);
  double a, b;  // sin(t)/t and (1 - cos t)/t^2
  if (t < 1e-4) {
    a = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
    b = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
  } else {
    a = std::sin(t) / t;
    b = (1.0 - std::cos(t)) / t2;
  }
  const Mat3 S = skew(theta);
  return Mat3::Identity() + a * S + b * S * S;
}

Vec3 log_so3(const Mat3& R) {
  const Eigen::Quaterniond q(R);  // Shepperd-type extraction, robust for all angles
  double w = q.w();
  Vec3 v(q.x(), q.y(), q.z());
  if (w < 0.0) {
    w = -w;
    v = -v;
  }
  const double s = v.norm();
  // theta = 2 atan2(s, w) v / s, with the ratio expanded near s = 0.
  double f;
  if (s < 1e-6 * w) {
    const double r = s / w;
    f = 2.0 / w * (1.0 - r * r / 3.0);
  } else {
    f = 2.0 * std::atan2(s, w) / s;
  }
  return f * v;
}

Mat3 ts(const Vec3& theta) {
  const double t2 = theta.squaredNorm();
  const double t = std::sqrt(t2);
  double a, b;  // (1 - cos t)/t^2 and (t - sin t)/t^3
  if (t < 1e-4) {
    a = 0.5 - t2 / 24.0;
    b = 1.0 / 6.0 - t2 / 120.0;
  } else {
    a = (1.0 - std::cos(t)) / t2;
    b = (t - std::sin(t)) / (t2 * t);
  }
  const Mat3 S = skew(theta);
  return Mat3::Identity() + a * S + b * S * S;
}

namespace {
// eta = (1 - (t/2) cot(t/2)) / t^2 and mu = (t (t + sin t) - 8 sin^2(t/2)) / (4 t^4 sin^2(t/2)).
void ts_inv_coefficients(double t, double& eta, double& mu) {
  const double t2 = t * t;
  if (t < 2e-2) {
    eta = 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0;
    mu = 1.0 / 360.0 + t2 / 7560.0;
  } else {
    const double h = 0.5 * t;
    const double sh = std::sin(h);
    eta = (sh - h * std::cos(h)) / (t2 * sh);
    mu = (t * (t + std::sin(t)) - 8.0 * sh * sh) / (4.0 * t2 * t2 * sh * sh);
  }
}
}  // namespace

Mat3 ts_inv(const Vec3& theta) {
  double eta, mu;
  ts_inv_coefficients(theta.norm(), eta, mu);
  const Mat3 S = skew(theta);
  return Mat3::Identity() - 0.5 * S + eta * S * S;
}

Mat3 d_ts_inv_transpose(const Vec3& theta, const Vec3& v) {
  double eta, mu;
  ts_inv_coefficients(theta.norm(), eta, mu);
  const Mat3 S = skew(theta);
  const Mat3 M2 =
      theta * v.transpose() - 2.0 * v * theta.transpose() + theta.dot(v) * Mat3::Identity();
  const Mat3 M3 = S * S * v * theta.transpose();
  return eta * M2 + mu * M3 - 0.5 * skew(v);
}

Mat3 orthonormalize(const Mat3& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  return q.toRotationMatrix();
}

}  // namespace flapwing::beam

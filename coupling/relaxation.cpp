#include "coupling/relaxation.hpp"

#include <algorithm>
#include <cmath>

#include "coupling/flat_state.hpp"
#include "mesh/error.hpp"

namespace flapwing::coupling {

// ---- constant ------------------------------------------------------------------------------

Eigen::VectorXd ConstantRelaxation::update(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) {
  check_size(x, xt);
  last_ = omega_;
  return x + omega_ * (xt - x);
}

// ---- Aitken --------------------------------------------------------------------------------

Eigen::VectorXd Aitken::update(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) {
  check_size(x, xt);
  const Eigen::VectorXd r = xt - x;
  double& omega = last_;
  if (r_prev_.size() == 0) {
    // First sub-iteration of a step: the options' omega in the first step, then the last
    // omega of the previous step limited in magnitude to it.
    omega =
        std::isnan(omega) ? initial_ : std::copysign(std::min(initial_, std::abs(omega)), omega);
  } else {
    // omega_k = -omega_{k-1} r_{k-1}^T (r_k - r_{k-1}) / |r_k - r_{k-1}|^2
    const Eigen::VectorXd dr = r - r_prev_;
    if (dr.squaredNorm() > 0.0) omega = -omega * r_prev_.dot(dr) / dr.squaredNorm();
  }
  omega = std::clamp(omega, -max_, max_);  // |omega_k| <= max_relaxation
  r_prev_ = r;
  return x + omega * r;
}

void Aitken::end_step() {
  r_prev_.resize(0);
}

void Aitken::save_state(detail::FlatWriter& w) const {
  w.put_vector(r_prev_);
}

void Aitken::restore_state(detail::FlatReader& r) {
  r_prev_ = r.get_vector();
}

}  // namespace flapwing::coupling

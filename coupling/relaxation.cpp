#include "coupling/relaxation.hpp"

#include <algorithm>
#include <cmath>

#include "coupling/flat_state.hpp"
#include "mesh/error.hpp"

namespace flapwing::coupling {

namespace {
constexpr double kConstantTag = 1.0;
constexpr double kAitkenTag = 2.0;

void check_size(long& size, const Eigen::VectorXd& x, const Eigen::VectorXd& xt) {
  FLAPWING_ASSERT(x.size() == xt.size());
  if (size < 0) size = x.size();
  FLAPWING_ASSERT(x.size() == size);
}
}  // namespace

// ---- constant ------------------------------------------------------------------------------

Eigen::VectorXd ConstantRelaxation::update(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) {
  check_size(size_, x, xt);
  last_ = omega_;
  return x + omega_ * (xt - x);
}

std::vector<double> ConstantRelaxation::save() const {
  detail::FlatWriter w;
  w.put(kConstantTag);
  w.put(static_cast<double>(size_ + 1));  // 0: no update yet
  w.put(last_);
  return w.take();
}

void ConstantRelaxation::restore(const std::vector<double>& data) {
  detail::FlatReader r(data, kConstantTag, name());
  size_ = r.get_count() - 1;
  last_ = r.get();
  r.finish();
}

// ---- Aitken --------------------------------------------------------------------------------

Eigen::VectorXd Aitken::update(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) {
  check_size(size_, x, xt);
  const Eigen::VectorXd r = xt - x;
  if (r_prev_.size() == 0) {
    // First sub-iteration of a step: the options' omega in the first step, then the last
    // omega of the previous step limited in magnitude to it.
    omega_ =
        std::isnan(omega_) ? initial_ : std::copysign(std::min(initial_, std::abs(omega_)), omega_);
  } else {
    // omega_k = -omega_{k-1} r_{k-1}^T (r_k - r_{k-1}) / |r_k - r_{k-1}|^2
    const Eigen::VectorXd dr = r - r_prev_;
    if (dr.squaredNorm() > 0.0) omega_ = -omega_ * r_prev_.dot(dr) / dr.squaredNorm();
  }
  omega_ = std::clamp(omega_, -max_, max_);  // |omega_k| <= max_relaxation
  r_prev_ = r;
  return x + omega_ * r;
}

void Aitken::end_step() {
  r_prev_.resize(0);
}

std::vector<double> Aitken::save() const {
  detail::FlatWriter w;
  w.put(kAitkenTag);
  w.put(static_cast<double>(size_ + 1));
  w.put(omega_);
  w.put_vector(r_prev_);
  return w.take();
}

void Aitken::restore(const std::vector<double>& data) {
  detail::FlatReader r(data, kAitkenTag, name());
  size_ = r.get_count() - 1;
  omega_ = r.get();
  r_prev_ = r.get_vector();
  r.finish();
}

}  // namespace flapwing::coupling

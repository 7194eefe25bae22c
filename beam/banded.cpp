#include "beam/banded.hpp"

#include <algorithm>
#include <cmath>

#include "mesh/error.hpp"

namespace flapwing::beam {

void BandMatrix::resize(int n, int kl, int ku) {
  n_ = n;
  kl_ = kl;
  ku_ = ku;
  ld_ = 2 * kl + ku + 1;  // extra kl rows hold the fill-in of the pivoting
  ab_.assign(static_cast<size_t>(ld_) * n, 0.0);
  piv_.assign(n, 0);
  factored_ = false;
}

void BandMatrix::set_zero() {
  std::fill(ab_.begin(), ab_.end(), 0.0);
  factored_ = false;
}

double& BandMatrix::operator()(int i, int j) {
  FLAPWING_ASSERT(in_band(i, j) && !factored_);
  return at(i, j);
}

double BandMatrix::operator()(int i, int j) const {
  FLAPWING_ASSERT(in_band(i, j));
  return at(i, j);
}

void BandMatrix::constrain(int k) {
  for (int j = std::max(0, k - kl_); j <= std::min(n_ - 1, k + ku_); ++j) at(k, j) = 0.0;
  for (int i = std::max(0, k - ku_); i <= std::min(n_ - 1, k + kl_); ++i) at(i, k) = 0.0;
  at(k, k) = 1.0;
}

Eigen::VectorXd BandMatrix::multiply(const Eigen::VectorXd& x) const {
  FLAPWING_ASSERT(!factored_);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n_);
  for (int j = 0; j < n_; ++j)
    for (int i = std::max(0, j - ku_); i <= std::min(n_ - 1, j + kl_); ++i) y[i] += at(i, j) * x[j];
  return y;
}

Eigen::MatrixXd BandMatrix::to_dense() const {
  FLAPWING_ASSERT(!factored_);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n_, n_);
  for (int j = 0; j < n_; ++j)
    for (int i = std::max(0, j - ku_); i <= std::min(n_ - 1, j + kl_); ++i) A(i, j) = at(i, j);
  return A;
}

bool BandMatrix::factorize() {
  // The fill-in rows above the upper band must start at zero.
  for (int j = 0; j < n_; ++j)
    for (int r = 0; r < kl_; ++r) ab_[static_cast<size_t>(j) * ld_ + r] = 0.0;
  int ju = 0;
  for (int j = 0; j < n_; ++j) {
    const int km = std::min(kl_, n_ - 1 - j);
    int jp = 0;
    double amax = std::abs(at(j, j));
    for (int i = 1; i <= km; ++i)
      if (std::abs(at(j + i, j)) > amax) {
        amax = std::abs(at(j + i, j));
        jp = i;
      }
    piv_[j] = j + jp;
    if (amax == 0.0) return false;
    ju = std::max(ju, std::min(j + ku_ + jp, n_ - 1));
    if (jp != 0)
      for (int c = j; c <= ju; ++c) std::swap(at(j, c), at(j + jp, c));
    const double inv = 1.0 / at(j, j);
    for (int i = 1; i <= km; ++i) at(j + i, j) *= inv;
    for (int c = j + 1; c <= ju; ++c) {
      const double ajc = at(j, c);
      if (ajc == 0.0) continue;
      for (int i = 1; i <= km; ++i) at(j + i, c) -= at(j + i, j) * ajc;
    }
  }
  factored_ = true;
  return true;
}

void BandMatrix::solve(Eigen::VectorXd& b) const {
  FLAPWING_ASSERT(factored_ && b.size() == n_);
  const int kv = kl_ + ku_;
  for (int j = 0; j < n_; ++j) {
    if (piv_[j] != j) std::swap(b[j], b[piv_[j]]);
    const int km = std::min(kl_, n_ - 1 - j);
    for (int i = 1; i <= km; ++i) b[j + i] -= at(j + i, j) * b[j];
  }
  for (int j = n_ - 1; j >= 0; --j) {
    b[j] /= at(j, j);
    for (int i = std::max(0, j - kv); i < j; ++i) b[i] -= at(i, j) * b[j];
  }
}

}  // namespace flapwing::beam

#pragma once
// Relaxation accelerators: x_{k+1} = x_k + omega_k r_k, r_k = x~_k - x_k.
#include <limits>

#include "coupling/accelerator.hpp"

namespace flapwing::coupling {

// Constant under-relaxation; omega = 1 is plain Gauss-Seidel (block) sub-iteration.
class ConstantRelaxation final : public Accelerator {
 public:
  explicit ConstantRelaxation(double omega) : omega_(omega) {}
  Eigen::VectorXd update(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) override;
  void end_step() override {}
  std::vector<double> save() const override;
  void restore(const std::vector<double>& data) override;
  std::string name() const override { return "constant"; }
  double last_relaxation() const override { return last_; }

 private:
  double omega_;
  long size_ = -1;  // interface size, fixed by the first update
  double last_ = std::numeric_limits<double>::quiet_NaN();
};

// Aitken's dynamic relaxation (Küttler & Wall 2008, Comput. Mech. 43:61-72):
//   omega_k = -omega_{k-1} r_{k-1}^T (r_k - r_{k-1}) / |r_k - r_{k-1}|^2
// limited to |omega_k| <= max_relaxation. For a scalar linear problem this is the secant
// method: the second update lands on the fixed point.
// First sub-iteration of a step (no r_{k-1}): the first step uses `relaxation`; later steps
// start from the previous step's last omega, limited in magnitude to `relaxation` (its sign is
// kept), as preCICE does: the last omega already knows how strong the coupling is.
// When r_k = r_{k-1} exactly (no information) the previous omega is kept.
class Aitken final : public Accelerator {
 public:
  Aitken(double relaxation, double max_relaxation) : initial_(relaxation), max_(max_relaxation) {}
  Eigen::VectorXd update(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) override;
  void end_step() override;
  std::vector<double> save() const override;
  void restore(const std::vector<double>& data) override;
  std::string name() const override { return "aitken"; }
  double last_relaxation() const override { return omega_; }

 private:
  double initial_;
  double max_;
  long size_ = -1;
  // omega of the last update (NaN before the first one); carried over to the next step.
  double omega_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd r_prev_;  // r_{k-1} of this step; empty at the start of a step
};

}  // namespace flapwing::coupling

#pragma once
// Relaxation accelerators: x_{k+1} = x_k + omega_k r_k, r_k = x~_k - x_k.
#include "coupling/accelerator.hpp"

namespace flapwing::coupling {

// Constant under-relaxation; omega = 1 is plain Gauss-Seidel (block) sub-iteration.
class ConstantRelaxation final : public Accelerator {
 public:
  explicit ConstantRelaxation(double omega) : Accelerator("constant", 1.0), omega_(omega) {}
  Eigen::VectorXd update(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) override;
  void end_step() override {}

 private:
  void save_state(detail::FlatWriter&) const override {}
  void restore_state(detail::FlatReader&) override {}
  double omega_;
};

// Aitken's dynamic relaxation (Küttler & Wall 2008, Comput. Mech. 43:61-72):
//   omega_k = -omega_{k-1} r_{k-1}^T (r_k - r_{k-1}) / |r_k - r_{k-1}|^2
// limited to |omega_k| <= max_relaxation. For a scalar linear problem this is the secant
// method: the second update lands on the fixed point.
// First sub-iteration of a step (no r_{k-1}): the first step uses `relaxation`; later steps
// start from the previous step's last omega, limited in magnitude to `relaxation` (its sign is
// kept), as preCICE does: the last omega already knows how strong the coupling is.
// When r_k = r_{k-1} exactly (no information) the previous omega is kept. The omega of the last
// update (NaN before the first one) is last_, carried over to the next step.
class Aitken final : public Accelerator {
 public:
  Aitken(double relaxation, double max_relaxation)
      : Accelerator("aitken", 2.0), initial_(relaxation), max_(max_relaxation) {}
  Eigen::VectorXd update(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) override;
  void end_step() override;

 private:
  void save_state(detail::FlatWriter& w) const override;
  void restore_state(detail::FlatReader& r) override;
  double initial_;
  double max_;
  Eigen::VectorXd r_prev_;  // r_{k-1} of this step; empty at the start of a step
};

}  // namespace flapwing::coupling

#pragma once
// IQN-ILS: interface quasi-Newton with an approximation of the inverse Jacobian from a
// least-squares model (Degroote, Bathe & Vierendeels 2009, Comput. Struct. 87:793-801).
//
// In sub-iteration k of a step, with r_k = x~_k - x_k,
//   V = [r_k - r_{k-1}, r_{k-1} - r_{k-2}, ...]         (newest first)
//   W = [x~_k - x~_{k-1}, x~_{k-1} - x~_{k-2}, ...]
//   c = argmin |V c + r_k|       (economy QR of V:  R c = -Q^T r_k)
//   x_{k+1} = x~_k + W c
// With no columns (first iteration of the first step, or reuse = 0): x_{k+1} = x_k + omega r_k.
// For a linear problem of size N the method is exact once V spans the space: at most N + 1
// updates (it is then equivalent to GMRES).
//
// Reuse: the columns of the last `reuse` accepted time steps follow the current step's columns
// in V and W (newest step first); so the first iteration of a step already takes a
// quasi-Newton step. A step counts whether or not it added columns.
//
// QR filter (Haelterman et al. 2016, Comput. Struct. 171:9-17, filter "QR2"): V is
// orthogonalised by modified Gram-Schmidt (twice, "twice is enough") column by column in the
// order above; a column whose part orthogonal to the columns kept before it is shorter than
// filter * |v_i| (|R_ii| < filter |v_i|) is (nearly) linearly dependent on newer information
// and is deleted from V and W for good. Because the order is newest first, the oldest
// information goes first.
#include <deque>
#include <limits>
#include <vector>

#include "coupling/accelerator.hpp"

namespace flapwing::coupling {

class IqnIls final : public Accelerator {
 public:
  IqnIls(double relaxation, int reuse, double filter)
      : Accelerator("iqn-ils", 3.0), omega_(relaxation), reuse_(reuse), filter_(filter) {}
  Eigen::VectorXd update(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) override;
  void end_step() override;

  // Columns of V now held (current step and reused steps), after the filter of the last
  // update; and how many the filter has deleted so far. For tests and logs.
  int columns() const;
  long filtered() const { return filtered_; }

 private:
  void save_state(detail::FlatWriter& w) const override;
  void restore_state(detail::FlatReader& r) override;
  struct Columns {
    std::vector<Eigen::VectorXd> v, w;  // newest first
  };
  // Orthogonalises V (current step, then the reused steps, newest first), deletes the
  // filtered columns from V and W, and returns c = argmin |V c + r| (empty: no columns).
  Eigen::VectorXd least_squares(const Eigen::VectorXd& r);

  double omega_;
  int reuse_;
  double filter_;
  long filtered_ = 0;
  Eigen::VectorXd r_prev_, xt_prev_;  // r_{k-1}, x~_{k-1}; empty at the start of a step
  Columns current_;
  std::deque<Columns> past_;  // accepted steps, newest first, at most reuse_
};

}  // namespace flapwing::coupling

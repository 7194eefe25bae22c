#pragma once
// Coupling accelerators for the implicit partitioned sub-iterations of one time step (after
// preCICE's acceleration module). Sub-iteration k hands the fluid the interface value x_k (beam
// displacements), the structure answers x~_k = S(F(x_k)); the accelerator turns the pair into
// x_{k+1}. The residual is r_k = x~_k - x_k; the step has converged when r_k is small.
//
//   constant  x_{k+1} = x_k + omega r_k                                  (fixed relaxation)
//   aitken    x_{k+1} = x_k + omega_k r_k, omega_k from the last two residuals
//             (Küttler & Wall 2008, "Fixed-point fluid-structure interaction solvers with
//             dynamic relaxation", Comput. Mech. 43:61-72), see relaxation.hpp
//   iqn-ils   interface quasi-Newton with an inverse Jacobian from least squares (Degroote,
//             Bathe & Vierendeels 2009, "Performance of a new partitioned procedure versus a
//             monolithic procedure in fluid-structure interaction", Comput. Struct.
//             87:793-801), with reuse of past time steps and a QR filter (Haelterman et al.
//             2016, "Improving the performance of the partitioned QN-ILS procedure for
//             fluid-structure interaction problems: filtering", Comput. Struct. 171:9-17),
//             see iqn_ils.hpp
//
// Settings keys (section [coupling]): accelerator = the method, relaxation, max_relaxation,
// reuse, filter; errors name them as "coupling.<key>".
#include <Eigen/Dense>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace flapwing::coupling {

struct AcceleratorOptions {
  std::string method = "iqn-ils";  // "constant", "aitken", "iqn-ils"
  // omega: constant relaxation; first iteration of Aitken/IQN-ILS (no history). For Aitken the
  // first iteration of a later step uses the previous step's last omega, limited to this value
  // in magnitude (relaxation.hpp).
  double relaxation = 0.5;
  double max_relaxation = 1.0;  // |omega| cap of Aitken
  int reuse = 8;                // IQN-ILS: past time steps whose V, W columns are reused (0: none)
  // IQN-ILS QR filter (Haelterman et al.'s QR2): while V is orthogonalised column by column,
  // newest first, a column is dropped (for good) when the part of it orthogonal to the columns
  // kept before it is shorter than filter * its own length, i.e. |R_ii| < filter * |v_i|. The
  // test is per column, so it does not depend on how small the residuals have become. 0: keep
  // every column that is not exactly dependent (|R_ii| = 0).
  double filter = 1e-8;
};

namespace detail {
class FlatWriter;
class FlatReader;
}  // namespace detail

class Accelerator {
 public:
  virtual ~Accelerator() = default;
  // x: the interface value the fluid used in sub-iteration k (x_k); xt: what the structure
  // returned for it (x~_k = S(F(x_k))). Returns x_{k+1}, the value for the next sub-iteration.
  // The size of x may not change over the life of an accelerator (FLAPWING_ASSERT).
  virtual Eigen::VectorXd update(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) = 0;
  // The time step is accepted: step-local data are cleared, what is reused is kept.
  virtual void end_step() = 0;
  // Full state for checkpoints (flat vector); restore() continues bit for bit. The data start
  // with a tag of the method: restoring another method's state (a restart whose settings
  // changed coupling.accelerator) or a truncated vector is an InputError.
  std::vector<double> save() const;
  void restore(const std::vector<double>& data);
  const std::string& name() const { return name_; }
  // omega used in the last update; IQN-ILS: NaN when the quasi-Newton step was taken, its
  // relaxation when it had no columns. NaN before the first update.
  double last_relaxation() const { return last_; }

 protected:
  // name: the method's coupling.accelerator value; tag: its mark in checkpoints.
  Accelerator(std::string name, double tag) : name_(std::move(name)), tag_(tag) {}
  // Fixes the interface size at the first update; FLAPWING_ASSERT that x, xt keep it.
  void check_size(const Eigen::VectorXd& x, const Eigen::VectorXd& xt);

  long size_ = -1;  // interface size, fixed by the first update
  double last_ = std::numeric_limits<double>::quiet_NaN();  // see last_relaxation()

 private:
  // The method's own state, after the common head of a checkpoint (tag, size + 1, last_).
  virtual void save_state(detail::FlatWriter& w) const = 0;
  virtual void restore_state(detail::FlatReader& r) = 0;

  std::string name_;
  double tag_;
};

// InputError naming "coupling.accelerator" and the value for an unknown method, and naming the
// key for bad numbers: relaxation <= 0 or > 2, max_relaxation <= 0, reuse < 0, filter < 0 (or
// NaN).
std::unique_ptr<Accelerator> make_accelerator(const AcceleratorOptions& options);

}  // namespace flapwing::coupling

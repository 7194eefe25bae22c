#pragma once
// The wing structure of a flexible-wing run (paper section 3): a co-rotational beam
// along the span with 7 DOF per node, clamped (all 7 DOF) to the root, which follows the
// prescribed plunge and pitch exactly; HHT-alpha steps with the fluid loads of each coupling
// sub-iteration (beam/hht.hpp). Lives on rank 0 only.
#include <memory>
#include <vector>

#include "beam/hht.hpp"
#include "beam/structure.hpp"
#include "io/settings.hpp"
#include "mesh/motion.hpp"

namespace flapwing::coupling {

class WingBeam {
 public:
  // [structure] settings (SI) and the prescribed motion of the grid (the root follows it).
  WingBeam(const io::Settings& s, const mesh::RigidMotion& motion);

  int nodes() const { return st_.nodes(); }
  const beam::Structure& structure() const { return st_; }
  // Reference (initial, body-frame) node positions, root to tip.
  const std::vector<beam::Vec3>& reference() const { return X_; }

  // Rigid-frame state at t0 (moving with the root), initial accelerations from equilibrium.
  void start(double t0);
  // Solves t_n -> t_n + dt with these nodal loads (7 per node, N and N m); may be repeated
  // with new loads before accept().
  beam::StepReport solve(double dt, const Eigen::VectorXd& loads);
  void accept();
  const beam::BeamState& trial() const { return hht_->current(); }
  const beam::BeamState& accepted() const { return hht_->accepted(); }

  std::vector<double> save() const { return hht_->save(); }
  void restore(const std::vector<double>& data) { hht_->restore(data); }

 private:
  beam::Structure st_;
  std::vector<beam::Vec3> X_;
  beam::RootMotion root_;
  std::unique_ptr<beam::HhtAlpha> hht_;
};

}  // namespace flapwing::coupling

#pragma once
// A beam structure: nodes with 7 DOF each {u (3), w (3), alpha}, co-rotational elements,
// constrained DOFs, and its configuration state. Assembles the internal force / tangent
// (eqs. 19-20) and the inertia force / mass / gyroscopic matrices (eqs. 25-27) in band form.
#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "beam/banded.hpp"
#include "beam/corotational_beam.hpp"
#include "beam/section.hpp"

namespace flapwing::beam {

constexpr int kNodeDofs = 7;

// Inertia of the elements ([structure]/[analysis] mass = ...):
//  consistent: Le, Battini & Hjiaj (2014), deformation-dependent interpolation, eqs. (22)-(27)
//              (ConsistentInertia), linearised exactly by nested forward differentiation:
//              ~100x the cost of corotated per step (see beam/README.md).
//  corotated:  constant local consistent mass co-rotated with the element frame,
//              M_G = E M_L E^T, with its exact gyroscopic and inertia-stiffness terms; the same
//              as consistent to first order in the local deformation. The default (cost).
//  constant:   the corotated mass of the initial configuration throughout, f_k = M_0 a, no
//              gyroscopic terms (the Timoshenko comparison of Le et al. 2012).
enum class MassModel { consistent, corotated, constant };
// "consistent", "corotated" or "constant"; InputError naming `key` otherwise.
MassModel parse_mass_model(const std::string& name, const std::string& key);
using Mat7 = Eigen::Matrix<double, 7, 7>;

// Configuration and rates of every node: positions, rotations (kept as matrices and updated
// multiplicatively), warping; velocities and accelerations with spatial angular parts.
struct BeamState {
  std::vector<Vec3> x;
  std::vector<Mat3> R;
  std::vector<double> alpha;
  Eigen::VectorXd v, a;  // 7 per node
  double t = 0.0;

  int nodes() const { return static_cast<int>(x.size()); }
  // Applies an increment d (7 per node): x += d_u, R <- exp(d_w) R, alpha += d_alpha.
  void increment(const Eigen::VectorXd& d);
};

class Structure {
 public:
  int add_node(const Vec3& X);
  // yref: a vector in the element's local x-y plane (the section's y axis).
  int add_element(int n1, int n2, const Section& s, const Vec3& yref);
  // Constrains DOF d (0-6) of a node; the solver keeps it at its prescribed value.
  void fix(int node, int dof);
  void fix_all(int node);
  void set_mass_model(MassModel m) { mass_model_ = m; }
  MassModel mass_model() const { return mass_model_; }

  int nodes() const { return static_cast<int>(X_.size()); }
  int dofs() const { return kNodeDofs * nodes(); }
  int elements() const { return static_cast<int>(beams_.size()); }
  const Vec3& initial_position(int n) const { return X_[n]; }
  const CorotationalBeam& element(int e) const { return beams_[e]; }
  std::array<int, 2> connectivity(int e) const { return conn_[e]; }
  bool fixed(int dof) const { return fixed_[dof]; }
  const std::vector<char>& fixed_mask() const { return fixed_; }
  int half_bandwidth() const;

  BeamState initial_state() const;
  ElementConfig element_config(const BeamState& s, int e) const;

  // Strain energy; f (size dofs) and K (band) if non-null.
  double internal(const BeamState& s, Eigen::VectorXd* f, BandMatrix* K) const;
  // Inertia force for rates (v, a); adds (cm M + cc C) T + ck d(M a)/dq into K if non-null,
  // where T = diag(I, rate_jacobian[node], 1) per node (identity if null): the derivative of
  // the incremental rotation vector with respect to the spatial correction, T_s^{-1}(dtheta).
  Eigen::VectorXd inertia(const BeamState& s, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                          BandMatrix* K, double cm, double cc, double ck = 0.0,
                          const std::vector<Mat3>* rate_jacobian = nullptr) const;
  // Inertia force in a moving frame (HhtAlpha with the floating frame of eq. 34): for the
  // absolute configuration s and absolute rates (v, a), returns P f_k(s, v, a) with
  // P = diag(Q^T, Q^T, 1) per node (force and moment rotated into the frame, bimoment
  // unchanged), and if K is non-null adds P (M Ta + C Tv + Kq Tq), where M, C are the mass and
  // gyroscopic matrices, Kq = d f_k/dq at fixed rates (as in inertia()), and Ta, Tv, Tq the
  // per-node 7x7 derivatives of a, v and of the absolute correction with respect to the
  // correction in the frame (null: zero). The chain rule of the frame map x_abs = c + Q x_rel.
  Eigen::VectorXd inertia_in_frame(const BeamState& s, const Eigen::VectorXd& v,
                                   const Eigen::VectorXd& a, const Mat3& Q, BandMatrix* K,
                                   const std::vector<Mat7>* Ta, const std::vector<Mat7>* Tv,
                                   const std::vector<Mat7>* Tq) const;
  double kinetic_energy(const BeamState& s) const;
  // Dense mass (per mass_model()) and (symmetrised) tangent stiffness, for modal analysis.
  Eigen::MatrixXd dense_mass(const BeamState& s) const;
  Eigen::MatrixXd dense_stiffness(const BeamState& s) const;
  // Consistent nodal loads of a uniform load q (force per initial length, global frame) on
  // element e: q l0 / 2 per node (lumped).
  void add_distributed_load(int e, const Vec3& q, Eigen::VectorXd& f) const;
  BandMatrix make_band() const;

 private:
  // Inertia force of element e (per mass_model()), with its mass, gyroscopic and (if
  // `stiffness`) inertia-stiffness matrices when `matrices`.
  Vec14 element_inertia(int e, const BeamState& s, const Vec14& ve, const Vec14& ae, bool matrices,
                        bool stiffness, Mat14& Me, Mat14& Ce, Mat14& Ke) const;

  std::vector<Vec3> X_;
  std::vector<CorotationalBeam> beams_;
  std::vector<std::array<int, 2>> conn_;
  std::vector<char> fixed_;
  MassModel mass_model_ = MassModel::corotated;
  // Mass of element e in configuration s (per mass_model()).
  Mat14 element_mass(int e, const BeamState& s) const;
  const Mat14& initial_mass(int e) const;  // M_0 of element e, computed once
  mutable std::vector<Mat14> initial_mass_;
};

}  // namespace flapwing::beam

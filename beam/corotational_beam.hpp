#pragma once
// Two-node co-rotational beam with 7 DOF per node (paper section 3.2-3.3): frame per eqs.
// (7)-(11), local displacements (12)-(14), B matrix (17), global force (19) and tangent (20)
// after Battini & Pacoste (2002). Two inertia formulations: the consistent one of Le, Battini &
// Hjiaj (2014) with the deformation-dependent interpolation (consistent(), eqs. 22-27,
// ConsistentInertia), and a constant local consistent mass co-rotated with the frame,
// M_G = E M_L E^T (mass(), inertia(): the "corotated" option).
//
// Element DOF order (node-wise, as in the model): {u1, w1, alpha1, u2, w2, alpha2}, where w_i
// are spatial rotation increments (R_i <- exp(w_i) R_i) and alpha_i the warping amplitudes.
#include <Eigen/Dense>

#include "beam/consistent_inertia.hpp"
#include "beam/element_config.hpp"
#include "beam/local_beam.hpp"
#include "beam/rotation.hpp"

namespace flapwing::beam {

class CorotationalBeam {
 public:
  CorotationalBeam() = default;
  // X1, X2: initial node positions; yref: a vector in the local x-y plane (not along the axis).
  CorotationalBeam(const Section& s, const Vec3& X1, const Vec3& X2, const Vec3& yref);

  double initial_length() const { return l0_; }
  const Mat3& initial_frame() const { return R0_; }
  const LocalBeam& local() const { return local_; }

  // Strain energy; global internal force (eq. 19) and consistent tangent (eq. 20), which is the
  // exact derivative of f along R_i <- exp(w_i) R_i (not symmetric away from equilibrium).
  double internal(const ElementConfig& c, Vec14* f, Mat14* K) const;
  // Local displacements q_L (eq. 14) and the rigid frame R_r (eq. 7).
  Vec9 local_displacements(const ElementConfig& c, Mat3* Rr = nullptr) const;

  // Initial-stress (geometric) stiffness at the initial configuration for the local forces
  // f_L of a reference state: eq. (20) without the material part B^T K_L B, with the local
  // stress matrix of LocalBeam::stress_stiffness. Used for linearised buckling.
  Mat14 stress_stiffness(const Vec9& fL) const;
  // Local force f_L (eq. 21) in configuration c.
  Vec9 local_force(const ElementConfig& c) const;

  // The consistent inertia of Le, Battini & Hjiaj (2014), eqs. (22)-(27).
  const ConsistentInertia& consistent() const { return consistent_; }

  // "corotated": constant local consistent mass co-rotated with the element, M_G = E M_L E^T.
  Mat14 mass(const ElementConfig& c) const;
  // Inertia force f_k = M_G a + g(v) from Lagrange's equations for T = v^T M_G v / 2 with
  // spatial angular velocities (eq. 25); C = dg/dv is the gyroscopic matrix (eq. 27).
  // v and a are element velocities/accelerations {u1', w1, alpha1', u2', w2, alpha2'}.
  // Kq (optional) = d f_k/dq at fixed (v, a) along R_i <- exp(w_i) R_i: the exact inertia
  // stiffness from the configuration dependence of M_G a and of g(v) (through the rotation of
  // the co-rotated frame and the frame scalars l_n, eta, eta_ij of G; Le, Battini & Hjiaj 2014).
  Vec14 inertia(const ElementConfig& c, const Vec14& v, const Vec14& a, Mat14* M, Mat14* C,
                Mat14* Kq = nullptr) const;
  double kinetic_energy(const ElementConfig& c, const Vec14& v) const;

 private:
  double l0_ = 0.0;
  Vec3 X1_ = Vec3::Zero(), X2_ = Vec3::Zero();
  Mat3 R0_ = Mat3::Identity();
  LocalBeam local_;
  Mat14 ML_ = Mat14::Zero();  // local consistent mass in internal order {u1 w1 u2 w2 a1 a2}
  ConsistentInertia consistent_;
};

}  // namespace flapwing::beam

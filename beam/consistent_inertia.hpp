#pragma once
// Consistent inertia of the co-rotational beam after Le, Battini & Hjiaj (2014), "A consistent
// 3D corotational beam element for nonlinear dynamic analysis of flexible structures", CMAME
// 269, 538-565 (paper section 3.3, eqs. 22-27).
//
// Kinematics of a section at xi = x / l0 in [0, 1], in the co-rotated frame R_r of eqs. (7)-(11)
// with the local nodal rotations theta_i = log(R_r^T R_i R_0) of eq. (13):
//   centroid   x_c(xi) = x_1 + R_r (xbar(xi) + Lbar(xi) s),   s = (0, yc, zc),
//   xbar = (xi l_n, v, w),  v = l0 (N1 th1z + N2 th2z),  w = -l0 (N1 th1y + N2 th2y),
//   section    Lambda(xi) = R_r Lbar(xi),  Lbar = exp(theta_l(xi)),
//   theta_l = (phi, N1' th1y + N2' th2y, N1' th1z + N2' th2z)   (bending rotations = slopes),
//   phi = H1 th1x + H3 th2x + l0 (N1 alpha1 + N2 alpha2)  (cubic Hermite twist, alpha = phi'),
// with N1 = xi (1-xi)^2, N2 = xi^2 (xi-1), H1 = 1 - 3 xi^2 + 2 xi^3, H3 = 3 xi^2 - 2 xi^3:
// the axial displacement is linear, the transverse ones cubic in the LOCAL nodal rotations
// (the interpolation of LocalBeam), so the inertia depends on the local deformation. The twist
// is cubic (as the paper states) with the warping amplitudes as twist rates, so that the
// warping DOFs carry rotary inertia and the kinematics match the strain energy's; Le et al.
// interpolate it linearly (no warping DOF). Lbar = exp(theta_l) is exact at the nodes.
//
// With d (14) the element DOFs and q (+) y the chart x + y_u, exp(y_w) R, alpha + y_alpha,
// delta x_c = J_c delta d (the R_r H1 E^T of eq. 22) and the material spin of the section
// delta psi = J_psi delta d (Lambda^T times the R_r H2 E^T of eq. 23) are exact; velocities
// J d', accelerations J d'' + (d/dt J) d' (the C1, C2 terms). The inertia force is
// d'Alembert's virtual work of the kinetic energy (eq. 24)
//   T = 1/2 int [rho A |x_c'|^2 + Omega . I Omega] dx,  I = diag(rho Ix, rho Iy, rho Iz),
//   f_k = int [J_c^T rho A x_c'' + J_psi^T (I Omega' + Omega x I Omega)] dx     (eq. 25),
// M = d f_k / d d'' (eq. 26) and C = d f_k / d d' (eq. 27), integrated by 4-point Gauss
// (exact for the degree-6 polynomial part of the integrands). Nothing is neglected: f_k is the
// Lagrangian inertia force of T, and its derivatives, including Kq = d f_k / dq at fixed rates,
// are obtained exactly by nested forward-mode differentiation (beam/forward_ad.hpp) of the
// kinematics above. For q_L -> 0 M reduces to the standard consistent mass of a straight
// beam (Przemieniecki 1968), rotated by R_r.
#include "beam/element_config.hpp"
#include "beam/section.hpp"

namespace flapwing::beam {

class ConsistentInertia {
 public:
  ConsistentInertia() = default;
  // l0: initial length; R0: initial element frame (columns: axis, section y, section z).
  ConsistentInertia(const Section& s, double l0, const Mat3& R0);

  // Inertia force f_k (eq. 25) for element velocities v and accelerations a (spatial angular
  // parts, element DOF order), with the mass M (26), gyroscopic matrix C (27) and the inertia
  // stiffness Kq = d f_k / dq at fixed (v, a) along R_i <- exp(w_i) R_i, each if non-null.
  Vec14 evaluate(const ElementConfig& c, const Vec14& v, const Vec14& a, Mat14* M, Mat14* C,
                 Mat14* Kq) const;
  Mat14 mass(const ElementConfig& c) const;
  double kinetic_energy(const ElementConfig& c, const Vec14& v) const;

 private:
  double l0_ = 0.0;
  double rhoA_ = 0.0;
  double inertia_[3] = {0.0, 0.0, 0.0};  // rho Ix, rho Iy, rho Iz about the centroid
  double offset_[3] = {0.0, 0.0, 0.0};   // centroid in the section axes: (0, yc, zc)
  double R0_[3][3] = {};
};

}  // namespace flapwing::beam

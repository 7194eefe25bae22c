#pragma once
// Local (deformational) element of the co-rotational beam: strain energy Phi(q_L) and its first
// and second derivatives f_L, K_L (paper eq. 21), after Battini & Pacoste (2002, CMAME 191,
// "Co-rotational beam elements with warping effects in instability problems") with the
// Gruttmann et al. (1998) fibre strain including the Wagner (large twist) term.
//
// Local DOFs (eq. 14): q_L = {u, theta1 (3), theta2 (3), alpha1, alpha2}; u = l_n - l0 (eq. 12),
// theta_i the local nodal rotation vectors (log of R_L, eq. 13), alpha_i = dphi/dx the warping
// amplitudes at the nodes.
//
// Interpolation on xi = x/l0: axial u xi; transverse v = l0 (N1 th1z + N2 th2z),
// w = -l0 (N1 th1y + N2 th2y), N1 = xi (1-xi)^2, N2 = xi^2 (xi - 1); twist phi cubic Hermite in
// (theta1x, alpha1, theta2x, alpha2). Fibre strain eps = eps_bar - y k_z + z k_y + r^2 phi'^2/2
// + omega phi'' with the element-averaged membrane strain
// eps_bar = u/l0 + (1/2 l0) int (v'^2 + w'^2) dx (removes membrane locking), so that
// Phi = int [EA (eps_bar - yc v'' - zc w'')^2/2 + EIz (v'' - zs phi'')^2/2
//            + EIy (w'' + ys phi'')^2/2 + GJ phi'^2/2 + EIw phi''^2/2
//            + E Ip eps_bar phi'^2/2 + E Irr phi'^4/8] dx,
// with (v, w) the displacements of the reference line (the nodes): the centroid moves by
// (v - zc phi, w + yc phi), the shear centre by (v - zs phi, w + ys phi) (Vlasov's uncoupled
// energy in centroid axial strain and shear-centre bending, Ip about the shear centre).
#include <Eigen/Dense>

#include "beam/section.hpp"

namespace flapwing::beam {

using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

class LocalBeam {
 public:
  LocalBeam() = default;
  LocalBeam(const Section& s, double l0);

  double length() const { return l0_; }
  // Strain energy, local force f_L = dPhi/dq_L and tangent K_L = d2Phi/dq_L2 (eq. 21).
  double evaluate(const Vec9& q, Vec9* f, Mat9* K) const;
  // Part of K_L proportional to the axial force N at q_L = 0: N l0 C on the bending rotations
  // and N (Ip/A) int phi'^2 on the twist (Wagner), the local initial-stress matrix.
  Mat9 stress_stiffness(double N) const;
  // Linear (small-displacement) stiffness at q_L = 0.
  Mat9 linear_stiffness() const;

 private:
  double l0_ = 0.0;
  double Ip_over_A_ = 0.0;
  Mat9 Kq_ = Mat9::Zero();  // constant quadratic part (bending, torsion, warping, offsets)
  Vec9 gc_ = Vec9::Zero();  // int (yc v'' + zc w'') dx = gc . q (centroid-offset coupling)
  double EA_ = 0, EIy_ = 0, EIz_ = 0, GJ_ = 0, EIw_ = 0, EIp_ = 0, EIrr_ = 0;
};

}  // namespace flapwing::beam

// The consistent inertia of Le, Battini & Hjiaj (2014) (beam/consistent_inertia.hpp): exact
// mass, gyroscopic and inertia-stiffness matrices (finite differences at random large-rotation,
// large-deformation states with velocities), the power balance of the Lagrangian inertia force,
// and the small-deformation limit (the standard consistent mass, Przemieniecki 1968).
#include <catch2/catch.hpp>
#include <random>

#include "beam/corotational_beam.hpp"
#include "beam/section.hpp"
#include "element_perturb.hpp"

using namespace flapwing::beam;

namespace {
Section test_section(bool offsets) {
  Section s = i_section(0.3, 0.15, 0.012, 0.008);
  if (offsets) {  // centroid off the node line: the offset couples translation and rotation
    s.yc = 0.02;
    s.zc = -0.01;
  }
  s.E = 2.1e11;
  s.set_poisson(0.3);
  s.rho = 7850.0;
  return s;
}

struct Random {
  std::mt19937 gen{2024};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  Vec3 vec(double scale) { return Vec3(u(gen), u(gen), u(gen)) * scale; }
  Vec14 vec14(double scale) {
    Vec14 x;
    for (int i = 0; i < 14; ++i) x[i] = scale * u(gen);
    return x;
  }
};

// A rigid rotation of ~2 rad with LARGE local deformation: nodal rotations of up to ~0.7 rad
// relative to the chord, 3 % stretch, warping.
ElementConfig large_deformation(Random& r, const Vec3& X1, const Vec3& X2) {
  const Mat3 Q = exp_so3(r.vec(2.0));
  ElementConfig c;
  c.x1 = Q * X1 + r.vec(0.5);
  c.x2 = c.x1 + Q * (X2 - X1) * (1.0 + 0.03 * r.u(r.gen)) + r.vec(0.1);
  c.R1 = exp_so3(r.vec(0.4)) * Q;
  c.R2 = exp_so3(r.vec(0.4)) * Q;
  c.a1 = 0.3 * r.u(r.gen);
  c.a2 = 0.3 * r.u(r.gen);
  return c;
}

using test::perturb;

double rel(const Mat14& A, const Mat14& B) {
  return (A - B).norm() / B.norm();
}
}  // namespace

TEST_CASE("consistent inertia: M, C and Kq are the derivatives of f_k", "[beam][unit]") {
  // Central differences of f_k(q, v, a) in a (M, exact: f_k is linear in a), in v (C, exact:
  // quadratic in v) and in q along R <- exp(h e) R (Kq, error O(h^2) ~ 1e-12). Tolerance 1e-6
  // relative (Frobenius); observed ~1e-9 or less.
  const bool offsets = GENERATE(false, true);
  const Section s = test_section(offsets);
  const Vec3 X1(0.0, 0.0, 0.0), X2(0.8, 0.3, -0.2);
  const CorotationalBeam el(s, X1, X2, Vec3(0.0, 1.0, 0.0));
  const ConsistentInertia& in = el.consistent();
  Random r;
  for (int trial = 0; trial < 4; ++trial) {
    const ElementConfig c = large_deformation(r, X1, X2);
    const Vec14 v = r.vec14(3.0), a = r.vec14(10.0);
    Mat14 M, C, Kq;
    const Vec14 f = in.evaluate(c, v, a, &M, &C, &Kq);
    Mat14 Mfd, Cfd, Kfd, M0, C0;
    for (int k = 0; k < 14; ++k) {
      Vec14 e = Vec14::Zero();
      e[k] = 1e-3;
      Mfd.col(k) = (in.evaluate(c, v, a + e, nullptr, nullptr, nullptr) -
                    in.evaluate(c, v, a - e, nullptr, nullptr, nullptr)) /
                   2e-3;
      Cfd.col(k) = (in.evaluate(c, v + e, a, nullptr, nullptr, nullptr) -
                    in.evaluate(c, v - e, a, nullptr, nullptr, nullptr)) /
                   2e-3;
      Kfd.col(k) = (in.evaluate(perturb(c, k, 1e-6), v, a, nullptr, nullptr, nullptr) -
                    in.evaluate(perturb(c, k, -1e-6), v, a, nullptr, nullptr, nullptr)) /
                   2e-6;
    }
    // The same force and matrices from the evaluation without Kq.
    const Vec14 f0 = in.evaluate(c, v, a, &M0, &C0, nullptr);
    INFO("offsets " << offsets << " trial " << trial << ": M " << rel(M, Mfd) << ", C "
                    << rel(C, Cfd) << ", Kq " << rel(Kq, Kfd));
    CHECK(rel(M, Mfd) < 1e-6);
    CHECK(rel(C, Cfd) < 1e-6);
    CHECK(rel(Kq, Kfd) < 1e-6);
    CHECK((f - f0).norm() <= 1e-13 * f.norm());
    CHECK(rel(M0, M) < 1e-14);
    CHECK(rel(C0, C) < 1e-14);
    CHECK((M - M.transpose()).norm() < 1e-13 * M.norm());
    CHECK(M.ldlt().info() == Eigen::Success);
    CHECK(M.ldlt().vectorD().minCoeff() > 0.0);  // positive definite (warping DOFs included)
  }
}

TEST_CASE("consistent inertia: v . f_k is the rate of the kinetic energy", "[beam][unit]") {
  // Lagrangian inertia force of T = v^T M(q) v / 2: along the motion q(t) = q (+) (v t +
  // a t^2 / 2) (rotations exp(w t + w' t^2 / 2) R, spatial angular velocity T_s(.) (w + w' t),
  // eq. 6) dT/dt = v . f_k(q, v, a) at t = 0 (extrapolated central differences, error ~1e-10
  // relative). A force that dropped the convective terms (the C1, C2 terms of Le et al.),
  // f = M a, misses by O(1) here (checked).
  const Section s = test_section(true);
  const Vec3 X1(0.0, 0.0, 0.0), X2(0.8, 0.3, -0.2);
  const CorotationalBeam el(s, X1, X2, Vec3(0.0, 1.0, 0.0));
  const ConsistentInertia& in = el.consistent();
  Random r;
  for (int trial = 0; trial < 3; ++trial) {
    const ElementConfig c = large_deformation(r, X1, X2);
    const Vec14 v = r.vec14(3.0), a = r.vec14(10.0);
    auto energy_at = [&](double t) {
      ElementConfig ct = c;
      Vec14 vt = v + a * t;
      for (int node = 0; node < 2; ++node) {
        const int o = 7 * node;
        const Vec3 phi = v.segment<3>(o + 3) * t + 0.5 * a.segment<3>(o + 3) * t * t;
        (node == 0 ? ct.x1 : ct.x2) += v.segment<3>(o) * t + 0.5 * a.segment<3>(o) * t * t;
        Mat3& R = node == 0 ? ct.R1 : ct.R2;
        R = exp_so3(phi) * R;
        (node == 0 ? ct.a1 : ct.a2) += v[o + 6] * t + 0.5 * a[o + 6] * t * t;
        vt.segment<3>(o + 3) = ts(phi) * (v.segment<3>(o + 3) + a.segment<3>(o + 3) * t);
      }
      return in.kinetic_energy(ct, vt);
    };
    const double h = 1e-4;  // Richardson extrapolation of two central differences: O(h^4)
    const double d1 = (energy_at(h) - energy_at(-h)) / (2 * h),
                 d2 = (energy_at(2 * h) - energy_at(-2 * h)) / (4 * h);
    const double dTdt = (4 * d1 - d2) / 3;
    Mat14 M;
    const double power = v.dot(in.evaluate(c, v, a, &M, nullptr, nullptr));
    const double power_Ma = v.dot(M * a);
    INFO("dT/dt " << dTdt << ", v.f_k " << power << ", v.M a " << power_Ma);
    CHECK(std::abs(power - dTdt) < 1e-7 * std::abs(dTdt));
    CHECK(std::abs(power_Ma - dTdt) > 1e-2 * std::abs(dTdt));
  }
}

TEST_CASE("consistent inertia reduces to the standard consistent mass", "[beam][unit]") {
  // At an undeformed configuration (rigidly moved) M = E M_std E^T with the consistent mass of
  // a straight Euler-Bernoulli beam (Przemieniecki 1968, Theory of Matrix Structural Analysis,
  // eqs. 11.42-11.48): axial rho A l / 6 [2 1; 1 2], bending rho A l / 420 [156 22l 54 -13l;
  // ...] plus rotary inertia rho I / (30 l) [36 3l -36 3l; ...], and the same cubic pattern for
  // the twist with the warping DOF as twist rate (rho Ix). Tolerance 1e-12 relative.
  const Section s = test_section(false);
  const double l = 1.3;
  const Vec3 X1(0.2, -0.1, 0.4), X2 = X1 + l * Vec3(0.6, 0.0, 0.8);
  const CorotationalBeam el(s, X1, X2, Vec3(0.0, 1.0, 0.0));
  Eigen::Matrix4d H, G;  // Hermite translation / slope patterns
  H << 156, 22 * l, 54, -13 * l, 22 * l, 4 * l * l, 13 * l, -3 * l * l, 54, 13 * l, 156, -22 * l,
      -13 * l, -3 * l * l, -22 * l, 4 * l * l;
  G << 36, 3 * l, -36, 3 * l, 3 * l, 4 * l * l, -3 * l, -l * l, -36, -3 * l, 36, -3 * l, 3 * l,
      -l * l, -3 * l, 4 * l * l;
  const double m = s.mass_per_length();
  const Eigen::Matrix4d Mv = m * l / 420 * H + s.rotary_z() / (30 * l) * G;
  const Eigen::Vector4d flip(1, -1, 1, -1);  // theta_y = -w'
  const Eigen::Matrix4d Mw =
      flip.asDiagonal() * (m * l / 420 * H + s.rotary_y() / (30 * l) * G) * flip.asDiagonal();
  const Eigen::Matrix4d Mt = s.rotary_x() * l / 420 * H;
  Mat14 ML = Mat14::Zero();  // local frame, element DOF order
  const int ax[2] = {0, 7}, v[4] = {1, 5, 8, 12}, w[4] = {2, 4, 9, 11}, t[4] = {3, 6, 10, 13};
  ML(ax[0], ax[0]) = ML(ax[1], ax[1]) = m * l / 3;
  ML(ax[0], ax[1]) = ML(ax[1], ax[0]) = m * l / 6;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      ML(v[i], v[j]) = Mv(i, j);
      ML(w[i], w[j]) = Mw(i, j);
      ML(t[i], t[j]) = Mt(i, j);
    }
  const Mat3 Q = exp_so3(Vec3(0.9, -1.7, 0.4));
  ElementConfig c;
  c.x1 = Q * X1 + Vec3(1, 2, 3);
  c.x2 = Q * X2 + Vec3(1, 2, 3);
  c.R1 = c.R2 = Q;
  Mat14 E = Mat14::Identity();
  const Mat3 Rr = Q * el.initial_frame();
  for (int b : {0, 3, 7, 10}) E.block<3, 3>(b, b) = Rr;
  const Mat14 expected = E * ML * E.transpose();
  const Mat14 M = el.consistent().mass(c);
  INFO("relative difference " << rel(M, expected));
  CHECK(rel(M, expected) < 1e-12);
}

TEST_CASE("consistent inertia: kinetic energy of a bent spinning element", "[beam][unit]") {
  // Where the deformation-dependent interpolation matters. An element bent symmetrically in
  // its x-y plane (local nodal rotations theta_z = +kappa, -kappa; chord along x) has the
  // centreline v(xi) = l kappa (N1 - N2) = l kappa xi (1 - xi) and bending rotation
  // theta_z(xi) = kappa (1 - 2 xi). Spinning rigidly about its chord with Omega, the exact
  // kinetic energy of this shape is
  //   T = Omega^2 / 2 [rho A l^3 kappa^2 / 30 + l (rho Ix (1/2 + s) + rho Iy (1/2 - s))],
  //   s = sin(2 kappa) / (4 kappa)
  // (int xi^2 (1-xi)^2 = 1/30; the section's material spin (cos, -sin, 0) theta_z Omega). The
  // co-rotated constant mass sees only the nodes, which are on the axis: rho Ix l Omega^2 / 2
  // (12 % short here).
  Section s = test_section(false);
  const double l = 0.9, kappa = 0.3, Omega = 7.0;
  const CorotationalBeam el(s, Vec3::Zero(), Vec3(l, 0, 0), Vec3(0.0, 1.0, 0.0));
  ElementConfig c;
  c.x1 = Vec3::Zero();
  c.x2 = Vec3(l, 0, 0);
  c.R1 = exp_so3(Vec3(0, 0, kappa));
  c.R2 = exp_so3(Vec3(0, 0, -kappa));
  Vec14 v = Vec14::Zero();
  v[3] = v[10] = Omega;  // spin about x at both nodes; the nodes do not move
  const double sk = std::sin(2 * kappa) / (4 * kappa);
  const double exact = 0.5 * Omega * Omega *
                       (s.mass_per_length() * l * l * l * kappa * kappa / 30.0 +
                        l * (s.rotary_x() * (0.5 + sk) + s.rotary_y() * (0.5 - sk)));
  const double consistent = el.consistent().kinetic_energy(c, v);
  const double corotated = el.kinetic_energy(c, v);
  INFO("T exact " << exact << ", consistent " << consistent << ", corotated " << corotated);
  // 4-point Gauss is exact for the translational (polynomial) part; the rotary part (cos^2 of
  // the slope) has a quadrature error ~1e-10 (observed 7e-11).
  CHECK(std::abs(consistent - exact) < 1e-9 * exact);
  CHECK(std::abs(corotated - 0.5 * s.rotary_x() * l * Omega * Omega) < 1e-12 * exact);
  CHECK(std::abs(corotated - exact) > 0.1 * exact);  // the old mass misses the bent shape
}

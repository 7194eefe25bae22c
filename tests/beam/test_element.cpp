// Unit tests of the co-rotational element: finite-difference checks of the local and global
// tangents and of the inertia linearisation at random large-rotation states, objectivity.
#include <catch2/catch.hpp>
#include <random>

#include "beam/corotational_beam.hpp"
#include "beam/section.hpp"
#include "element_perturb.hpp"

using namespace flapwing::beam;

namespace {
Section test_section(bool offsets = false) {
  Section s = i_section(0.3, 0.15, 0.012, 0.008);
  if (offsets) {  // centroid and shear centre off the node line (a monosymmetric-like case)
    s.yc = 0.02;
    s.zc = -0.01;
    s.ys = 0.05;
    s.zs = 0.015;
  }
  s.E = 2.1e11;
  s.set_poisson(0.3);
  s.rho = 7850.0;
  return s;
}

struct RandomState {
  std::mt19937 gen{12345};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  Vec3 vec(double scale) { return Vec3(u(gen), u(gen), u(gen)) * scale; }
};

// A large-rotation configuration: a rigid rotation of ~2 rad, moderate local deformation.
ElementConfig random_config(RandomState& rs, const Vec3& X1, const Vec3& X2) {
  const Mat3 Q = exp_so3(rs.vec(2.0));
  const Vec3 t = rs.vec(0.5);
  ElementConfig c;
  c.x1 = Q * X1 + t + rs.vec(0.01);
  c.x2 = Q * X2 + t + rs.vec(0.01);
  c.R1 = exp_so3(rs.vec(0.15)) * Q;
  c.R2 = exp_so3(rs.vec(0.15)) * Q;
  c.a1 = 0.05 * rs.u(rs.gen);
  c.a2 = 0.05 * rs.u(rs.gen);
  return c;
}

using test::perturb;
}  // namespace

TEST_CASE("local beam tangent is the derivative of the local force", "[beam][unit]") {
  const Section s = test_section();
  const LocalBeam lb(s, 1.3);
  RandomState rs;
  for (int trial = 0; trial < 5; ++trial) {
    Vec9 q;
    for (int i = 0; i < 9; ++i) q[i] = 0.2 * rs.u(rs.gen);
    q[0] *= 0.01;
    Vec9 f;
    Mat9 K;
    lb.evaluate(q, &f, &K);
    Mat9 Kfd;
    Vec9 ffd;
    for (int k = 0; k < 9; ++k) {
      const double h = 1e-6;
      Vec9 qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      Vec9 fp, fm;
      const double ep = lb.evaluate(qp, &fp, nullptr), em = lb.evaluate(qm, &fm, nullptr);
      Kfd.col(k) = (fp - fm) / (2 * h);
      ffd[k] = (ep - em) / (2 * h);
    }
    CHECK((ffd - f).norm() / f.norm() < 1e-6);
    CHECK((Kfd - K).norm() / K.norm() < 1e-6);
  }
}

TEST_CASE("global tangent matches finite differences at large rotations", "[beam][unit]") {
  const bool offsets = GENERATE(false, true);
  const Section s = test_section(offsets);
  const Vec3 X1(0.1, -0.2, 0.3), X2(1.2, 0.4, 0.1);
  const CorotationalBeam el(s, X1, X2, Vec3(0.0, 0.0, 1.0));
  RandomState rs;
  for (int trial = 0; trial < 5; ++trial) {
    const ElementConfig c = random_config(rs, X1, X2);
    Vec14 f;
    Mat14 K;
    el.internal(c, &f, &K);
    Mat14 Kfd;
    Vec14 ffd;
    const double h = 1e-6;
    for (int k = 0; k < 14; ++k) {
      Vec14 fp, fm;
      const double ep = el.internal(perturb(c, k, h), &fp, nullptr);
      const double em = el.internal(perturb(c, k, -h), &fm, nullptr);
      Kfd.col(k) = (fp - fm) / (2 * h);
      ffd[k] = (ep - em) / (2 * h);
    }
    INFO("offsets " << offsets << " trial " << trial << " force error "
                    << (ffd - f).norm() / f.norm() << " tangent error "
                    << (Kfd - K).norm() / K.norm());
    CHECK((ffd - f).norm() / f.norm() < 1e-6);
    CHECK((Kfd - K).norm() / K.norm() < 1e-6);
  }
}

TEST_CASE("inertia force linearisation matches finite differences", "[beam][unit]") {
  const Section s = test_section(GENERATE(false, true));
  const Vec3 X1(0.0, 0.0, 0.0), X2(0.8, 0.3, -0.2);
  const CorotationalBeam el(s, X1, X2, Vec3(0.0, 1.0, 0.0));
  RandomState rs;
  for (int trial = 0; trial < 5; ++trial) {
    const ElementConfig c = random_config(rs, X1, X2);
    Vec14 v, a;
    for (int i = 0; i < 14; ++i) {
      v[i] = 3.0 * rs.u(rs.gen);
      a[i] = 10.0 * rs.u(rs.gen);
    }
    Mat14 M, C;
    el.inertia(c, v, a, &M, &C);
    Mat14 Mfd, Cfd;
    const double h = 1e-5;
    for (int k = 0; k < 14; ++k) {
      Vec14 dv = Vec14::Zero();
      dv[k] = h;
      Cfd.col(k) = (el.inertia(c, v + dv, a, nullptr, nullptr) -
                    el.inertia(c, v - dv, a, nullptr, nullptr)) /
                   (2 * h);
      Mfd.col(k) = (el.inertia(c, v, a + dv, nullptr, nullptr) -
                    el.inertia(c, v, a - dv, nullptr, nullptr)) /
                   (2 * h);
    }
    INFO("gyroscopic error " << (Cfd - C).norm() / C.norm());
    CHECK((Cfd - C).norm() / C.norm() < 1e-6);
    CHECK((Mfd - M).norm() / M.norm() < 1e-6);
    // Position derivative of M_G(q) a (at v = 0, where f_k = M_G a exactly).
    Mat14 Kq;
    el.inertia(c, Vec14::Zero(), a, nullptr, nullptr, &Kq);
    Mat14 Kqfd;
    for (int k = 0; k < 14; ++k)
      Kqfd.col(k) = (el.inertia(perturb(c, k, 1e-6), Vec14::Zero(), a, nullptr, nullptr) -
                     el.inertia(perturb(c, k, -1e-6), Vec14::Zero(), a, nullptr, nullptr)) /
                    2e-6;
    INFO("inertia stiffness error " << (Kqfd - Kq).norm() / Kq.norm());
    CHECK((Kqfd - Kq).norm() / Kq.norm() < 1e-6);
    // Full position derivative of f_k = M_G(q) a + g(q, v) at v != 0: the configuration
    // dependence of the gyroscopic force (frame rotation and frame scalars) included. It must
    // differ clearly from the v = 0 part alone, so that this check can fail.
    Mat14 Kv;
    el.inertia(c, v, a, nullptr, nullptr, &Kv);
    Mat14 Kvfd;
    for (int k = 0; k < 14; ++k)
      Kvfd.col(k) = (el.inertia(perturb(c, k, 1e-6), v, a, nullptr, nullptr) -
                     el.inertia(perturb(c, k, -1e-6), v, a, nullptr, nullptr)) /
                    2e-6;
    INFO("inertia stiffness with velocities: error " << (Kvfd - Kv).norm() / Kvfd.norm()
                                                     << ", velocity part "
                                                     << (Kvfd - Kq).norm() / Kvfd.norm());
    CHECK((Kvfd - Kv).norm() / Kvfd.norm() < 1e-6);
    CHECK((Kvfd - Kq).norm() > 0.1 * Kvfd.norm());
    // The inertia force derives from T = v^T M v / 2: power of g(v) = dT/dt - dT/dq... checked in
    // the energy-conservation test of the integrator; here M must be symmetric positive.
    CHECK((M - M.transpose()).norm() < 1e-12 * M.norm());
  }
}

TEST_CASE("internal forces are objective under rigid rotations", "[beam][unit]") {
  const Section s = test_section();
  const Vec3 X1(0.0, 0.0, 0.0), X2(1.0, 0.2, 0.1);
  const CorotationalBeam el(s, X1, X2, Vec3(0.0, 1.0, 0.0));
  RandomState rs;
  const ElementConfig c = random_config(rs, X1, X2);
  Vec14 f;
  const double e = el.internal(c, &f, nullptr);
  const Mat3 Q = exp_so3(Vec3(0.7, -2.1, 1.3));
  ElementConfig cr = c;
  cr.x1 = Q * c.x1 + Vec3(3, -1, 2);
  cr.x2 = Q * c.x2 + Vec3(3, -1, 2);
  cr.R1 = Q * c.R1;
  cr.R2 = Q * c.R2;
  Vec14 fr;
  const double er = el.internal(cr, &fr, nullptr);
  REQUIRE(e > 0.0);
  CHECK(std::abs(er - e) / e < 1e-10);
  Vec14 frot = f;
  for (int b : {0, 3, 7, 10}) frot.segment<3>(b) = Q * f.segment<3>(b);
  CHECK((fr - frot).norm() / f.norm() < 1e-10);
  // A rigid motion of the undeformed element produces no strain energy and no force.
  ElementConfig rigid;
  rigid.x1 = Q * X1;
  rigid.x2 = Q * X2;
  rigid.R1 = Q;
  rigid.R2 = Q;
  Vec14 f0;
  CHECK(el.internal(rigid, &f0, nullptr) < 1e-20);
  CHECK(f0.norm() < 1e-6);
}

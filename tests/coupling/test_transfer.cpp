// Load and displacement transfer between the wall and the beam (Cho et al. 2016, section 2:
// loads interpolated linearly along the span and applied as nodal forces): conservation of the
// total force and moment, rigid consistency of the displacements, the interpolated section
// rotation, and the stations of the reference geometry.
#include <Eigen/Geometry>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>

#include "beam/structure.hpp"
#include "coupling/transfer.hpp"

using namespace flapwing;
using beam::Mat3;
using beam::Vec3;
using coupling::Station;

namespace {
constexpr int kNodes = 11;
constexpr double kSpan = 0.3, kChord = 0.1;

// Reference beam: kNodes nodes along y from 0 to kSpan at mid chord.
std::vector<Vec3> straight_beam() {
  std::vector<Vec3> X(kNodes);
  for (int i = 0; i < kNodes; ++i) X[i] = Vec3(0.5 * kChord, kSpan * i / (kNodes - 1), 0.0);
  return X;
}

double uniform(std::mt19937& g, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(g);
}
Vec3 random_vec(std::mt19937& g, double a) {
  return Vec3(uniform(g, -a, a), uniform(g, -a, a), uniform(g, -a, a));
}

// Wall-like points over the chord, thin in z, spread a little beyond root and tip.
std::vector<Vec3> wing_points(std::mt19937& g, int n) {
  std::vector<Vec3> P(n);
  for (auto& p : P)
    p = Vec3(uniform(g, 0.0, kChord), uniform(g, -0.01, kSpan + 0.01), uniform(g, -0.006, 0.006));
  return P;
}

double max_dist(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i]).norm());
  return m;
}

Mat3 rotation_of(const std::array<double, 9>& r) {
  Mat3 R;
  R << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  return R;
}
}  // namespace

TEST_CASE("transfer: nodal loads conserve total force and moment", "[unit]") {
  std::mt19937 g(20160311);
  const std::vector<Vec3> X = straight_beam();
  std::vector<Vec3> x(kNodes);
  std::vector<Mat3> R(kNodes);
  for (int i = 0; i < kNodes; ++i) {
    x[i] = X[i] + random_vec(g, 0.01) + Vec3(0.0, 0.0, 0.2 * X[i].y() * X[i].y());
    R[i] = beam::exp_so3(random_vec(g, 0.3));
  }
  const std::vector<Vec3> P = wing_points(g, 2000);
  const std::vector<Station> st = coupling::stations_of(X, P);
  const std::vector<Vec3> p = coupling::follow_sections(X, x, R, st, P);
  std::vector<Vec3> F(P.size());
  for (auto& f : F) f = Vec3(0.1, -0.05, 1.0) + random_vec(g, 1.0);

  const Eigen::VectorXd f = coupling::nodal_loads(x, st, p, F);
  REQUIRE(f.size() == beam::kNodeDofs * kNodes);
  Vec3 total_nodal = Vec3::Zero(), total = Vec3::Zero();
  double scale = 0.0;
  for (int i = 0; i < kNodes; ++i) {
    total_nodal += f.segment<3>(beam::kNodeDofs * i);
    CHECK(f[beam::kNodeDofs * i + 6] == 0.0);  // no bimoment
  }
  for (const auto& Fp : F) {
    total += Fp;
    scale += Fp.norm();
  }
  const double ef = (total_nodal - total).norm() / total.norm();
  std::printf("transfer: total force relative error %.2e (|F| %.3e, sum |F_p| %.3e)\n", ef,
              total.norm(), scale);
  CHECK(ef < 1e-12);

  for (int k = 0; k < 3; ++k) {
    const Vec3 O = Vec3(0.05, 0.15, 0.0) + random_vec(g, 0.5);
    Vec3 m_nodal = Vec3::Zero(), m = Vec3::Zero();
    for (int i = 0; i < kNodes; ++i)
      m_nodal += f.segment<3>(beam::kNodeDofs * i + 3) +
                 (x[i] - O).cross(Vec3(f.segment<3>(beam::kNodeDofs * i)));
    for (std::size_t q = 0; q < P.size(); ++q) m += (p[q] - O).cross(F[q]);
    const double em = (m_nodal - m).norm() / m.norm();
    std::printf("transfer: total moment about point %d relative error %.2e (|M| %.3e)\n", k, em,
                m.norm());
    CHECK(em < 1e-12);
  }
}

TEST_CASE("transfer: a point load is split linearly between its element's nodes", "[unit]") {
  const std::vector<Vec3> X = straight_beam();
  std::vector<Vec3> x = X;
  x[3] += Vec3(0.001, 0.002, 0.01);
  x[4] += Vec3(-0.002, 0.0, 0.015);
  const Vec3 xp(0.09, 0.1, 0.004), F(0.3, -0.2, 2.0);
  const Eigen::VectorXd f = coupling::nodal_loads(x, {Station{3, 0.25}}, {xp}, {F});
  for (int i = 0; i < kNodes; ++i) {
    const Eigen::Matrix<double, 7, 1> fi = f.segment<7>(beam::kNodeDofs * i);
    if (i == 3) {
      CHECK((fi.head<3>() - 0.75 * F).norm() < 1e-15);
      CHECK((fi.segment<3>(3) - 0.75 * (xp - x[3]).cross(F)).norm() < 1e-15);
    } else if (i == 4) {
      CHECK((fi.head<3>() - 0.25 * F).norm() < 1e-15);
      CHECK((fi.segment<3>(3) - 0.25 * (xp - x[4]).cross(F)).norm() < 1e-15);
    } else {
      CHECK(fi.norm() == 0.0);
    }
    CHECK(fi[6] == 0.0);
  }
}

TEST_CASE("transfer: a rigid motion of the beam moves the wall rigidly", "[unit]") {
  std::mt19937 g(5);
  const std::vector<Vec3> X = straight_beam();
  const std::vector<Vec3> P = wing_points(g, 2000);
  const std::vector<Station> st = coupling::stations_of(X, P);

  SECTION("arbitrary rigid motion c + Q X") {
    const Mat3 Q = beam::exp_so3(0.7 * random_vec(g, 1.0).normalized());  // 40 degrees
    const Vec3 c = random_vec(g, 0.2);
    std::vector<Vec3> x(kNodes);
    std::vector<Mat3> R(kNodes, Q);
    for (int i = 0; i < kNodes; ++i) x[i] = c + Q * X[i];
    std::vector<Vec3> expected(P.size());
    for (std::size_t q = 0; q < P.size(); ++q) expected[q] = c + Q * P[q];
    const double e = max_dist(coupling::follow_sections(X, x, R, st, P), expected) / kSpan;
    std::printf("transfer: rigid motion of the wall, max error / span %.2e\n", e);
    CHECK(e < 1e-12);
  }

  SECTION("the prescribed plunge and pitch") {
    const mesh::RigidMotion m = mesh::quarter_chord_motion(kChord, 0.02, 5.0, 0.4, 0.3);
    const double t = 0.037;
    const Mat3 Rm = rotation_of(m.rotation(t));
    std::vector<Vec3> x(kNodes);
    std::vector<Mat3> R(kNodes, Rm);
    for (int i = 0; i < kNodes; ++i) {
      const auto y = m.position({X[i].x(), X[i].y(), X[i].z()}, t);
      x[i] = Vec3(y[0], y[1], y[2]);
    }
    const std::vector<Vec3> p = coupling::follow_sections(X, x, R, st, P);
    const std::vector<Vec3> d = coupling::body_frame_displacements(m, t, p, P);
    double ed = 0.0;
    for (const auto& di : d) ed = std::max(ed, di.norm() / kSpan);
    const Eigen::VectorXd v = coupling::beam_interface_vector(m, t, kSpan, X, x, R);
    std::printf(
        "transfer: prescribed motion: body-frame displacement / span %.2e, "
        "interface vector %.2e\n",
        ed, v.lpNorm<Eigen::Infinity>());
    CHECK(ed < 1e-12);
    CHECK(v.size() == coupling::kInterfaceNodeDofs * kNodes);
    CHECK(v.lpNorm<Eigen::Infinity>() < 1e-12);

    // A known body-frame displacement is recovered.
    const Vec3 Y = P[7] + Vec3(0.003, -0.001, 0.02);
    const auto y = m.position({Y.x(), Y.y(), Y.z()}, t);
    const Vec3 dk = coupling::body_frame_displacements(m, t, {Vec3(y[0], y[1], y[2])}, {P[7]})[0];
    CHECK((dk - Vec3(0.003, -0.001, 0.02)).norm() < 1e-15);

    // from_beam_interface_vector inverts beam_interface_vector, both ways round.
    std::vector<Vec3> xd(kNodes);
    std::vector<Mat3> Rd(kNodes);
    for (int i = 0; i < kNodes; ++i) {
      const auto y = m.position({X[i].x() + 0.003 * i, X[i].y(), X[i].z() + 0.002 * i * i}, t);
      xd[i] = Vec3(y[0], y[1], y[2]);
      Rd[i] = Rm * beam::exp_so3(random_vec(g, 0.3));
    }
    const Eigen::VectorXd vd = coupling::beam_interface_vector(m, t, kSpan, X, xd, Rd);
    std::vector<Vec3> xb;
    std::vector<Mat3> Rb;
    coupling::from_beam_interface_vector(m, t, kSpan, X, vd, xb, Rb);
    double ex = 0.0, er = 0.0;
    for (int i = 0; i < kNodes; ++i) {
      ex = std::max(ex, (xb[i] - xd[i]).norm() / kSpan);
      er = std::max(er, (Rb[i] - Rd[i]).norm());
    }
    Eigen::VectorXd w(coupling::kInterfaceNodeDofs * kNodes);
    for (Eigen::Index k = 0; k < w.size(); ++k) w[k] = uniform(g, -0.3, 0.3);
    coupling::from_beam_interface_vector(m, t, kSpan, X, w, xb, Rb);
    const double ev =
        (coupling::beam_interface_vector(m, t, kSpan, X, xb, Rb) - w).lpNorm<Eigen::Infinity>();
    std::printf(
        "transfer: interface vector round trip: position %.2e, rotation %.2e, "
        "vector %.2e\n",
        ex, er, ev);
    CHECK(ex < 1e-12);
    CHECK(er < 1e-12);
    CHECK(ev < 1e-12);
  }
}

TEST_CASE("transfer: sections between nodes follow the interpolated twist", "[unit]") {
  // Linear twist phi(y) = k y about the beam axis, on top of a rigid rotation Q and shift c:
  // R_i = Q R_y(phi_i); a point at xi follows Q R_y((1 - xi) phi_e + xi phi_{e+1}).
  const std::vector<Vec3> X = straight_beam();
  const double k = 2.5;  // rad/m: 0.75 rad tip twist
  const Mat3 Q = Eigen::AngleAxisd(0.5, Vec3(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  const Vec3 c(0.01, -0.02, 0.03);
  std::vector<Vec3> x(kNodes);
  std::vector<Mat3> R(kNodes);
  for (int i = 0; i < kNodes; ++i) {
    x[i] = c + Q * X[i];
    R[i] = Q * Eigen::AngleAxisd(k * X[i].y(), Vec3::UnitY()).toRotationMatrix();
  }
  std::vector<Vec3> P;
  std::vector<double> xi_expected;
  for (int e = 0; e + 1 < kNodes; ++e)
    for (double xi : {0.5, 0.3}) {
      P.emplace_back(0.0, (1.0 - xi) * X[e].y() + xi * X[e + 1].y(), 0.006);
      xi_expected.push_back(xi);
    }
  const std::vector<Station> st = coupling::stations_of(X, P);
  const std::vector<Vec3> p = coupling::follow_sections(X, x, R, st, P);
  double e_xi = 0.0, e_x = 0.0, e_r = 0.0;
  for (std::size_t q = 0; q < P.size(); ++q) {
    const int e = st[q].element;
    REQUIRE(e == static_cast<int>(q / 2));
    e_xi = std::max(e_xi, std::abs(st[q].xi - xi_expected[q]));
    const double xi = st[q].xi;
    const double phi = k * ((1.0 - xi) * X[e].y() + xi * X[e + 1].y());
    const Mat3 Ry = Eigen::AngleAxisd(phi, Vec3::UnitY()).toRotationMatrix();
    const Vec3 Xb = (1.0 - xi) * X[e] + xi * X[e + 1];
    e_x = std::max(e_x, (p[q] - (c + Q * (Xb + Ry * (P[q] - Xb)))).norm() / kSpan);
    e_r = std::max(e_r, (coupling::section_rotation(R, st[q]) - Q * Ry).norm());
  }
  std::printf("transfer: twist interpolation: xi %.2e, position / span %.2e, rotation %.2e\n", e_xi,
              e_x, e_r);
  CHECK(e_xi < 1e-14);
  CHECK(e_x < 1e-12);
  CHECK(e_r < 1e-12);
}

TEST_CASE("transfer: stations of nodes, of points beyond the ends", "[unit]") {
  std::mt19937 g(11);
  const int last = kNodes - 2;
  SECTION("a curved beam: points at the nodes") {
    std::vector<Vec3> X = straight_beam();
    for (auto& Xi : X) Xi += Vec3(uniform(g, -0.004, 0.004), 0.0, uniform(g, -0.004, 0.004));
    const std::vector<Station> st = coupling::stations_of(X, X);
    for (int i = 0; i < kNodes; ++i) {
      INFO("node " << i << ": element " << st[i].element << " xi " << st[i].xi);
      CHECK((st[i].xi == 0.0 || st[i].xi == 1.0));
      CHECK(st[i].element + st[i].xi == i);
    }
  }
  SECTION("a straight beam: points off the axis, within and beyond the span") {
    const std::vector<Vec3> X = straight_beam();
    std::vector<Vec3> P;
    for (int i = 0; i < kNodes; ++i) P.push_back(X[i] + Vec3(0.04, 0.0, -0.003));
    const std::vector<Station> st = coupling::stations_of(X, P);
    for (int i = 0; i < kNodes; ++i) {
      CHECK(std::abs(st[i].element + st[i].xi - i) < 1e-14);
      CHECK((std::abs(st[i].xi) < 1e-14 || std::abs(st[i].xi - 1.0) < 1e-14));
    }
    const std::vector<Station> ends =
        coupling::stations_of(X, {Vec3(0.0, kSpan + 0.01, 0.002), Vec3(0.1, kSpan + 0.2, -0.01),
                                  Vec3(0.07, -0.01, 0.0), Vec3(0.02, 0.0725, 0.0)});
    CHECK(ends[0].element == last);
    CHECK(ends[0].xi == 1.0);
    CHECK(ends[1].element == last);
    CHECK(ends[1].xi == 1.0);
    CHECK(ends[2].element == 0);
    CHECK(ends[2].xi == 0.0);
    CHECK(ends[3].element == 2);
    CHECK(std::abs(ends[3].xi - 0.4166666666666667) < 1e-14);  // 0.0725 = 0.03 (2 + 5/12)
  }
}

TEST_CASE("transfer: flatten and unflatten are inverse", "[unit]") {
  const std::vector<Vec3> a = {Vec3(1.0, 2.0, 3.0), Vec3(-4.0, 5.5, 6.25)};
  const Eigen::VectorXd f = coupling::flatten(a);
  REQUIRE(f.size() == 6);
  CHECK(f[4] == 5.5);
  const std::vector<Vec3> b = coupling::unflatten(f);
  REQUIRE(b.size() == 2);
  CHECK(b[1] == a[1]);
  CHECK(b[0] == a[0]);
}

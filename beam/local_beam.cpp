#include "beam/local_beam.hpp"

#include <array>
#include <cmath>

namespace flapwing::beam {

namespace {
using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;
using Mat2 = Eigen::Matrix2d;
using Vec2 = Eigen::Vector2d;

constexpr std::array<int, 4> kTwist = {1, 7, 4, 8};  // theta1x, alpha1, theta2x, alpha2
constexpr std::array<int, 2> kBendY = {2, 5};
constexpr std::array<int, 2> kBendZ = {3, 6};

// int_0^1 N_i' N_j' dxi for the end-rotation shapes N1 = xi(1-xi)^2, N2 = xi^2(xi-1).
Mat2 rotation_membrane_matrix() {
  Mat2 C;
  C << 2.0 / 15.0, -1.0 / 30.0, -1.0 / 30.0, 2.0 / 15.0;
  return C;
}

// int phi'^2 dx for the Hermite twist (theta1, alpha1, theta2, alpha2).
Mat4 twist_rate_matrix(double l) {
  Mat4 G;
  G << 36, 3 * l, -36, 3 * l, 3 * l, 4 * l * l, -3 * l, -l * l, -36, -3 * l, 36, -3 * l, 3 * l,
      -l * l, -3 * l, 4 * l * l;
  return G / (30.0 * l);
}

// int phi''^2 dx for the same interpolation.
Mat4 warping_matrix(double l) {
  Mat4 W;
  W << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l, 6 * l,
      2 * l * l, -6 * l, 4 * l * l;
  return W / (l * l * l);
}

// phi'(xi) as a row acting on (theta1, alpha1, theta2, alpha2).
Vec4 twist_rate_row(double xi, double l) {
  const double h1 = (-6.0 * xi + 6.0 * xi * xi) / l;
  const double n1 = 1.0 - 4.0 * xi + 3.0 * xi * xi;
  const double n2 = 3.0 * xi * xi - 2.0 * xi;
  return Vec4(h1, n1, -h1, n2);
}

// 5-point Gauss-Legendre on [0, 1]: exact for the degree-8 integrand phi'^4.
constexpr std::array<double, 5> kGx = {0.04691007703066800, 0.23076534494715845, 0.5,
                                       0.76923465505284155, 0.95308992296933200};
constexpr std::array<double, 5> kGw = {0.11846344252809454, 0.23931433524968324,
                                       0.28444444444444444, 0.23931433524968324,
                                       0.11846344252809454};
}  // namespace

LocalBeam::LocalBeam(const Section& s, double l0)
    : l0_(l0),
      EA_(s.E * s.A),
      EIy_(s.E * s.Iy),
      EIz_(s.E * s.Iz),
      GJ_(s.G * s.J),
      EIw_(s.E * s.Iw),
      EIp_(s.E * s.polar()),
      EIrr_(s.E * s.Irr) {
  Ip_over_A_ = s.polar() / s.A;
  // Constant quadratic part by 3-point Gauss (exact: the curvature rows are linear in xi).
  const double l = l0, r = std::sqrt(15.0) / 10.0;
  const double gx[3] = {0.5 - r, 0.5, 0.5 + r}, gw[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  for (int g = 0; g < 3; ++g) {
    const double xi = gx[g], n1 = 6.0 * xi - 4.0, n2 = 6.0 * xi - 2.0;  // N1'', N2''
    const double h1 = (12.0 * xi - 6.0) / (l * l);                      // H1'' / l^2
    Vec9 kz = Vec9::Zero(), ky = Vec9::Zero(), p2 = Vec9::Zero();
    kz[3] = n1 / l;  // v''
    kz[6] = n2 / l;
    ky[2] = -n1 / l;  // w''
    ky[5] = -n2 / l;
    p2[1] = h1;  // phi''
    p2[4] = -h1;
    p2[7] = n1 / l;
    p2[8] = n2 / l;
    const Vec9 bz = kz - s.zs * p2, by = ky + s.ys * p2, ax = s.yc * kz + s.zc * ky;
    Kq_ += gw[g] * l *
           (EIz_ * bz * bz.transpose() + EIy_ * by * by.transpose() + EA_ * ax * ax.transpose());
  }
  // St Venant torsion and the shear-centre part of the warping term (p2 p2^T) done exactly.
  const Mat4 Kt = GJ_ * twist_rate_matrix(l);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) Kq_(kTwist[i], kTwist[j]) += Kt(i, j);
  const Mat4 Kw = EIw_ * warping_matrix(l);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) Kq_(kTwist[i], kTwist[j]) += Kw(i, j);
  // int (yc v'' + zc w'') dx = yc (th2z - th1z) + zc (th1y - th2y).
  gc_[3] = -s.yc;
  gc_[6] = s.yc;
  gc_[2] = s.zc;
  gc_[5] = -s.zc;
}

Mat9 LocalBeam::stress_stiffness(double N) const {
  Mat9 K = Mat9::Zero();
  const Mat2 C = rotation_membrane_matrix();
  const Mat4 Gt = twist_rate_matrix(l0_);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      K(kBendY[i], kBendY[j]) = N * l0_ * C(i, j);
      K(kBendZ[i], kBendZ[j]) = N * l0_ * C(i, j);
    }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) K(kTwist[i], kTwist[j]) = N * Ip_over_A_ * Gt(i, j);
  return K;
}

double LocalBeam::evaluate(const Vec9& q, Vec9* f, Mat9* K) const {
  const double l = l0_;
  const Mat2 C = rotation_membrane_matrix();
  const Vec2 ty(q[kBendY[0]], q[kBendY[1]]), tz(q[kBendZ[0]], q[kBendZ[1]]);
  Vec4 tw;
  for (int i = 0; i < 4; ++i) tw[i] = q[kTwist[i]];

  // Averaged membrane strain and its derivatives.
  const Vec2 Cty = C * ty, Ctz = C * tz;
  const double eps = q[0] / l + 0.5 * (ty.dot(Cty) + tz.dot(Ctz));
  Vec9 de = Vec9::Zero();
  de[0] = 1.0 / l;
  for (int i = 0; i < 2; ++i) {
    de[kBendY[i]] = Cty[i];
    de[kBendZ[i]] = Ctz[i];
  }
  // Twist-rate integral s = int phi'^2 dx and its gradient.
  const Mat4 Gt = twist_rate_matrix(l);
  const Vec4 Gtw = Gt * tw;
  const double s = tw.dot(Gtw);
  Vec9 ds = Vec9::Zero();
  for (int i = 0; i < 4; ++i) ds[kTwist[i]] = 2.0 * Gtw[i];
  // Wagner phi'^4 term by Gauss quadrature.
  double p4 = 0.0;
  Vec4 g4 = Vec4::Zero();
  Mat4 h4 = Mat4::Zero();
  if (EIrr_ > 0.0) {
    for (int g = 0; g < 5; ++g) {
      const Vec4 d = twist_rate_row(kGx[g], l);
      const double r = d.dot(tw), w = kGw[g] * l * EIrr_ / 8.0;
      p4 += w * r * r * r * r;
      g4 += 4.0 * w * r * r * r * d;
      h4 += 12.0 * w * r * r * d * d.transpose();
    }
  }
  const double gq = gc_.dot(q);
  const Vec9 Kqq = Kq_ * q;
  const double energy =
      0.5 * EA_ * l * eps * eps - EA_ * eps * gq + 0.5 * q.dot(Kqq) + 0.5 * EIp_ * eps * s + p4;
  // Multiplier of d(eps): the axial force times l.
  const double m = EA_ * l * eps - EA_ * gq + 0.5 * EIp_ * s;
  if (f) {
    *f = m * de - EA_ * eps * gc_ + Kqq + 0.5 * EIp_ * eps * ds;
    for (int i = 0; i < 4; ++i) (*f)[kTwist[i]] += g4[i];
  }
  if (K) {
    *K = EA_ * l * de * de.transpose() - EA_ * (de * gc_.transpose() + gc_ * de.transpose()) +
         0.5 * EIp_ * (de * ds.transpose() + ds * de.transpose()) + Kq_;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        (*K)(kBendY[i], kBendY[j]) += m * C(i, j);  // Hessian of eps times m
        (*K)(kBendZ[i], kBendZ[j]) += m * C(i, j);
      }
    const Mat4 Ktt = EIp_ * eps * Gt + h4;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) (*K)(kTwist[i], kTwist[j]) += Ktt(i, j);
  }
  return energy;
}

Mat9 LocalBeam::linear_stiffness() const {
  Mat9 K;
  evaluate(Vec9::Zero(), nullptr, &K);
  return K;
}

}  // namespace flapwing::beam

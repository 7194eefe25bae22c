#include "beam/section.hpp"

#include <cmath>
#include <sstream>

#include "mesh/error.hpp"

namespace flapwing::beam {

void Section::set_poisson(double nu) {
  if (!(nu > -1.0 && nu < 0.5)) {
    std::ostringstream s;
    s << "section: nu = " << nu << " must lie in (-1, 0.5)";
    throw InputError(s.str());
  }
  G = E / (2.0 * (1.0 + nu));
}

void Section::validate(const std::string& prefix) const {
  auto positive = [&](const char* key, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      std::ostringstream s;
      s << prefix << key << " = " << v << " must be positive";
      throw InputError(s.str());
    }
  };
  auto non_negative = [&](const char* key, double v) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      std::ostringstream s;
      s << prefix << key << " = " << v << " must not be negative";
      throw InputError(s.str());
    }
  };
  positive("E", E);
  positive("G", G);
  non_negative("rho", rho);
  positive("A", A);
  positive("Iy", Iy);
  positive("Iz", Iz);
  positive("J", J);
  non_negative("Iw", Iw);
  non_negative("Ip", Ip);
  non_negative("Irr", Irr);
  for (auto [key, v] : {std::pair{"yc", yc}, {"zc", zc}, {"ys", ys}, {"zs", zs}})
    if (!std::isfinite(v)) {
      std::ostringstream m;
      m << prefix << key << " = " << v << " must be finite";
      throw InputError(m.str());
    }
}

Section thin_rectangle(double b, double t) {
  FLAPWING_ASSERT(b > 0.0 && t > 0.0 && t <= b);
  Section s;
  s.A = b * t;
  s.Iy = b * t * t * t / 12.0;
  s.Iz = t * b * b * b / 12.0;
  const double r = t / b;
  s.J = b * t * t * t * (1.0 / 3.0 - 0.21 * r * (1.0 - r * r * r * r / 12.0));
  s.Iw = b * b * b * t * t * t / 144.0;
  // int (y^2 + z^2)^2 dA over the rectangle.
  s.Irr = t * std::pow(b, 5) / 80.0 + b * std::pow(t, 5) / 80.0 +
          2.0 * (b * b * b / 12.0) * (t * t * t / 12.0);
  return s;
}

namespace {
// NACA 4-digit half thickness / (tau c) at x/c = xi (Abbott & von Doenhoff 1959, eq. 6.2).
double naca_half_thickness(double xi) {
  return 5.0 * (0.2969 * std::sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi + 0.2843 * xi * xi * xi -
                0.1015 * xi * xi * xi * xi);
}
}  // namespace

Section naca00xx(double c, double tau) {
  FLAPWING_ASSERT(c > 0.0 && tau > 0.0 && tau < 0.5);
  // Integrate in s with xi = s^2 (removes the sqrt singularity), composite Simpson.
  const int n = 2000;
  double a0 = 0, a1 = 0, a2 = 0, i3 = 0;
  for (int k = 0; k <= n; ++k) {
    const double s = double(k) / n;
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    const double xi = s * s, dxi = 2.0 * s;  // dxi/ds
    const double yt = tau * c * naca_half_thickness(xi);
    const double x = xi * c;
    const double f = w * dxi * c / (3.0 * n);  // weight of dx
    a0 += f * 2.0 * yt;
    a1 += f * 2.0 * yt * x;
    a2 += f * 2.0 * yt * x * x;
    i3 += f * yt * yt * yt;
  }
  Section s;
  s.A = a0;
  const double xc = a1 / a0;
  s.Iz = a2 - a0 * xc * xc;  // chordwise bending (about the thickness axis z)
  s.Iy = 2.0 * i3 / 3.0;     // flapwise bending: int (2 yt)^3 / 12 dx
  s.J = 8.0 * i3 / 3.0;      // thin profile: (1/3) int (2 yt)^3 dx
  // Thin solid profile (straight mid-line along the chord): each chordwise strip bends as a
  // plate strip, so the transverse shear is shared as t^3 and the shear centre lies at
  // x_s = int x t^3 dx / int t^3 dx; the warping is the secondary (through-thickness) one,
  // omega = -(x - x_s) z, Iw = int (x - x_s)^2 t^3 / 12 dx (Vlasov 1961, ch. 1; for constant t
  // this is the rectangle's b^3 t^3 / 144).
  double m1 = 0.0, m2 = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double sk = double(k) / n;
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    const double xi = sk * sk, x = xi * c;
    const double t3 = std::pow(2.0 * tau * c * naca_half_thickness(xi), 3);
    const double f = w * 2.0 * sk * c / (3.0 * n);
    m1 += f * t3 * x;
    m2 += f * t3 * x * x;
  }
  const double t3_int = 8.0 * i3, xs = m1 / t3_int;
  s.Iw = (m2 - t3_int * xs * xs) / 12.0;
  s.ys = xs - xc;  // local y from the leading edge towards the trailing edge
  // int r^4 dA ~ int (x - xc)^4 2 yt dx (the chordwise extent dominates), second pass.
  {
    double m4 = 0;
    for (int k = 0; k <= n; ++k) {
      const double sk = double(k) / n;
      const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      const double xi = sk * sk;
      const double yt = tau * c * naca_half_thickness(xi);
      const double d = xi * c - xc;
      m4 += w * 2.0 * sk * c / (3.0 * n) * 2.0 * yt * d * d * d * d;
    }
    s.Irr = m4;
  }
  return s;
}

Section i_section(double h, double b, double tf, double tw) {
  FLAPWING_ASSERT(h > 0 && b > 0 && tf > 0 && tw > 0);
  Section s;
  s.A = 2.0 * b * tf + h * tw;
  s.Iy = tw * h * h * h / 12.0 + 2.0 * b * tf * (h * h / 4.0) + 2.0 * b * tf * tf * tf / 12.0;
  s.Iz = 2.0 * tf * b * b * b / 12.0 + h * tw * tw * tw / 12.0;
  s.J = (2.0 * b * tf * tf * tf + h * tw * tw * tw) / 3.0;
  s.Iw = tf * b * b * b * h * h / 24.0;
  // thin-walled int r^4 dA: flanges (y in [-b/2, b/2], z = +-h/2) and web (y = 0).
  const double hf = h / 2.0;
  const double flange =
      2.0 * tf * (std::pow(b, 5) / 80.0 + 2.0 * hf * hf * b * b * b / 12.0 + std::pow(hf, 4) * b);
  const double web = tw * std::pow(h, 5) / 80.0;
  s.Irr = flange + web;
  return s;
}

Section thin_walled_box(double b, double h, double tf, double tw) {
  FLAPWING_ASSERT(b > 0 && h > 0 && tf > 0 && tw > 0);
  Section s;
  s.A = 2.0 * (b * tf + h * tw);
  s.Iy = tw * h * h * h / 6.0 + b * tf * h * h / 2.0;
  s.Iz = tf * b * b * b / 6.0 + h * tw * b * b / 2.0;
  s.J = 2.0 * b * b * h * h * tf * tw / (b * tw + h * tf);
  // Sectorial coordinate, corrected by the Bredt shear flow psi = 2 A_m / oint ds/t, is linear
  // on each half wall, zero at the wall mid-points and omega_c = (b h/4)(h tf - b tw)/(b tw + h tf)
  // at the corners, so Iw = oint omega^2 t ds = (2/3) omega_c^2 (b tf + h tw).
  const double wc = 0.25 * b * h * (h * tf - b * tw) / (b * tw + h * tf);
  s.Iw = 2.0 / 3.0 * wc * wc * (b * tf + h * tw);
  const double bf = b / 2.0, hw = h / 2.0;
  s.Irr =
      2.0 * tf * (std::pow(b, 5) / 80.0 + 2.0 * hw * hw * b * b * b / 12.0 + std::pow(hw, 4) * b) +
      2.0 * tw * (std::pow(h, 5) / 80.0 + 2.0 * bf * bf * h * h * h / 12.0 + std::pow(bf, 4) * h);
  return s;
}

}  // namespace flapwing::beam

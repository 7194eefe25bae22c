// Section helpers against closed forms and independent integrations.
#include <catch2/catch.hpp>
#include <cmath>

#include "beam/section.hpp"
#include "mesh/error.hpp"

using namespace flapwing::beam;

TEST_CASE("thin rectangle: the paper's plate and Timoshenko's torsion table", "[beam][unit]") {
  const Section p = thin_rectangle(0.1, 0.001);
  CHECK(p.A == Approx(1e-4).epsilon(1e-12));
  CHECK(p.Iy == Approx(0.1 * 1e-9 / 12.0).epsilon(1e-12));    // b t^3 / 12 (flapwise)
  CHECK(p.Iz == Approx(0.001 * 1e-3 / 12.0).epsilon(1e-12));  // t b^3 / 12
  // Timoshenko & Goodier (1970), table of k1 in J = k1 b t^3: b/t = 1: 0.141, 2: 0.229,
  // 10: 0.312, infinity: 1/3.
  for (auto [ratio, k1] : {std::pair{1.0, 0.141}, {2.0, 0.229}, {10.0, 0.312}}) {
    const Section s = thin_rectangle(ratio, 1.0);
    INFO("b/t = " << ratio);
    CHECK(s.J / ratio == Approx(k1).epsilon(5e-3));
  }
  CHECK(p.J / (0.1 * 1e-9) == Approx(1.0 / 3.0).epsilon(1e-2));
  CHECK(p.Iw == Approx(1e-3 * 1e-9 / 144.0).epsilon(1e-12));  // b^3 t^3 / 144
}

TEST_CASE("NACA 00xx area matches the integral of the thickness polynomial", "[beam][unit]") {
  // A = 2 int_0^c y_t dx = 10 tau c^2 [0.2969 (2/3) - 0.1260/2 - 0.3516/3 + 0.2843/4 - 0.1015/5]
  const double tau = 0.12, c = 0.1;
  const double exact =
      10.0 * tau * c * c *
      (0.2969 * 2.0 / 3.0 - 0.1260 / 2.0 - 0.3516 / 3.0 + 0.2843 / 4.0 - 0.1015 / 5.0);
  const Section s = naca00xx(c, tau);
  CHECK(s.A == Approx(exact).epsilon(1e-6));
  CHECK(s.A == Approx(0.6851 * tau * c * c).epsilon(1e-3));
  // Flapwise second moment below that of the enclosing c x tau c rectangle, and far below the
  // chordwise one (ratio ~ (c / t)^2 / 2).
  CHECK(s.Iy < c * std::pow(tau * c, 3) / 12.0);
  CHECK(s.Iz > 30.0 * s.Iy);
  CHECK(s.J == Approx(4.0 * s.Iy).epsilon(1e-12));  // thin profile: J = (1/3) int t^3 ds
}

TEST_CASE("NACA 00xx shear centre and warping constant of the thin profile", "[beam][unit]") {
  // Thin solid profile (Vlasov 1961, ch. 1; the strip of constant thickness gives the
  // rectangle's b^3 t^3 / 144): x_s = int x t^3 / int t^3, Iw = int (x - x_s)^2 t^3 / 12 dx,
  // here against an independent midpoint rule in x (2e5 cells; the sqrt(x) nose converges as
  // h^1.5), tolerance 1e-4.
  const double c = 0.1, tau = 0.12;
  const Section s = naca00xx(c, tau);
  auto t = [&](double x) {
    const double xi = x / c;
    return 2.0 * 5.0 * tau * c *
           (0.2969 * std::sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi + 0.2843 * xi * xi * xi -
            0.1015 * xi * xi * xi * xi);
  };
  const int n = 200000;
  double a0 = 0, a1 = 0, b0 = 0, b1 = 0, b2 = 0;
  for (int k = 0; k < n; ++k) {
    const double x = (k + 0.5) * c / n, dx = c / n, t3 = std::pow(t(x), 3);
    a0 += t(x) * dx;
    a1 += t(x) * x * dx;
    b0 += t3 * dx;
    b1 += t3 * x * dx;
    b2 += t3 * x * x * dx;
  }
  const double xc = a1 / a0, xs = b1 / b0, Iw = (b2 - b0 * xs * xs) / 12.0;
  INFO("x_c / c = " << xc / c << ", x_s / c = " << xs / c << ", Iw = " << s.Iw << " vs " << Iw);
  CHECK(s.ys == Approx(xs - xc).epsilon(1e-4));
  CHECK(s.Iw == Approx(Iw).epsilon(1e-4));
  CHECK(xs < xc);  // the thick nose carries the shear: the shear centre is ahead
  // Below the warping constant of the enclosing rectangle c x (tau c).
  CHECK(s.Iw < std::pow(c, 3) * std::pow(tau * c, 3) / 144.0);
}

TEST_CASE("I-section and box warping constants", "[beam][unit]") {
  const double h = 0.3, b = 0.15, tf = 0.01, tw = 0.007;
  const Section I = i_section(h, b, tf, tw);
  // Independent integration of the sectorial coordinate omega = y h/2 on the flanges.
  double iw = 0.0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const double y = -b / 2 + b * (k + 0.5) / n;
    iw += 2.0 * std::pow(y * h / 2.0, 2) * tf * b / n;
  }
  CHECK(I.Iw == Approx(iw).epsilon(1e-6));
  CHECK(I.J == Approx((2 * b * tf * tf * tf + h * tw * tw * tw) / 3.0).epsilon(1e-12));
  CHECK(I.Iy ==
        Approx(tw * h * h * h / 12 + 2 * b * tf * (h * h / 4 + tf * tf / 12)).epsilon(1e-12));
  // Uniform-thickness rectangular box: Bredt J = 2 b^2 h^2 t / (b + h) and the closed-section
  // warping constant Iw = b^2 h^2 t (b - h)^2 / (24 (b + h)) (e.g. Kollbrunner & Basler 1969).
  const double B = 0.4, H = 0.2, t = 0.01;
  const Section box = thin_walled_box(B, H, t, t);
  CHECK(box.J == Approx(2 * B * B * H * H * t / (B + H)).epsilon(1e-12));
  CHECK(box.Iw == Approx(B * B * H * H * t * std::pow(B - H, 2) / (24 * (B + H))).epsilon(1e-12));
  CHECK(thin_walled_box(0.3, 0.3, 0.01, 0.01).Iw == Approx(0.0).margin(1e-20));
}

TEST_CASE("section validation names the offending key", "[beam][unit]") {
  Section s = thin_rectangle(0.1, 0.001);
  s.E = 210e9;
  s.set_poisson(0.3);
  REQUIRE_NOTHROW(s.validate());
  s.J = -1.0;
  CHECK_THROWS_WITH(s.validate("wing.section."),
                    Catch::Contains("wing.section.J = -1 must be positive"));
  CHECK_THROWS_AS(s.set_poisson(0.7), flapwing::InputError);
}

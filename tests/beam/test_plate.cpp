// The paper's plate (section 4, Fig. 6): 0.3 x 0.1 x 0.001 m steel cantilever, root plunging
// as z0 cos(2 pi f t). With a small z0 the steady tip/root amplitude ratio must equal the
// Euler-Bernoulli base-excitation solution within 1 %.
#include <catch2/catch.hpp>
#include <cmath>

#include "beam/hht.hpp"

using namespace flapwing::beam;

namespace {
// Steady response w(x, t) = z0 W(x) cos(omega t) of a uniform Euler-Bernoulli cantilever whose
// root moves as z0 cos(omega t): W'''' = beta^4 W, beta^4 = rho A omega^2 / EI, with W(0) = 1,
// W'(0) = 0, W''(L) = W'''(L) = 0 (e.g. Meirovitch, Fundamentals of Vibrations, 2001, ch. 8).
// W = A cosh bx + B sinh bx + (1 - A) cos bx - B sin bx; the tip conditions give
//   A (ch + c) + B (sh + s) = c,   A (sh - s) + B (ch + c) = -s   (at bL).
struct BaseExcitation {
  double beta, A, B;
  BaseExcitation(double EI, double rhoA, double omega, double L) {
    beta = std::pow(rhoA * omega * omega / EI, 0.25);
    const double x = beta * L, ch = std::cosh(x), sh = std::sinh(x), c = std::cos(x),
                 s = std::sin(x);
    const double a11 = ch + c, a12 = sh + s, a21 = sh - s, a22 = ch + c;
    const double det = a11 * a22 - a12 * a21;
    A = (c * a22 - a12 * (-s)) / det;
    B = (a11 * (-s) - a21 * c) / det;
  }
  double W(double x) const {
    const double b = beta * x;
    return A * std::cosh(b) + B * std::sinh(b) + (1 - A) * std::cos(b) - B * std::sin(b);
  }
  double dW(double x) const {
    const double b = beta * x;
    return beta * (A * std::sinh(b) + B * std::cosh(b) - (1 - A) * std::sin(b) - B * std::cos(b));
  }
};

Section plate_section() {
  Section s = thin_rectangle(0.1, 0.001);
  s.E = 210e9;
  s.set_poisson(0.3);
  s.rho = 7800.0;
  return s;
}

// Max |tip z| / z0 over two forcing periods, started on the closed-form steady state.
double simulated_ratio(double f, int elements) {
  const Section s = plate_section();
  const double L = 0.3, z0 = 1e-5, omega = 2 * M_PI * f;
  const BaseExcitation exact(s.E * s.Iy, s.rho * s.A, omega, L);
  Structure st;
  for (int i = 0; i <= elements; ++i) st.add_node(Vec3(L * i / elements, 0.0, 0.0));
  for (int i = 0; i < elements; ++i) st.add_element(i, i + 1, s, Vec3(0.0, 1.0, 0.0));
  BeamState s0 = st.initial_state();
  for (int i = 0; i <= elements; ++i) {
    const double x = st.initial_position(i).x();
    s0.x[i].z() = z0 * exact.W(x);
    s0.R[i] = exp_so3(Vec3(0.0, -z0 * exact.dW(x), 0.0));  // theta_y = -dw/dx
  }
  HhtOptions opt;
  opt.alpha = 0.0;
  opt.tolerance = 1e-10;
  HhtAlpha hht(st, opt);
  RootMotion m;
  m.z0 = z0;
  m.frequency = f;
  hht.set_root_motion(m, {0});
  hht.initialize(s0);
  const int steps = 400;
  double peak = 0.0;
  for (int k = 0; k < 2 * steps; ++k) {
    hht.step(1.0 / (f * steps));
    peak = std::max(peak, std::abs(hht.current().x[elements].z()));
  }
  return peak / z0;
}
}  // namespace

TEST_CASE("closed-form base excitation reproduces the reference ratios", "[beam][verification]") {
  // beam_benchmarks.md item 6: 1.0586 at 1.78 Hz, 7.659 at 8.382 Hz (0.9 f1).
  const Section s = plate_section();
  const double EI = s.E * s.Iy, rhoA = s.rho * s.A;
  CHECK(BaseExcitation(EI, rhoA, 2 * M_PI * 1.78, 0.3).W(0.3) == Approx(1.0586).epsilon(2e-4));
  CHECK(BaseExcitation(EI, rhoA, 2 * M_PI * 8.382, 0.3).W(0.3) == Approx(7.659).epsilon(5e-4));
}

TEST_CASE("plate under small root plunge: steady tip/root amplitude", "[beam][verification]") {
  // 10 elements (77 DOF, as in the paper), alpha = 0, 400 steps per period, tolerance 1 %.
  const Section s = plate_section();
  const double EI = s.E * s.Iy, rhoA = s.rho * s.A;
  for (double f : {1.78, 8.382}) {
    const double ref = BaseExcitation(EI, rhoA, 2 * M_PI * f, 0.3).W(0.3);
    const double got = simulated_ratio(f, 10);
    INFO("f = " << f << " Hz: tip/root " << got << " vs closed form " << ref);
    CHECK(std::abs(got - ref) / ref < 0.01);
  }
}

TEST_CASE("floating frame (eq. 34) and absolute root motion agree", "[beam][verification]") {
  // The paper's Fig. 7 run (z0 = 0.0175 m, 1.78 Hz, 10 elements) for 0.3 s from rest, once
  // with the root moved in the inertial frame and once relative to the plunging frame with
  // the inertial load of eq. (34). The two are the same continuous problem discretised
  // differently in time (the rigid plunge is Newmark-integrated only in the first), so with
  // alpha = 0 the absolute tip paths differ by O(dt^2): below 1e-5 z0 at dt = 1 ms and ~4x
  // less at 0.5 ms. (With alpha < 0 the difference is O(alpha dt): the exact driven
  // accelerations at t_n+1 do not match HHT's shifted force evaluation; 2e-4 z0 at -0.3.)
  const Section s = plate_section();
  Structure st;
  for (int i = 0; i <= 10; ++i) st.add_node(Vec3(0.03 * i, 0.0, 0.0));
  for (int i = 0; i < 10; ++i) st.add_element(i, i + 1, s, Vec3(0.0, 1.0, 0.0));
  RootMotion m;
  m.z0 = 0.0175;
  m.frequency = 1.78;
  auto difference = [&](double dt, double* peak) {
    HhtOptions opt;
    opt.tolerance = 1e-12;
    opt.alpha = 0.0;
    HhtAlpha absolute(st, opt);
    absolute.set_root_motion(m, {0});
    absolute.initialize(rigid_frame_state(st, m, 0.0));
    opt.floating_frame = true;
    HhtAlpha floating(st, opt);
    floating.set_root_motion(m, {0});
    floating.initialize(st.initial_state());
    double worst = 0.0;
    for (int k = 0; k < static_cast<int>(std::lround(0.3 / dt)); ++k) {
      absolute.step(dt);
      floating.step(dt);
      const Vec3 a = absolute.current().x[10];
      const Vec3 f = floating.current().x[10] + floating.frame_offset();
      worst = std::max(worst, (a - f).norm());
      *peak = std::max(*peak, std::abs(floating.current().x[10].z()));
    }
    return worst;
  };
  double peak = 0.0;
  const double d1 = difference(1e-3, &peak), d2 = difference(5e-4, &peak);
  INFO("max tip difference " << d1 / m.z0 << " z0 (dt = 1 ms), " << d2 / m.z0
                             << " z0 (0.5 ms); max elastic tip deflection " << peak / m.z0
                             << " z0");
  CHECK(d1 < 1e-5 * m.z0);
  CHECK(d1 / d2 > 3.0);
  CHECK(peak > 0.05 * m.z0);  // the plate does bend relative to the frame
  // Plunge and pitch in the floating frame: tests/beam/test_frame.cpp.
}

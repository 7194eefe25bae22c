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

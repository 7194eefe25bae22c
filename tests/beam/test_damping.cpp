// Rayleigh damping in HHT-alpha: damped free vibration of the paper's plate started in its
// first bending mode against the closed form of a damped single-degree-of-freedom oscillator,
//   u(t) = A exp(-zeta w t) [cos(w_d t) + zeta / sqrt(1 - zeta^2) sin(w_d t)],
//   w_d = w sqrt(1 - zeta^2),  logarithmic decrement delta = 2 pi zeta / sqrt(1 - zeta^2),
// (Chopra, Dynamics of Structures, 4th ed. 2012, eqs. 2.2.4 and 2.2.9) with the modal damping
// ratio of C = a_M M + b_K K, zeta = a_M / (2 w) + b_K w / 2 (Chopra eq. 11.4.7; Clough &
// Penzien 1993, eq. 12-37).
#include <catch2/catch.hpp>
#include <cmath>

#include "beam/hht.hpp"
#include "beam/modal.hpp"
#include "mesh/error.hpp"

using namespace flapwing::beam;

namespace {
Section plate_section() {  // 0.1 x 0.001 m steel (beam_benchmarks.md item 6)
  Section s = thin_rectangle(0.1, 0.001);
  s.E = 210e9;
  s.set_poisson(0.3);
  s.rho = 7800.0;
  return s;
}

Structure plate(int n) {
  Structure st;
  for (int i = 0; i <= n; ++i) st.add_node(Vec3(0.3 * i / n, 0.0, 0.0));
  for (int i = 0; i < n; ++i) st.add_element(i, i + 1, plate_section(), Vec3(0.0, 1.0, 0.0));
  st.fix_all(0);
  return st;
}

struct Decay {
  double max_error = 0.0;  // max |u - u_exact| / A
  double decrement = 0.0;  // mean logarithmic decrement of successive positive peaks
  double period = 0.0;     // mean time between successive positive peaks
};

// Free vibration from the first mode with tip amplitude A (linear range), alpha = 0 (no
// numerical damping), 200 steps per period over 4 periods.
Decay free_vibration(double aM, double bK, double zeta_expected, double& omega) {
  const Structure st = plate(10);
  const Modes m = natural_modes(st, st.initial_state(), 1);
  omega = 2.0 * M_PI * m.frequency_hz[0];
  const int tip = st.nodes() - 1;
  const double A = 1e-5;
  const Eigen::VectorXd phi = m.shapes.col(0) * (A / m.shapes(kNodeDofs * tip + 2, 0));
  BeamState s0 = st.initial_state();
  s0.increment(phi);
  HhtOptions opt;
  opt.alpha = 0.0;
  opt.tolerance = 1e-10;
  opt.rayleigh_mass = aM;
  opt.rayleigh_stiffness = bK;
  HhtAlpha hht(st, opt);
  hht.initialize(s0);
  const double zeta = zeta_expected, wd = omega * std::sqrt(1.0 - zeta * zeta);
  const double T = 2.0 * M_PI / omega, dt = T / 200.0;
  Decay d;
  std::vector<double> u = {A}, t = {0.0};
  for (int k = 1; k <= 800; ++k) {
    hht.step(dt);
    const double time = hht.current().t, z = hht.current().x[tip].z();
    const double exact =
        A * std::exp(-zeta * omega * time) *
        (std::cos(wd * time) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * time));
    d.max_error = std::max(d.max_error, std::abs(z - exact) / A);
    u.push_back(z);
    t.push_back(time);
  }
  // Positive peaks by parabolic interpolation of three samples.
  std::vector<double> peak_u, peak_t;
  for (size_t k = 1; k + 1 < u.size(); ++k)
    if (u[k] > u[k - 1] && u[k] >= u[k + 1] && u[k] > 0.0) {
      const double a = 0.5 * (u[k - 1] - 2.0 * u[k] + u[k + 1]), b = 0.5 * (u[k + 1] - u[k - 1]);
      const double x = -b / (2.0 * a);
      peak_u.push_back(u[k] + b * x + a * x * x);
      peak_t.push_back(t[k] + x * dt);
    }
  REQUIRE(peak_u.size() >= 3);
  const size_t np = peak_u.size();
  d.decrement = std::log(peak_u.front() / peak_u.back()) / double(np - 1);
  d.period = (peak_t.back() - peak_t.front()) / double(np - 1);
  return d;
}
}  // namespace

TEST_CASE("Rayleigh damping: damped free vibration matches the closed form",
          "[beam][verification]") {
  const double zeta = 0.02;
  const double w1 =
      2.0 * M_PI * natural_modes(plate(10), plate(10).initial_state(), 1).frequency_hz[0];
  const double delta = 2.0 * M_PI * zeta / std::sqrt(1.0 - zeta * zeta);
  const double Td = 2.0 * M_PI / (w1 * std::sqrt(1.0 - zeta * zeta));
  struct Variant {
    const char* name;
    double aM, bK;
  };
  // Mass-proportional only, stiffness-proportional only, and half of each.
  for (const Variant& v :
       {Variant{"a_M M", 2.0 * zeta * w1, 0.0}, Variant{"b_K K", 0.0, 2.0 * zeta / w1},
        Variant{"a_M M + b_K K", zeta * w1, zeta / w1}}) {
    double omega = 0.0;
    const Decay d = free_vibration(v.aM, v.bK, zeta, omega);
    INFO(v.name << ": max |u - u_exact| / A = " << d.max_error << ", decrement " << d.decrement
                << " vs " << delta << ", period " << d.period << " vs " << Td);
    // Trapezoidal rule (alpha = 0) at 200 steps per period: phase error ~ (w h)^2 / 12 per
    // radian, 2e-3 after 4 periods. A damping ratio 5 % off moves u by 2.5 % at the end.
    CHECK(d.max_error < 5e-3);
    CHECK(std::abs(d.decrement - delta) / delta < 1e-2);
    CHECK(std::abs(d.period - Td) / Td < 1e-3);
  }
  // The undamped plate's first frequency is the Euler-Bernoulli 9.313 Hz (beam_benchmarks.md).
  CHECK(w1 / (2.0 * M_PI) == Approx(9.313).epsilon(2e-3));
}

TEST_CASE("Rayleigh damping: rigid root motion is not damped", "[beam][verification]") {
  // The plate plunging and pitching (root motion of the paper's section 5) with heavy damping
  // (zeta ~ 7 % in the first mode): the damping acts on the velocity relative to the root
  // frame, so inertial- and floating-frame runs agree (to O(dt^2) with alpha = 0, as without
  // damping; observed 3e-7 m). Damping of the absolute velocity in the inertial frame would add
  // the distributed load a_M rho A v_root, which bends the plate by ~a_M v L^4 rho A / (8 EI)
  // ~ 4e-4 m at the quarter period (v ~ 0.2 m/s; observed 3.9e-4 m with that variant).
  const Structure st = plate(8);
  RootMotion m;
  m.z0 = 0.0175;
  m.theta0 = 4.0 * M_PI / 180.0;
  m.frequency = 1.78;
  m.axis = Vec3(1.0, 0.0, 0.0);
  m.pivot = Vec3(0.0, -0.025, 0.0);
  auto run = [&](bool floating, double aM) {
    HhtOptions opt;
    opt.alpha = 0.0;
    opt.floating_frame = floating;
    opt.rayleigh_mass = aM;
    opt.rayleigh_stiffness = aM * 2e-4;
    HhtAlpha hht(st, opt);
    hht.set_root_motion(m, {0});
    hht.initialize(floating ? st.initial_state() : rigid_frame_state(st, m, 0.0));
    const double dt = 1.0 / (1.78 * 400.0);
    for (int k = 0; k < 100; ++k) hht.step(dt);  // a quarter period
    return hht.absolute(hht.current());
  };
  const BeamState a = run(false, 5.0), f = run(true, 5.0), u = run(false, 0.0);
  const int tip = st.nodes() - 1;
  INFO("inertial " << a.x[tip].transpose() << ", floating " << f.x[tip].transpose() << ", undamped "
                   << u.x[tip].transpose());
  CHECK((a.x[tip] - f.x[tip]).norm() < 2e-6);
  // The damping does act on the elastic motion started by the root (the undamped tip is
  // 1.9e-4 m away).
  CHECK((a.x[tip] - u.x[tip]).norm() > 5e-5);
}

TEST_CASE("Rayleigh damping: the iteration matrix is the derivative of the residual",
          "[beam][unit]") {
  // With damping, S = -dr/d(correction) of eq. (35) must still be exact (C held at t_n):
  // central differences after 20 steps of the plunging and pitching plate under a tip load
  // (large deflection), at the converged trial state, in the inertial frame (the rigid velocity
  // field of the root moves with the nodes) and in the floating frame. Tolerance 1e-6 relative
  // (scaled Frobenius norm, free DOFs); the damping part itself is checked to be > 1e-4 of S.
  const Structure st = plate(6);
  RootMotion m;
  m.z0 = 0.0175;
  m.theta0 = 20.0 * M_PI / 180.0;
  m.frequency = 1.78;
  m.axis = Vec3(1.0, 0.0, 0.0);
  m.pivot = Vec3(0.0, -0.025, 0.0);
  for (bool floating : {false, true}) {
    HhtOptions opt;
    opt.alpha = -0.1;
    opt.tolerance = 1e-11;
    opt.floating_frame = floating;
    opt.rayleigh_mass = 20.0;
    opt.rayleigh_stiffness = 2e-3;
    HhtAlpha hht(st, opt);
    hht.set_root_motion(m, {0});
    Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
    f[kNodeDofs * 6 + 2] = 0.5;
    f[kNodeDofs * 6 + 3] = 0.02;
    hht.set_loads(f);
    hht.initialize(floating ? st.initial_state() : rigid_frame_state(st, m, 0.0));
    const double h = 2e-3;
    for (int k = 0; k < 20; ++k) hht.step(h);
    REQUIRE(hht.solve_step(h).converged);
    const BeamState s = hht.current();
    Eigen::MatrixXd S;
    hht.step_residual(s, h, &S);
    const int n = st.dofs() - kNodeDofs;  // free: all but the driven root
    Eigen::MatrixXd Sfd(n, n), Sf(n, n);
    for (int j = 0; j < n; ++j) {
      const int dof = kNodeDofs + j;
      const double e = (dof % kNodeDofs) < 3 ? 1e-8 : 1e-7;
      Eigen::VectorXd d = Eigen::VectorXd::Zero(st.dofs());
      d[dof] = e;
      BeamState sp = s, sm = s;
      sp.increment(d);
      sm.increment(-d);
      const Eigen::VectorXd col = -(hht.step_residual(sp, h) - hht.step_residual(sm, h)) / (2 * e);
      for (int i = 0; i < n; ++i) {
        Sfd(i, j) = col[kNodeDofs + i];
        Sf(i, j) = S(kNodeDofs + i, kNodeDofs + j);
      }
    }
    // The same matrix without damping, for the size of the damping part.
    HhtOptions plain = opt;
    plain.rayleigh_mass = plain.rayleigh_stiffness = 0.0;
    HhtAlpha ref(st, plain);
    ref.set_root_motion(m, {0});
    ref.restore(hht.save());
    Eigen::MatrixXd S0;
    ref.step_residual(s, h, &S0);
    const Eigen::VectorXd w = Sfd.diagonal().cwiseAbs().cwiseSqrt().cwiseInverse();
    auto scaled = [&](const Eigen::MatrixXd& A) { return w.asDiagonal() * A * w.asDiagonal(); };
    const Eigen::MatrixXd D = Sf - S0.block(kNodeDofs, kNodeDofs, n, n);
    const double err = scaled(Sf - Sfd).norm() / scaled(Sfd).norm(),
                 part = scaled(D).norm() / scaled(Sfd).norm();
    INFO((floating ? "floating" : "inertial")
         << ": |S - S_fd| / |S_fd| = " << err << ", damping part " << part);
    CHECK(err < 1e-6);
    CHECK(part > 1e-4);
  }
}

TEST_CASE("Rayleigh coefficients must be non-negative", "[beam][unit]") {
  const Structure st = plate(2);
  HhtOptions opt;
  opt.rayleigh_mass = -1.0;
  CHECK_THROWS_AS(HhtAlpha(st, opt), flapwing::InputError);
  opt.rayleigh_mass = 0.0;
  opt.rayleigh_stiffness = std::nan("");
  CHECK_THROWS_AS(HhtAlpha(st, opt), flapwing::InputError);
}

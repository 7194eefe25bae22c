// HHT-alpha: energy conservation, second-order accuracy, numerical damping of high modes,
// checkpoint/restart and re-solving a step with new loads.
#include <catch2/catch.hpp>
#include <cmath>

#include "beam/hht.hpp"
#include "beam/modal.hpp"

using namespace flapwing::beam;

namespace {
Section steel_bar() {  // 20 x 20 mm steel bar
  Section s = thin_rectangle(0.02, 0.02);
  s.E = 210e9;
  s.set_poisson(0.3);
  s.rho = 7800.0;
  return s;
}

Structure chain(const Section& s, double L, int n) {
  Structure st;
  for (int i = 0; i <= n; ++i) st.add_node(Vec3(L * i / n, 0.0, 0.0));
  for (int i = 0; i < n; ++i) st.add_element(i, i + 1, s, Vec3(0.0, 1.0, 0.0));
  return st;
}
}  // namespace

TEST_CASE("alpha = 0: energy of a free-flying spinning beam is conserved", "[beam][verification]") {
  // No supports, no loads: T + Phi is a constant of the motion. The bar spins at 20 Hz about
  // z through its centre and vibrates in bending (first free-free mode ~107 Hz); 1000 steps
  // of 2e-5 s. Tolerance 1e-3 relative on the total energy.
  const Structure st = chain(steel_bar(), 1.0, 10);
  BeamState s = st.initial_state();
  const Vec3 omega(0.3, 0.0, 2.0 * M_PI * 20.0), centre(0.5, 0.0, 0.0);
  for (int i = 0; i < st.nodes(); ++i) {
    const double xi = st.initial_position(i).x() - 0.5;
    s.v.segment<3>(kNodeDofs * i) = omega.cross(s.x[i] - centre) + Vec3(0, 0, 2.0 * xi * xi);
    s.v.segment<3>(kNodeDofs * i + 3) = omega;
  }
  HhtOptions opt;
  opt.alpha = 0.0;
  opt.tolerance = 1e-10;
  HhtAlpha hht(st, opt);
  hht.initialize(s);
  const double E0 = hht.kinetic_energy() + hht.strain_energy();
  double worst = 0.0, max_strain = 0.0;
  for (int k = 0; k < 1000; ++k) {
    hht.step(2e-5);
    const double E = hht.kinetic_energy() + hht.strain_energy();
    worst = std::max(worst, std::abs(E - E0) / E0);
    max_strain = std::max(max_strain, hht.strain_energy());
  }
  INFO("max relative energy error " << worst << ", max strain energy " << max_strain
                                    << " J of E0 = " << E0 << " J");
  CHECK(worst < 1e-3);
  CHECK(max_strain > 1e-4 * E0);  // the bar really deforms (not a rigid spin only)
  // The spin has turned the bar by 2 pi 20 Hz * 0.02 s = 2.5 rad about z.
  const Vec3 axis = hht.current().x[10] - hht.current().x[0];
  CHECK(std::abs(std::remainder(std::atan2(axis.y(), axis.x()) - 2.0 * M_PI * 20.0 * 0.02,
                                2.0 * M_PI)) < 0.05);
}

TEST_CASE("HHT-alpha is second-order accurate in the time step", "[beam][verification]") {
  // Large-amplitude free vibration of a cantilever started with the velocity of its first
  // bending modes (smooth, so that only resolved modes matter); errors against a dt/16
  // reference must drop by ~4 when dt halves (alpha = -0.1).
  const Section s = steel_bar();
  Structure st = chain(s, 1.0, 8);
  st.fix_all(0);
  const Modes m = natural_modes(st, st.initial_state(), 2);
  const Eigen::VectorXd v0 = m.shapes.col(0) / m.shapes.col(0).cwiseAbs().maxCoeff() +
                             m.shapes.col(1) / m.shapes.col(1).cwiseAbs().maxCoeff();
  auto run = [&](int steps) {
    BeamState s0 = st.initial_state();
    s0.v = 6.0 * v0;
    HhtOptions opt;
    opt.alpha = -0.1;
    opt.tolerance = 1e-12;
    HhtAlpha hht(st, opt);
    hht.initialize(s0);
    const double T = 0.04;
    for (int k = 0; k < steps; ++k) hht.step(T / steps);
    return hht.current().x[8];
  };
  const Vec3 ref = run(640);
  const double e1 = (run(40) - ref).norm(), e2 = (run(80) - ref).norm(),
               e3 = (run(160) - ref).norm();
  INFO("tip errors " << e1 << " " << e2 << " " << e3 << " (tip moved "
                     << (ref - Vec3(1, 0, 0)).norm() << " m)");
  CHECK(e1 / e2 > 3.5);
  CHECK(e2 / e3 > 3.5);
  CHECK((ref - Vec3(1, 0, 0)).norm() > 0.05);  // large displacement (5 % of the span)
}

TEST_CASE("alpha < 0 damps the high modes and keeps the low ones", "[beam][verification]") {
  // Linear free vibration in a single mode, amplitude ratio after 40 steps. With
  // omega dt >> 1 the HHT spectral radius tends to (1 + alpha)/(1 - alpha) (Hilber et al. 1977).
  const Section s = thin_rectangle(0.1, 0.001);
  Section plate = s;
  plate.E = 210e9;
  plate.set_poisson(0.3);
  plate.rho = 7800.0;
  Structure st = chain(plate, 0.3, 10);
  st.fix_all(0);
  const Modes m = natural_modes(st, st.initial_state(), 60);
  const int high = 45;
  const double dt = 5.0 / (2 * M_PI * m.frequency_hz[high]);  // omega_high dt = 5
  auto energy_ratio = [&](int mode, double alpha) {
    BeamState s0 = st.initial_state();
    s0.v = 1e-4 * m.shapes.col(mode) / m.shapes.col(mode).cwiseAbs().maxCoeff();
    HhtOptions opt;
    opt.alpha = alpha;
    opt.tolerance = 1e-12;
    HhtAlpha hht(st, opt);
    hht.initialize(s0);
    const double E0 = hht.kinetic_energy();
    for (int k = 0; k < 40; ++k) hht.step(dt);
    return (hht.kinetic_energy() + hht.strain_energy()) / E0;
  };
  const double high_damped = energy_ratio(high, -0.3), high_free = energy_ratio(high, 0.0);
  const double low_damped = energy_ratio(0, -0.3);
  INFO("f_high = " << m.frequency_hz[high] << " Hz; energy ratios: high alpha=-0.3 " << high_damped
                   << ", high alpha=0 " << high_free << ", mode 1 alpha=-0.3 " << low_damped);
  CHECK(high_damped < 1e-6);
  CHECK(std::abs(high_free - 1.0) < 1e-6);
  CHECK(std::abs(low_damped - 1.0) < 1e-3);
}

TEST_CASE("checkpoint restore continues bit for bit; steps can be re-solved", "[beam][unit]") {
  const Section s = steel_bar();
  Structure st = chain(s, 1.0, 6);
  st.fix_all(0);
  HhtOptions opt;
  HhtAlpha hht(st, opt);
  RootMotion motion;
  motion.z0 = 0.05;
  motion.theta0 = 0.2;
  motion.frequency = 5.0;
  hht.set_root_motion(motion, {0});
  hht.initialize(rigid_frame_state(st, motion, 0.0));
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  auto load = [&](double t) {
    f[kNodeDofs * 6 + 2] = 200.0 * std::sin(40.0 * t);
    f[kNodeDofs * 6 + 3] = 20.0 * std::cos(30.0 * t);
    return f;
  };
  for (int k = 0; k < 5; ++k) {
    hht.set_loads(load(hht.time() + 1e-3));
    hht.step(1e-3);
  }
  const std::vector<double> checkpoint = hht.save();
  auto advance = [&](HhtAlpha& h) {
    for (int k = 0; k < 5; ++k) {
      h.set_loads(load(h.time() + 1e-3));
      h.step(1e-3);
    }
    return h.save();
  };
  const std::vector<double> a = advance(hht);
  HhtAlpha other(st, opt);
  other.set_root_motion(motion, {0});
  other.restore(checkpoint);
  const std::vector<double> b = advance(other);
  REQUIRE(a.size() == b.size());
  CHECK(a == b);  // exact equality of every double
  // Implicit coupling: solve with a wrong load, then re-solve with the right one.
  const std::vector<double> before = other.save();
  Eigen::VectorXd wrong = load(other.time() + 1e-3) * 3.0;
  other.set_loads(wrong);
  other.solve_step(1e-3);
  other.set_loads(load(other.time() + 1e-3));
  REQUIRE(other.solve_step(1e-3).converged);
  other.accept();
  hht.restore(before);
  hht.set_loads(load(hht.time() + 1e-3));
  hht.step(1e-3);
  CHECK((other.current().x[6] - hht.current().x[6]).norm() < 1e-12);
  CHECK_THROWS_WITH(other.restore(std::vector<double>(3, 0.0)),
                    Catch::Contains("checkpoint of size 3"));
}

TEST_CASE("dynamic Newton contracts fast near the solution", "[beam][verification]") {
  // Large-rotation dynamics (tip velocity 20 m/s, 5 kN tip load, alpha = -0.1). The iteration
  // matrix (1 + alpha) K + (M / (beta h^2) + gamma C / (beta h)) T_s^{-1} + d(M a)/dq omits only
  // the position dependence of the gyroscopic force g(v), so once r < 1e-3 each correction
  // must reduce the residual at least 100-fold (a mass-only iteration matrix without these
  // terms contracts by ~0.1 here), and every step converges to 1e-10 in at most 6 corrections.
  const Section s = steel_bar();
  Structure st = chain(s, 1.0, 6);
  st.fix_all(0);
  BeamState s0 = st.initial_state();
  for (int i = 0; i <= 6; ++i) {
    const double x = i / 6.0;
    s0.v[kNodeDofs * i + 2] = 20.0 * x * x;
    s0.v[kNodeDofs * i + 1] = 10.0 * x * x;
  }
  HhtOptions opt;
  opt.alpha = -0.1;
  opt.tolerance = 1e-10;
  HhtAlpha hht(st, opt);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  f[kNodeDofs * 6 + 2] = 5000.0;
  hht.set_loads(f);
  hht.initialize(s0);
  int pairs = 0;
  for (int k = 0; k < 20; ++k) {
    const StepReport r = hht.step(1e-3);
    CHECK(r.iterations <= 6);
    for (size_t i = 0; i + 1 < r.residuals.size(); ++i)
      if (r.residuals[i] < 1e-3 && r.residuals[i + 1] > 1e-10) {  // above the round-off floor
        INFO("step " << k << ": " << r.residuals[i] << " -> " << r.residuals[i + 1]);
        CHECK(r.residuals[i + 1] < 1e-2 * r.residuals[i]);
        ++pairs;
      }
  }
  CHECK(pairs >= 8);
}

TEST_CASE("constant (Timoshenko) mass option: same at small rotation, wrong when spinning",
          "[beam][verification]") {
  // The constant mass M_0 (initial configuration, no gyroscopic terms) is the classical
  // comparison of Le, Battini & Hjiaj (2012): it reproduces small-amplitude vibration but not
  // the energy of a spinning beam, which the co-rotated consistent inertia conserves.
  const Section s = steel_bar();
  auto tip_after = [&](bool constant, double amplitude) {
    Structure st = chain(s, 1.0, 8);
    st.fix_all(0);
    st.set_constant_mass(constant);
    BeamState s0 = st.initial_state();
    for (int i = 0; i <= 8; ++i) s0.v[kNodeDofs * i + 2] = amplitude * std::pow(i / 8.0, 2);
    HhtOptions opt;
    opt.alpha = 0.0;
    opt.tolerance = 1e-12;
    HhtAlpha hht(st, opt);
    hht.initialize(s0);
    for (int k = 0; k < 100; ++k) hht.step(2e-4);
    return hht.current().x[8].z();
  };
  const double small_c = tip_after(false, 1e-3), small_k = tip_after(true, 1e-3);
  INFO("small amplitude tip z: consistent " << small_c << ", constant " << small_k);
  CHECK(std::abs(small_c - small_k) < 1e-6 * std::abs(small_c));

  auto energy_drift = [&](bool constant) {
    Structure st = chain(s, 1.0, 10);
    st.set_constant_mass(constant);
    BeamState b = st.initial_state();
    const Vec3 omega(0.0, 0.0, 2.0 * M_PI * 20.0), centre(0.5, 0.0, 0.0);
    for (int i = 0; i < st.nodes(); ++i) {
      b.v.segment<3>(kNodeDofs * i) = omega.cross(b.x[i] - centre);
      b.v.segment<3>(kNodeDofs * i + 3) = omega;
    }
    HhtOptions opt;
    opt.alpha = 0.0;
    HhtAlpha hht(st, opt);
    hht.initialize(b);
    // True kinetic energy with the co-rotated mass, for both runs.
    Structure ref = chain(s, 1.0, 10);
    auto total = [&] {
      return ref.kinetic_energy(hht.current()) + ref.internal(hht.current(), nullptr, nullptr);
    };
    const double E0 = total();
    double worst = 0.0;
    for (int k = 0; k < 300; ++k) {
      hht.step(5e-5);
      worst = std::max(worst, std::abs(total() - E0) / E0);
    }
    return worst;
  };
  const double drift_c = energy_drift(false), drift_k = energy_drift(true);
  INFO("energy drift over 300 steps (0.3 turn): consistent " << drift_c << ", constant "
                                                             << drift_k);
  CHECK(drift_c < 1e-4);
  CHECK(drift_k > 1e-3);
  CHECK(drift_k > 20.0 * drift_c);
}

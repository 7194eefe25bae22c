// HHT-alpha: energy conservation, second-order accuracy, numerical damping of high modes,
// checkpoint/restart and re-solving a step with new loads.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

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

namespace {
// The large-rotation dynamic case of the Newton tests: a 1 m steel bar cantilever (6 elements)
// started with a tip velocity of 20 m/s out of plane and 10 m/s in plane, under a 5 kN tip
// load (alpha = -0.1).
struct WhippingCantilever {
  Structure st = chain(steel_bar(), 1.0, 6);
  Eigen::VectorXd f;
  BeamState s0;
  WhippingCantilever() {
    st.fix_all(0);
    s0 = st.initial_state();
    for (int i = 0; i <= 6; ++i) {
      const double x = i / 6.0;
      s0.v[kNodeDofs * i + 2] = 20.0 * x * x;
      s0.v[kNodeDofs * i + 1] = 10.0 * x * x;
    }
    f = Eigen::VectorXd::Zero(st.dofs());
    f[kNodeDofs * 6 + 2] = 5000.0;
  }
};
}  // namespace

TEST_CASE("HHT iteration matrix is the derivative of the residual", "[beam][unit]") {
  // S = (1 + alpha) K_G + (M / (beta h^2) + gamma C / (beta h)) T_s^{-1}(dtheta) + d f_k/dq
  // must equal -dr/d(correction) of eq. (35) (central differences, R <- exp(e) R), here at a
  // converged trial state and at a state off equilibrium, after 10 steps of large rotation.
  // Tolerance 1e-6 relative (Frobenius norm of the diagonally scaled matrix, free DOFs; observed
  // ~4e-10); the configuration dependence of g(v) alone is checked to be > 1e-5 (observed
  // ~1e-4), so that omitting it fails (the former matrix gives 1e-4).
  WhippingCantilever c;
  HhtOptions opt;
  opt.alpha = -0.1;
  opt.tolerance = 1e-10;
  HhtAlpha hht(c.st, opt);
  hht.set_loads(c.f);
  hht.initialize(c.s0);
  const double h = 5e-3;
  for (int k = 0; k < 10; ++k) hht.step(h);
  REQUIRE(hht.solve_step(h).converged);
  const BeamState solved = hht.current();
  std::vector<int> free;
  for (int i = kNodeDofs; i < c.st.dofs(); ++i) free.push_back(i);
  for (int variant = 0; variant < 2; ++variant) {
    BeamState s = solved;
    if (variant == 1) {  // away from equilibrium: a smooth perturbation of the trial state
      Eigen::VectorXd d = Eigen::VectorXd::Zero(c.st.dofs());
      for (int n = 1; n <= 6; ++n) {
        d.segment<3>(kNodeDofs * n) = Vec3(0.01, -0.02, 0.03) * n / 6.0;
        d.segment<3>(kNodeDofs * n + 3) = Vec3(0.1, 0.05, -0.08) * n / 6.0;
      }
      s.increment(d);
    }
    Eigen::MatrixXd S;
    const Eigen::VectorXd r0 = hht.step_residual(s, h, &S);
    Eigen::MatrixXd Sfd(free.size(), free.size()), Sf(free.size(), free.size());
    for (size_t j = 0; j < free.size(); ++j) {
      const double e = (free[j] % kNodeDofs) < 3 ? 1e-7 : 1e-6;
      Eigen::VectorXd d = Eigen::VectorXd::Zero(c.st.dofs());
      d[free[j]] = e;
      BeamState sp = s, sm = s;
      sp.increment(d);
      sm.increment(-d);
      const Eigen::VectorXd col = -(hht.step_residual(sp, h) - hht.step_residual(sm, h)) / (2 * e);
      for (size_t i = 0; i < free.size(); ++i) {
        Sfd(i, j) = col[free[i]];
        Sf(i, j) = S(free[i], free[j]);
      }
    }
    // The configuration dependence of the gyroscopic force at the rates of the trial state.
    BeamState rates = s;
    rates.t = hht.accepted().t + h;
    Eigen::MatrixXd Kg;
    {
      BandMatrix Kv = c.st.make_band(), K0 = c.st.make_band();
      // step_residual recomputes the rates; reproduce them through eqs. (30)-(31).
      const BeamState& s0 = hht.accepted();
      const double b = 0.25 * 1.1 * 1.1, g = 0.6;
      for (int n = 0; n < s.nodes(); ++n)
        for (int k = 0; k < kNodeDofs; ++k) {
          const int i = kNodeDofs * n + k;
          const double dq = k < 3   ? s.x[n][k] - s0.x[n][k]
                            : k < 6 ? log_so3(s.R[n] * s0.R[n].transpose())[k - 3]
                                    : s.alpha[n] - s0.alpha[n];
          rates.a[i] = (dq - h * s0.v[i] - h * h * (0.5 - b) * s0.a[i]) / (b * h * h);
          rates.v[i] = s0.v[i] + h * ((1.0 - g) * s0.a[i] + g * rates.a[i]);
        }
      for (int i = 0; i < kNodeDofs; ++i) rates.v[i] = rates.a[i] = 0.0;
      Kv.set_zero();
      K0.set_zero();
      c.st.inertia(rates, rates.v, rates.a, &Kv, 0.0, 0.0, 1.0);
      c.st.inertia(rates, Eigen::VectorXd::Zero(c.st.dofs()), rates.a, &K0, 0.0, 0.0, 1.0);
      const Eigen::MatrixXd D = Kv.to_dense() - K0.to_dense();
      Kg.resize(free.size(), free.size());
      for (size_t j = 0; j < free.size(); ++j)
        for (size_t i = 0; i < free.size(); ++i) Kg(i, j) = D(free[i], free[j]);
    }
    // Symmetric diagonal scaling D^{-1/2} S D^{-1/2}, D = |diag S_fd|, so that the axial
    // stiffness does not hide the smaller inertia terms in the norm.
    const Eigen::VectorXd w = Sfd.diagonal().cwiseAbs().cwiseSqrt().cwiseInverse();
    auto scaled = [&](const Eigen::MatrixXd& A) { return w.asDiagonal() * A * w.asDiagonal(); };
    const double err = scaled(Sf - Sfd).norm() / scaled(Sfd).norm(),
                 part = scaled(Kg).norm() / scaled(Sfd).norm();
    INFO((variant ? "off equilibrium" : "converged")
         << ": |S - S_fd| / |S_fd| = " << err << ", |d g/dq| / |S_fd| = " << part
         << ", |r| = " << r0.norm());
    CHECK(err < 1e-6);
    CHECK(part > 1e-5);
    WARN((variant ? "off equilibrium" : "converged")
         << ": |S - S_fd| / |S_fd| = " << err << ", |d g/dq| / |S_fd| = " << part);
  }
}

TEST_CASE("dynamic Newton converges quadratically", "[beam][verification]") {
  // Large-rotation dynamics (WhippingCantilever, 20 steps of 5 ms: the tip swings through
  // ~1 rad; Newton starts from q_n, first correction ~0.7). With the exact iteration matrix:
  //  * corrections d_k (free DOFs, m and rad): d_{k+1} <= C d_k^2 with C = 50 once d_k < 1e-3
  //    (observed C <= 37, ~1 in the last pair); the observed order
  //    p = log(d_{k+1}/d_k) / log(d_k/d_{k-1}) of the last triple above round-off (1e-13) is
  //    >= 1.4 in every step and its median over the steps >= 1.8 (observed 1.45-4.8, median
  //    ~2.1; the first corrections are pre-asymptotic);
  //  * relative residuals: r_{k+1} <= C r_k^2 with C = 300 once r_k < 1e-2 and r_{k+1} above
  //    the round-off floor (1e-10; observed C <= 160).
  // A linearly convergent Newton (the former matrix without the configuration dependence of
  // g, contraction ~1e-2 per correction) gives C ~ 1e-2 / d_k and p -> 1 and fails these.
  WhippingCantilever c;
  HhtOptions opt;
  opt.alpha = -0.1;
  opt.tolerance = 1e-13;
  HhtAlpha hht(c.st, opt);
  hht.set_loads(c.f);
  hht.initialize(c.s0);
  int pairs = 0, correction_pairs = 0;
  std::vector<double> orders;
  for (int k = 0; k < 20; ++k) {
    const StepReport r = hht.step(5e-3);
    std::ostringstream seq;
    for (double x : r.residuals) seq << " " << x;
    seq << "; corrections";
    for (double x : r.corrections) seq << " " << x;
    INFO("step " << k << ": residuals" << seq.str());
    const auto& q = r.residuals;
    for (size_t i = 0; i + 1 < q.size(); ++i)
      if (q[i] < 1e-2 && q[i + 1] > 1e-10) {
        CHECK(q[i + 1] <= 300.0 * q[i] * q[i]);
        ++pairs;
      }
    const auto& d = r.corrections;
    for (size_t i = 0; i + 1 < d.size(); ++i)
      if (d[i] < 1e-3 && d[i + 1] > 1e-13) {
        CHECK(d[i + 1] <= 50.0 * d[i] * d[i]);
        ++correction_pairs;
      }
    size_t last = d.size();
    while (last > 0 && d[last - 1] <= 1e-13) --last;
    REQUIRE(last >= 3);
    const double p = std::log(d[last - 1] / d[last - 2]) / std::log(d[last - 2] / d[last - 3]);
    INFO("observed order " << p);
    CHECK(p >= 1.4);
    orders.push_back(p);
  }
  std::sort(orders.begin(), orders.end());
  const double median = 0.5 * (orders[9] + orders[10]);
  WARN("observed orders of the corrections: "
       << orders.front() << " to " << orders.back() << ", median " << median << "; " << pairs
       << " residual pairs, " << correction_pairs << " correction pairs");
  CHECK(median >= 1.8);
  CHECK(pairs >= 10);
  CHECK(correction_pairs >= 15);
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
    st.set_mass_model(constant ? MassModel::constant : MassModel::corotated);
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
    st.set_mass_model(constant ? MassModel::constant : MassModel::corotated);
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

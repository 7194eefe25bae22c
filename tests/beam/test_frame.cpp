// The floating root frame of eq. (34) (Cho et al. 2016) with plunge and pitch: the iteration
// matrix against finite differences of the residual, quadratic Newton convergence, and the
// paper's plate solved in the moving frame against the inertial-frame solution.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "beam/hht.hpp"

using namespace flapwing::beam;

namespace {
Section steel_bar(double b, double t) {  // b x t steel bar (b along y, t along z)
  Section s = thin_rectangle(b, t);
  s.E = 210e9;
  s.set_poisson(0.3);
  s.rho = 7800.0;
  return s;
}

Section plate_section() {  // the paper's plate: 0.1 x 0.001 m steel
  Section s = thin_rectangle(0.1, 0.001);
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

// A 1 m steel bar (6 elements) of section b x t driven at node 0 by plunge 0.05 m and pitch
// 0.3 rad at the given frequency about an oblique axis through a pivot off the beam, started
// with relative velocities (20 m/s out of plane, 10 m/s in plane at the tip, times `speed`)
// under a global tip force `load` along z and a tip moment `load` / 20 m about x: every frame
// term (w' x r, centripetal, Coriolis, Euler, load rotation) is non-zero.
struct PitchingCantilever {
  Structure st;
  RootMotion m;
  Eigen::VectorXd f;
  BeamState s0;
  PitchingCantilever(double b, double t, double frequency, double speed, double load)
      : st(chain(steel_bar(b, t), 1.0, 6)) {
    m.z0 = 0.05;
    m.theta0 = 0.3;
    m.frequency = frequency;
    m.phase_z = 0.4;
    m.axis = Vec3(0.3, 1.0, 0.5);
    m.direction = Vec3(0.0, 0.2, 1.0);
    m.pivot = Vec3(-0.2, 0.1, 0.05);
    s0 = st.initial_state();
    for (int i = 0; i <= 6; ++i) {
      const double x = i / 6.0;
      s0.v[kNodeDofs * i + 2] = 20.0 * speed * x * x;
      s0.v[kNodeDofs * i + 1] = 10.0 * speed * x * x;
    }
    f = Eigen::VectorXd::Zero(st.dofs());
    f[kNodeDofs * 6 + 2] = load;
    f[kNodeDofs * 6 + 3] = load / 20.0;
  }
};
}  // namespace

TEST_CASE("floating frame: iteration matrix is the derivative of the residual",
          "[beam][verification]") {
  // S = -dr/d(correction) of eq. (35) in the pitching and plunging frame (central differences,
  // R_rel <- exp(e) R_rel), at a converged trial state and off equilibrium, after 10 steps of
  // 5 ms of a 30 x 20 mm bar pitching at 20 Hz. Tolerances on the diagonally scaled matrix
  // (free DOFs): 1e-6 relative in the Frobenius norm (observed 2.6e-10, 4.5e-10) and 1e-7 on
  // the largest entry (observed 6.8e-10, 1.2e-9). The frame terms are large enough that
  // omitting any one of them from the matrix fails (checked when writing the test: Frobenius /
  // entry errors Coriolis 2 w x Q dv_rel 1.7e-5, Euler w x Q domega_rel 1.1e-5, w x Q dr in
  // v_abs 2.2e-5, centripetal w x (w x Q dr) 8.2e-7 / 2.9e-6, w' x Q dr 2e-6, Q on the
  // rotation columns of d f_k/dq 5.9e-5; the bar is not square, so its mass depends on the
  // twist of the co-rotated frame).
  PitchingCantilever c(0.03, 0.02, 20.0, 1.0, 5000.0);
  HhtOptions opt;
  opt.alpha = -0.1;
  opt.tolerance = 1e-10;
  opt.floating_frame = true;
  HhtAlpha hht(c.st, opt);
  hht.set_root_motion(c.m, {0});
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
    if (variant == 1) {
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
    const Eigen::VectorXd w = Sfd.diagonal().cwiseAbs().cwiseSqrt().cwiseInverse();
    auto scaled = [&](const Eigen::MatrixXd& A) { return w.asDiagonal() * A * w.asDiagonal(); };
    const double err = scaled(Sf - Sfd).norm() / scaled(Sfd).norm(),
                 entry = scaled(Sf - Sfd).cwiseAbs().maxCoeff();
    INFO((variant ? "off equilibrium" : "converged")
         << ": |S - S_fd| / |S_fd| = " << err << ", max scaled entry error " << entry
         << ", |r| = " << r0.norm());
    CHECK(err < 1e-6);
    CHECK(entry < 1e-7);
    WARN((variant ? "off equilibrium" : "converged")
         << ": |S - S_fd| / |S_fd| = " << err << ", max scaled entry error " << entry);
  }
}

namespace {
struct PlateRun {
  double tip_position = 0.0, tip_rotation = 0.0;  // max differences over the run
  double elastic = 0.0;                           // max elastic tip deflection in the frame
};

// The paper's plate (10 elements) from rest in the frame over one period of the root motion m,
// solved in the inertial frame (driven node exact) and in the floating frame; max tip
// differences of the absolute position and rotation.
PlateRun compare_plate(const RootMotion& m, int steps_per_period, double alpha) {
  const Structure st = chain(plate_section(), 0.3, 10);
  HhtOptions opt;
  opt.tolerance = 1e-12;
  opt.alpha = alpha;
  // A dead tip load in the global frame (0.1 N along z, 5e-3 N m about x; static tip
  // deflection ~5e-4 m, twist ~6e-4 rad), which the floating frame rotates into the frame.
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  f[kNodeDofs * 10 + 2] = 0.1;
  f[kNodeDofs * 10 + 3] = 5e-3;
  HhtAlpha inertial(st, opt);
  inertial.set_loads(f);
  inertial.set_root_motion(m, {0});
  inertial.initialize(rigid_frame_state(st, m, 0.0));
  opt.floating_frame = true;
  HhtAlpha floating(st, opt);
  floating.set_loads(f);
  floating.set_root_motion(m, {0});
  floating.initialize(st.initial_state());
  const double dt = 1.0 / (m.frequency * steps_per_period);
  PlateRun out;
  for (int k = 0; k < steps_per_period; ++k) {
    inertial.step(dt);
    floating.step(dt);
    const BeamState a = inertial.current(), f = floating.absolute(floating.current());
    out.tip_position = std::max(out.tip_position, (a.x[10] - f.x[10]).norm());
    out.tip_rotation = std::max(out.tip_rotation, log_so3(a.R[10].transpose() * f.R[10]).norm());
    out.elastic = std::max(out.elastic, (floating.current().x[10] - Vec3(0.3, 0, 0)).norm());
  }
  return out;
}
}  // namespace

TEST_CASE("floating frame: dynamic Newton converges quadratically", "[beam][verification]") {
  // A 30 x 20 mm bar pitching at 10 Hz (tip started at 10 and 5 m/s, 2 kN tip load), 20 steps
  // of 5 ms in the floating frame (Newton starts from q_n in the frame; first corrections
  // ~0.1-1). As for the inertial frame (test_dynamics.cpp):
  //  * corrections d_{k+1} <= C d_k^2 with C = 50 once d_k < 1e-3 (observed C <= 14);
  //  * relative residuals r_{k+1} <= 300 r_k^2 once r_k < 1e-2 and r_{k+1} > 1e-10;
  //  * the observed order p of the last triple above round-off (1e-13), where its first
  //    correction is below 1e-2 (asymptotic), >= 1.4 in every step that has one (at least 10)
  //    and its median >= 1.8 (observed 1.85-3.7, median 2.6 over 16 steps).
  // Without the Coriolis term in the matrix Newton is linear (C up to 5e7, median p 0.99) and
  // fails these (checked when writing the test).
  PitchingCantilever c(0.03, 0.02, 10.0, 0.5, 2000.0);
  HhtOptions opt;
  opt.alpha = -0.1;
  opt.tolerance = 1e-13;
  opt.floating_frame = true;
  HhtAlpha hht(c.st, opt);
  hht.set_root_motion(c.m, {0});
  hht.set_loads(c.f);
  hht.initialize(c.s0);
  int pairs = 0, correction_pairs = 0;
  std::vector<double> orders;
  double worst_c = 0.0;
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
        worst_c = std::max(worst_c, d[i + 1] / (d[i] * d[i]));
        ++correction_pairs;
      }
    size_t last = d.size();
    while (last > 0 && d[last - 1] <= 1e-13) --last;
    REQUIRE(last >= 2);
    if (last >= 3 && d[last - 3] < 1e-2) {  // an asymptotic triple
      const double p = std::log(d[last - 1] / d[last - 2]) / std::log(d[last - 2] / d[last - 3]);
      INFO("observed order " << p);
      CHECK(p >= 1.4);
      orders.push_back(p);
    }
  }
  REQUIRE(orders.size() >= 10);
  std::sort(orders.begin(), orders.end());
  const size_t m = orders.size();
  const double median = 0.5 * (orders[(m - 1) / 2] + orders[m / 2]);
  WARN("floating frame: observed orders "
       << orders.front() << " to " << orders.back() << ", median " << median << " (" << m
       << " steps), max C " << worst_c << "; " << pairs << " residual pairs, " << correction_pairs
       << " correction pairs");
  CHECK(median >= 1.8);
  CHECK(pairs >= 10);
  CHECK(correction_pairs >= 15);
}

TEST_CASE("floating frame with pitch agrees with the inertial-frame solution",
          "[beam][verification]") {
  // The paper's plate (0.3 x 0.1 x 0.001 m steel, 10 elements, examples/plate-plunge) under
  // plunge z0 = 0.0175 m and pitch theta0 = 4 and 20 degrees at 1.78 Hz about the quarter-chord
  // axis (spanwise, x, through y = -c/4 with the leading edge at y = -c/2), and 10 degrees about
  // an oblique axis (x + y) through the same point, with a global dead tip load, from rest in
  // the frame over one period. Inertial frame (driven node exact) and floating frame (eq. 34)
  // are consistent discretisations of the same motion. With alpha = 0 the max differences of
  // the absolute tip position and rotation over the period fall by > 3 from 200 to 400 steps
  // per period and by > 3.5 from 400 to 800 (observed 3.3-4.1 and 3.9-4.2: second order), and
  // at 200 steps per period stay below 1e-6 m / 1e-5 rad (4 degrees; observed 3.5e-7 m,
  // 1.7e-6 rad) and 3e-6 m / 2e-5 rad (20 degrees: 1.7e-6, 9.8e-6; oblique 10 degrees:
  // 9.6e-7, 4.6e-6) against an elastic tip deflection in the frame of ~3e-3 m. With
  // alpha = -0.05 (the case-file default) they differ by O(alpha dt) (the exact driven
  // accelerations at t_n+1 vs. HHT's shifted force evaluation, as for plunge in
  // test_plate.cpp): ratio > 1.8 per halving (observed 2.0-2.4).
  struct Case {
    double deg;
    Vec3 axis;
    double dx, drot;  // tolerances at 200 steps per period
  };
  const std::vector<Case> cases = {{4.0, Vec3(1.0, 0.0, 0.0), 1e-6, 1e-5},
                                   {20.0, Vec3(1.0, 0.0, 0.0), 3e-6, 2e-5},
                                   {10.0, Vec3(1.0, 1.0, 0.0), 3e-6, 2e-5}};
  for (const Case& c : cases) {
    RootMotion m;
    m.z0 = 0.0175;
    m.theta0 = c.deg * M_PI / 180.0;
    m.frequency = 1.78;
    m.axis = c.axis;
    m.pivot = Vec3(0.0, -0.025, 0.0);
    const PlateRun r1 = compare_plate(m, 200, 0.0), r2 = compare_plate(m, 400, 0.0),
                   r3 = compare_plate(m, 800, 0.0);
    std::ostringstream o;
    o << c.deg << " deg about (" << c.axis.transpose() << "), alpha = 0, 200/400/800 steps: tip "
      << r1.tip_position << " " << r2.tip_position << " " << r3.tip_position << " m, rotation "
      << r1.tip_rotation << " " << r2.tip_rotation << " " << r3.tip_rotation
      << " rad; elastic tip deflection " << r1.elastic << " m";
    INFO(o.str());
    WARN(o.str());
    CHECK(r1.tip_position < c.dx);
    CHECK(r1.tip_rotation < c.drot);
    CHECK(r1.tip_position / r2.tip_position > 3.0);
    CHECK(r2.tip_position / r3.tip_position > 3.5);
    CHECK(r1.tip_rotation / r2.tip_rotation > 3.0);
    CHECK(r2.tip_rotation / r3.tip_rotation > 3.5);
    CHECK(r1.elastic > 1e-3);  // the plate does deform in the frame
    const PlateRun h1 = compare_plate(m, 200, -0.05), h2 = compare_plate(m, 400, -0.05);
    WARN(c.deg << " deg, alpha = -0.05, 200/400 steps: tip " << h1.tip_position << " "
               << h2.tip_position << " m, rotation " << h1.tip_rotation << " " << h2.tip_rotation
               << " rad");
    CHECK(h1.tip_position / h2.tip_position > 1.8);
    CHECK(h1.tip_rotation / h2.tip_rotation > 1.8);
    CHECK(h1.tip_position < 10.0 * c.dx);
  }
}

TEST_CASE("floating frame agrees with the inertial frame for a whipping pitching bar",
          "[beam][verification]") {
  // The Newton case above (30 x 20 mm bar, pitch 0.3 rad at 10 Hz about an oblique axis,
  // relative tip speed 10 m/s, 2 kN global tip load) over 0.05 s, the inertial-frame run
  // started from the floating start mapped by absolute(). Large relative rotation rates make
  // the Euler (w x Q omega_rel) and Coriolis terms matter. With alpha = 0 the max differences
  // of the absolute tip position and rotation must fall by > 3.5 per halving of dt from 1 ms to
  // 0.125 ms (observed 4.7, 4.2, 4.0 and 3.9, 4.1, 4.2; 6.4e-5 m and 1.3e-4 rad at 0.125 ms for
  // a tip path of ~1 m). Dropping the Euler term from the absolute rotational acceleration
  // gives 3.1 and 3.4 in the last halving (checked when writing the test).
  auto run = [](double dt) {
    PitchingCantilever c(0.03, 0.02, 10.0, 0.5, 2000.0);
    HhtOptions opt;
    opt.alpha = 0.0;
    opt.tolerance = 1e-12;
    opt.floating_frame = true;
    HhtAlpha floating(c.st, opt);
    floating.set_root_motion(c.m, {0});
    floating.set_loads(c.f);
    floating.initialize(c.s0);
    opt.floating_frame = false;
    HhtAlpha inertial(c.st, opt);
    inertial.set_root_motion(c.m, {0});
    inertial.set_loads(c.f);
    inertial.initialize(floating.absolute(floating.current()));
    double dx = 0.0, drot = 0.0;
    for (int k = 0; k < static_cast<int>(std::lround(0.05 / dt)); ++k) {
      floating.step(dt);
      inertial.step(dt);
      const BeamState a = inertial.current(), f = floating.absolute(floating.current());
      dx = std::max(dx, (a.x[6] - f.x[6]).norm());
      drot = std::max(drot, log_so3(a.R[6].transpose() * f.R[6]).norm());
    }
    return std::make_pair(dx, drot);
  };
  const auto d1 = run(1e-3), d2 = run(5e-4), d3 = run(2.5e-4), d4 = run(1.25e-4);
  WARN("whipping bar, 1/0.5/0.25/0.125 ms: tip "
       << d1.first << " " << d2.first << " " << d3.first << " " << d4.first << " m, rotation "
       << d1.second << " " << d2.second << " " << d3.second << " " << d4.second << " rad");
  for (const auto& [a, b] :
       {std::make_pair(d1, d2), std::make_pair(d2, d3), std::make_pair(d3, d4)}) {
    CHECK(a.first / b.first > 3.5);
    CHECK(a.second / b.second > 3.5);
  }
}

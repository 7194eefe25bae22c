// Coupling accelerators on a model problem with strong added mass: a 1 mm steel cantilever strip
// in water. Plain Gauss-Seidel sub-iteration diverges; Aitken and IQN-ILS converge.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "coupling/accelerator.hpp"
#include "coupling/iqn_ils.hpp"
#include "mesh/error.hpp"

using namespace flapwing;
using Catch::Matchers::Contains;

namespace {

// A cantilever strip (steel, 1 mm thick, 0.1 m long, per metre of width) with N lumped masses
// and a finite-difference bending stiffness, integrated by Newmark's average acceleration rule
// (beta = 1/4, gamma = 1/2). The "fluid" is linear added mass: f = -M_a a(x), a(x) the
// acceleration the time rule implies for the end-of-step displacement x, with a full SPD M_a
// (exponential kernel) scaled to |M_a|_2 = 10 |M|_2: water (1000 kg/m^3) on a plate of
// 7.85 kg/m^2 adds about pi/4 rho c ~ 80 kg/m^2 for a 0.1 m chord, ten times the plate mass.
// The coupled step x = S(F(x)) is linear; its monolithic solution checks the converged value.
struct Plate {
  static constexpr int n = 10;
  static constexpr double mass_ratio = 10.0;  // |M_a|_2 / |M|_2
  double dt = 1e-4;                           // s
  Eigen::MatrixXd M, K, Ma0, Ma;
  Eigen::LDLT<Eigen::MatrixXd> structure_lhs, monolithic_lhs;
  Eigen::VectorXd u, v, a;  // state at t
  double t = 0.0;

  Plate() {
    const double length = 0.1, h = 1e-3, rho = 7850.0, E = 210e9;
    const double dx = length / n, ei = E * h * h * h / 12.0;
    M = rho * h * dx * Eigen::MatrixXd::Identity(n, n);
    // Curvatures at nodes 0..n-1 of w_1..w_n (w_0 = 0, clamped: w_-1 = w_1); K = EI dx C^T C.
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    C(0, 0) = 2.0;
    for (int i = 1; i < n; ++i) {
      if (i >= 2) C(i, i - 2) = 1.0;
      C(i, i - 1) = -2.0;
      C(i, i) = 1.0;
    }
    C /= dx * dx;
    K = ei * dx * C.transpose() * C;
    Ma.resize(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) Ma(i, j) = std::exp(-std::abs(i - j) * dx / (length / 3.0));
    const double ma2 = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Ma).eigenvalues().maxCoeff();
    Ma *= mass_ratio * M(0, 0) / ma2;
    Ma0 = Ma;
    structure_lhs.compute(4.0 / (dt * dt) * M + K);
    set_added_mass(1.0);
    u = v = a = Eigen::VectorXd::Zero(n);
  }
  // M_a = factor * (the matrix above), as when a flapping wing changes its added mass.
  void set_added_mass(double factor) {
    Ma = factor * Ma0;
    monolithic_lhs.compute(4.0 / (dt * dt) * (M + Ma) + K);
  }
  Eigen::VectorXd load(double time) const {  // 100 Pa at 25 Hz on every node
    return Eigen::VectorXd::Constant(n, 100.0 * 0.01 * std::sin(2.0 * M_PI * 25.0 * time));
  }
  Eigen::VectorXd accel(const Eigen::VectorXd& x) const {
    return 4.0 / (dt * dt) * (x - u - dt * v) - a;
  }
  Eigen::VectorXd fluid(const Eigen::VectorXd& x) const { return -Ma * accel(x); }
  // M a(x) + K x = f + f_ext(t + dt)
  Eigen::VectorXd structure(const Eigen::VectorXd& f) const {
    return structure_lhs.solve(f + load(t + dt) + M * (4.0 / (dt * dt) * (u + dt * v) + a));
  }
  Eigen::VectorXd monolithic() const {
    return monolithic_lhs.solve(load(t + dt) + (M + Ma) * (4.0 / (dt * dt) * (u + dt * v) + a));
  }
  void accept(const Eigen::VectorXd& x) {
    const Eigen::VectorXd a1 = accel(x);
    v += 0.5 * dt * (a + a1);
    a = a1;
    u = x;
    t += dt;
  }
};

struct StepResult {
  int iterations = 0;  // evaluations of S(F(x)), the converged one included
  bool converged = false;
  double growth = 0.0;   // |r_last| / |r_0|
  double error = 0.0;    // |x - x_monolithic| / |x_monolithic| when converged
  int max_columns = -1;  // IQN-ILS: most columns held after an update
  std::vector<Eigen::VectorXd> iterates;
};

// One time step: predictor x_0 = u_n, sub-iterate until |r| <= tol |x|.
StepResult step(Plate& p, coupling::Accelerator& acc, int max_it, double tol = 1e-10) {
  StepResult s;
  const auto* iqn = dynamic_cast<const coupling::IqnIls*>(&acc);
  Eigen::VectorXd x = p.u;
  double r0 = 0.0;
  for (int k = 0; k < max_it; ++k) {
    s.iterates.push_back(x);
    const Eigen::VectorXd xt = p.structure(p.fluid(x));
    const double r = (xt - x).norm();
    if (k == 0) r0 = r;
    s.iterations = k + 1;
    s.growth = r / r0;
    if (!std::isfinite(r) || !std::isfinite(x.norm())) return s;  // broke down
    if (r <= tol * x.norm()) {
      const Eigen::VectorXd exact = p.monolithic();
      s.error = (xt - exact).norm() / exact.norm();
      s.converged = true;
      p.accept(xt);
      acc.end_step();
      return s;
    }
    x = acc.update(x, xt);
    if (iqn) s.max_columns = std::max(s.max_columns, iqn->columns());
  }
  return s;
}

std::unique_ptr<coupling::Accelerator> make(const std::string& method, double omega = 0.5,
                                            int reuse = 8) {
  coupling::AcceleratorOptions o;
  o.method = method;
  o.relaxation = omega;
  o.reuse = reuse;
  return coupling::make_accelerator(o);
}

// Runs `steps` steps; returns the iteration counts (stops at the first failure).
std::vector<StepResult> run(coupling::Accelerator& acc, int steps, int max_it,
                            const std::string& label) {
  Plate p;
  std::vector<StepResult> out;
  std::cout << label << ":";
  for (int n = 0; n < steps; ++n) {
    out.push_back(step(p, acc, max_it));
    std::cout << " " << out.back().iterations << (out.back().converged ? "" : "(no)");
    if (!out.back().converged) break;
  }
  std::cout << "\n";
  return out;
}

// Bitwise equality (the saved state may hold NaN: last_relaxation after a quasi-Newton step).
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("accelerators: strong added mass, water on a 1 mm steel plate", "[unit]") {
  constexpr int n = Plate::n;
  constexpr int steps = 5;
  {
    Plate p;
    const Eigen::MatrixXd J =
        -p.structure_lhs.solve(4.0 / (p.dt * p.dt) * p.Ma);  // dx~/dx of S(F(x))
    const double rho = J.eigenvalues().cwiseAbs().maxCoeff();
    std::cout << "added mass |M_a|/|M| = " << Plate::mass_ratio
              << ", spectral radius of the Gauss-Seidel map = " << rho << "\n";
    CHECK(rho > 5.0);
  }
  std::cout << "iterations per step (N = " << n << "):\n";

  // Plain Gauss-Seidel (constant relaxation, omega = 1) diverges.
  auto gs = make("constant", 1.0);
  const auto g = run(*gs, 1, 20, "  gauss-seidel");
  REQUIRE(g.size() == 1);
  CHECK_FALSE(g[0].converged);
  std::cout << "  gauss-seidel residual growth in 20 iterations: " << g[0].growth << "\n";
  CHECK(g[0].growth > 1e3);
  CHECK(gs->last_relaxation() == 1.0);

  // Constant under-relaxation converges only with a small omega (below 2 / (1 + rho)), and
  // slowly.
  auto half = make("constant", 0.5);
  const auto h = run(*half, 1, 20, "  constant 0.5");
  CHECK_FALSE(h[0].converged);
  CHECK(h[0].growth > 1e3);
  auto slow = make("constant", 0.1);
  const auto c = run(*slow, steps, 1000, "  constant 0.1");
  REQUIRE(c.size() == steps);
  int c_total = 0;
  for (const auto& s : c) {
    CHECK(s.converged);
    CHECK(s.error < 1e-8);
    c_total += s.iterations;
  }

  auto aitken = make("aitken", 0.5);
  const auto ai = run(*aitken, steps, 200, "  aitken");
  REQUIRE(ai.size() == steps);
  int ai_total = 0;
  for (const auto& s : ai) {
    CHECK(s.converged);
    CHECK(s.error < 1e-8);
    CHECK(s.iterations <= 40);
    ai_total += s.iterations;
  }
  CHECK(ai_total * 3 < c_total);

  auto plain = make("iqn-ils", 0.5, 0);
  auto reuse = make("iqn-ils", 0.5, 8);
  const auto q0 = run(*plain, steps, 100, "  iqn-ils reuse 0");
  const auto q8 = run(*reuse, steps, 100, "  iqn-ils reuse 8");
  REQUIRE(q0.size() == steps);
  REQUIRE(q8.size() == steps);
  int q0_later = 0, q8_later = 0;
  for (int s = 0; s < steps; ++s) {
    CHECK(q0[s].converged);
    CHECK(q8[s].converged);
    CHECK(q0[s].error < 1e-8);
    CHECK(q8[s].error < 1e-8);
    // Linear problem: exact once V spans R^N.
    CHECK(q0[s].iterations <= n + 2);
    // V never holds more columns than unknowns.
    CHECK(q8[s].max_columns <= n);
    if (s > 0) {
      q0_later += q0[s].iterations;
      q8_later += q8[s].iterations;
      CHECK(q8[s].iterations <= 3);  // the reused columns already span R^N
    }
  }
  CHECK(q8[0].iterations == q0[0].iterations);  // no history in the first step
  CHECK(q8_later < q0_later);
  CHECK(q0[0].iterations < ai[0].iterations);
  const auto* iqn = dynamic_cast<const coupling::IqnIls*>(reuse.get());
  REQUIRE(iqn);
  // With a constant operator no column is dependent, and the filter must not drop any: step 1
  // (N + 1 evaluations) leaves N - 1 columns, step 2 adds one, and from then on one
  // quasi-Newton update with the N reused columns is exact and adds none.
  CHECK(iqn->filtered() == 0);
}

TEST_CASE("accelerators: save and restore continue bit for bit", "[unit]") {
  for (const std::string method : {"constant", "aitken", "iqn-ils"}) {
    CAPTURE(method);
    const double omega = method == "constant" ? 0.1 : 0.5;
    auto a = make(method, omega, 3);
    Plate p;
    for (int s = 0; s < 2; ++s) REQUIRE(step(p, *a, 1000).converged);
    const std::vector<double> saved = a->save();
    const Plate p_saved = p;

    std::vector<Eigen::VectorXd> first, second, fresh;
    for (int s = 0; s < 3; ++s) {
      const auto r = step(p, *a, 1000);
      REQUIRE(r.converged);
      first.insert(first.end(), r.iterates.begin(), r.iterates.end());
    }
    auto b = make(method, omega, 3);
    b->restore(saved);
    CHECK(same_bits(b->save(), saved));
    p = p_saved;
    for (int s = 0; s < 3; ++s) {
      const auto r = step(p, *b, 1000);
      REQUIRE(r.converged);
      second.insert(second.end(), r.iterates.begin(), r.iterates.end());
    }
    REQUIRE(second.size() == first.size());
    for (std::size_t i = 0; i < first.size(); ++i)
      CHECK((first[i].array() == second[i].array()).all());
    CHECK(same_bits(b->save(), a->save()));

    // Without the restore the history is lost and the iterates differ (the check has teeth).
    if (method != "constant") {
      auto c = make(method, omega, 3);
      p = p_saved;
      for (int s = 0; s < 3; ++s) {
        const auto r = step(p, *c, 1000);
        fresh.insert(fresh.end(), r.iterates.begin(), r.iterates.end());
      }
      bool same = fresh.size() == first.size();
      for (std::size_t i = 0; same && i < first.size(); ++i)
        same = (first[i].array() == fresh[i].array()).all();
      CHECK_FALSE(same);
    }
  }
  // Another method's state, or a truncated one, is an input error naming the setting.
  auto aitken = make("aitken");
  auto iqn = make("iqn-ils");
  Plate p;
  REQUIRE(step(p, *iqn, 100).converged);
  CHECK_THROWS_AS(iqn->restore(aitken->save()), InputError);
  CHECK_THROWS_WITH(aitken->restore(iqn->save()), Contains("coupling.accelerator"));
  std::vector<double> cut = iqn->save();
  cut.pop_back();
  CHECK_THROWS_WITH(make("iqn-ils")->restore(cut), Contains("truncated"));
}

TEST_CASE("accelerators: factory checks the settings", "[unit]") {
  coupling::AcceleratorOptions o;
  CHECK(coupling::make_accelerator(o)->name() == "iqn-ils");
  o.method = "aitken";
  CHECK(coupling::make_accelerator(o)->name() == "aitken");
  o.method = "constant";
  CHECK(coupling::make_accelerator(o)->name() == "constant");
  o.method = "broyden";
  CHECK_THROWS_WITH(coupling::make_accelerator(o),
                    Contains("coupling.accelerator") && Contains("broyden"));
  o.method = "aitken";
  for (double bad : {0.0, -0.5, 2.5, std::numeric_limits<double>::quiet_NaN()}) {
    auto b = o;
    b.relaxation = bad;
    CHECK_THROWS_AS(coupling::make_accelerator(b), InputError);
    CHECK_THROWS_WITH(coupling::make_accelerator(b), Contains("coupling.relaxation"));
  }
  auto b = o;
  b.relaxation = 2.0;
  CHECK_NOTHROW(coupling::make_accelerator(b));
  b = o;
  b.reuse = -1;
  CHECK_THROWS_WITH(coupling::make_accelerator(b), Contains("coupling.reuse"));
  b = o;
  b.filter = -1e-3;
  CHECK_THROWS_WITH(coupling::make_accelerator(b), Contains("coupling.filter"));
  b = o;
  b.max_relaxation = 0.0;
  CHECK_THROWS_WITH(coupling::make_accelerator(b), Contains("coupling.max_relaxation"));
}

TEST_CASE("accelerators: Aitken is the secant method on a scalar linear problem", "[unit]") {
  // x~ = a x + b, fixed point b / (1 - a). omega_1 = 1 / (1 - a) = 0.25 for a = -3.
  const double a = -3.0, b = 2.0, fixed = b / (1.0 - a);
  auto aitken = make("aitken", 0.5);
  auto map = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return a * x.array() + b; };
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 3.0);
  x = aitken->update(x, map(x));
  CHECK(aitken->last_relaxation() == 0.5);
  CHECK(std::abs(x[0] - fixed) > 0.1);
  x = aitken->update(x, map(x));
  CHECK(aitken->last_relaxation() == Approx(0.25).epsilon(1e-14));
  CHECK(std::abs(x[0] - fixed) <= 1e-14);

  // Next step: starts from the last omega limited to the options' relaxation (0.25 < 0.5).
  aitken->end_step();
  x = aitken->update(x, map(x) + Eigen::VectorXd::Constant(1, 1.0));
  CHECK(aitken->last_relaxation() == Approx(0.25).epsilon(1e-14));

  // The cap: a = 0.9 wants omega = 10, max_relaxation = 1 allows 1.
  auto capped = make("aitken", 0.5);
  auto slow = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd { return 0.9 * y.array() + 1.0; };
  Eigen::VectorXd y = Eigen::VectorXd::Zero(1);
  y = capped->update(y, slow(y));
  y = capped->update(y, slow(y));
  CHECK(capped->last_relaxation() == 1.0);

  // IQN-ILS on the same scalar problem: the second update is the secant step as well.
  auto iqn = make("iqn-ils", 0.5, 0);
  Eigen::VectorXd z = Eigen::VectorXd::Constant(1, 3.0);
  z = iqn->update(z, map(z));
  CHECK(iqn->last_relaxation() == 0.5);
  z = iqn->update(z, map(z));
  CHECK(std::isnan(iqn->last_relaxation()));
  CHECK(std::abs(z[0] - fixed) <= 1e-14);
}

TEST_CASE("accelerators: IQN-ILS QR filter when the added mass changes every step", "[unit]") {
  // Reused columns from steps with another M_a are stale and, beyond N, linearly dependent on
  // newer ones: the filter must drop the oldest and keep V well conditioned.
  constexpr int n = Plate::n;
  for (const double filter : {1e-8, 0.0}) {
    CAPTURE(filter);
    coupling::AcceleratorOptions o;
    o.reuse = 8;
    o.filter = filter;
    auto acc = coupling::make_accelerator(o);
    const auto* iqn = dynamic_cast<const coupling::IqnIls*>(acc.get());
    REQUIRE(iqn);
    Plate p;
    std::cout << "iqn-ils reuse 8, filter " << filter << ", M_a varying:";
    int total = 0, most = 0;
    bool all = true;
    for (int s = 0; s < 8; ++s) {
      p.set_added_mass(1.0 + 0.3 * std::sin(1.3 * s));
      const auto r = step(p, *acc, 60);
      std::cout << " " << r.iterations << (r.converged ? "" : "(no)");
      all = all && r.converged && r.error < 1e-8;
      total += r.iterations;
      most = std::max(most, r.max_columns);
      if (!r.converged) break;
    }
    std::cout << "; columns at most " << most << ", dropped " << iqn->filtered() << "\n";
    if (filter > 0.0) {
      CHECK(all);
      CHECK(most <= n);
      CHECK(iqn->filtered() > 0);
    } else {
      // Without the filter V gets more columns than unknowns, R is (numerically) singular and
      // the quasi-Newton step blows up (measured: step 2 ends with inf).
      CHECK(most > n);
      CHECK_FALSE(all);
    }
  }
}

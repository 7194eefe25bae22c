// Verification: Sod's shock tube with MUSCL reconstruction and the (unpreconditioned) Roe flux,
// against the exact Riemann solution (Toro, "Riemann Solvers and Numerical Methods for Fluid
// Dynamics", 3rd ed., ch. 4). Exercises the point functions together on a 1D row of cells.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <vector>

#include "solver/muscl.hpp"
#include "solver/roe.hpp"

using namespace flapwing::solver;

namespace {

struct Rho_u_p {
  double rho, u, p;
};

// Exact solution of the 1D Riemann problem sampled at s = x/t (Toro ch. 4.2-4.5).
class ExactRiemann {
 public:
  ExactRiemann(double g, Rho_u_p l, Rho_u_p r) : g_(g), l_(l), r_(r) {
    cl_ = std::sqrt(g * l.p / l.rho);
    cr_ = std::sqrt(g * r.p / r.rho);
    double p = 0.5 * (l.p + r.p);
    for (int it = 0; it < 100; ++it) {
      double fl, dl, fr, dr;
      f(p, l_, cl_, fl, dl);
      f(p, r_, cr_, fr, dr);
      const double dp = (fl + fr + r.u - l.u) / (dl + dr);
      p = std::max(1e-12, p - dp);
      if (std::abs(dp) < 1e-14 * p) break;
    }
    ps_ = p;
    double fl, dl, fr, dr;
    f(p, l_, cl_, fl, dl);
    f(p, r_, cr_, fr, dr);
    us_ = 0.5 * (l.u + r.u) + 0.5 * (fr - fl);
  }

  Rho_u_p sample(double s) const {
    const double g = g_;
    if (s <= us_) {      // left of the contact
      if (ps_ > l_.p) {  // left shock
        const double sl =
            l_.u - cl_ * std::sqrt((g + 1) / (2 * g) * ps_ / l_.p + (g - 1) / (2 * g));
        if (s <= sl) return l_;
        const double q = ps_ / l_.p, m = (g - 1) / (g + 1);
        return {l_.rho * (q + m) / (m * q + 1), us_, ps_};
      }
      const double sh = l_.u - cl_;  // left rarefaction
      const double cs = cl_ * std::pow(ps_ / l_.p, (g - 1) / (2 * g));
      if (s <= sh) return l_;
      if (s >= us_ - cs) return {l_.rho * std::pow(ps_ / l_.p, 1 / g), us_, ps_};
      const double a = 2 / (g + 1) + (g - 1) / ((g + 1) * cl_) * (l_.u - s);
      return {l_.rho * std::pow(a, 2 / (g - 1)), 2 / (g + 1) * (cl_ + (g - 1) / 2 * l_.u + s),
              l_.p * std::pow(a, 2 * g / (g - 1))};
    }
    if (ps_ > r_.p) {  // right shock
      const double sr = r_.u + cr_ * std::sqrt((g + 1) / (2 * g) * ps_ / r_.p + (g - 1) / (2 * g));
      if (s >= sr) return r_;
      const double q = ps_ / r_.p, m = (g - 1) / (g + 1);
      return {r_.rho * (q + m) / (m * q + 1), us_, ps_};
    }
    const double sh = r_.u + cr_;  // right rarefaction
    const double cs = cr_ * std::pow(ps_ / r_.p, (g - 1) / (2 * g));
    if (s >= sh) return r_;
    if (s <= us_ + cs) return {r_.rho * std::pow(ps_ / r_.p, 1 / g), us_, ps_};
    const double a = 2 / (g + 1) - (g - 1) / ((g + 1) * cr_) * (r_.u - s);
    return {r_.rho * std::pow(a, 2 / (g - 1)), 2 / (g + 1) * (-cr_ + (g - 1) / 2 * r_.u + s),
            r_.p * std::pow(a, 2 * g / (g - 1))};
  }
  double p_star() const { return ps_; }

 private:
  void f(double p, const Rho_u_p& k, double c, double& val, double& der) const {
    const double g = g_;
    if (p > k.p) {
      const double A = 2 / ((g + 1) * k.rho), B = (g - 1) / (g + 1) * k.p;
      const double s = std::sqrt(A / (p + B));
      val = (p - k.p) * s;
      der = s * (1 - 0.5 * (p - k.p) / (p + B));
    } else {
      val = 2 * c / (g - 1) * (std::pow(p / k.p, (g - 1) / (2 * g)) - 1);
      der = 1 / (k.rho * c) * std::pow(p / k.p, -(g + 1) / (2 * g));
    }
  }
  double g_;
  Rho_u_p l_, r_;
  double cl_, cr_, ps_ = 0, us_ = 0;
};

// L1 density error at t = 0.2 on n cells of [0, 1], diaphragm at 0.5, SSP-RK2, CFL 0.5.
double sod_l1(int n, bool reconstruct, const MusclSettings& ms, double* min_p) {
  GasModel gas;
  gas.mach = 1.0;  // any M: the Euler equations are scale-free here
  const double R = gas.gas_constant();
  RoeSettings rs;
  rs.precondition = false;
  const PreconditionedRoe roe(gas, rs);
  const Rho_u_p L{1.0, 0.0, 1.0}, Rr{0.125, 0.0, 0.1};
  const double dx = 1.0 / n;
  std::vector<Vec5> w(n);
  for (int i = 0; i < n; ++i) {
    const Rho_u_p s = (i + 0.5) * dx < 0.5 ? L : Rr;
    w[i] = to_conservative(gas, primitive(s.p, Vec3(s.u, 0, 0), s.p / (s.rho * R)));
  }
  const Vec3 S(1, 0, 0);
  auto residual = [&](const std::vector<Vec5>& wc, std::vector<Vec5>& res) {
    std::vector<Vec5> q(n + 4);  // two transmissive ghost cells on each side
    for (int i = 0; i < n; ++i) q[i + 2] = to_primitive(gas, wc[i]);
    q[0] = q[1] = q[2];
    q[n + 2] = q[n + 3] = q[n + 1];
    for (auto& r : res) r.setZero();
    for (int f = 0; f <= n; ++f) {  // face between cells f-1 and f (q index f+1, f+2)
      Vec5 ql = q[f + 1], qr = q[f + 2];
      if (reconstruct) std::tie(ql, qr) = muscl(q[f], q[f + 1], q[f + 2], q[f + 3], ms);
      const Vec5 flux = roe.flux(ql, qr, S, 0.0, 0.0);
      if (f > 0) res[f - 1] -= flux / dx;
      if (f < n) res[f] += flux / dx;
    }
  };
  double t = 0.0;
  const double t_end = 0.2;
  std::vector<Vec5> r1(n), r2(n), w1(n);
  *min_p = 1e300;
  while (t < t_end) {
    double smax = 0;
    for (int i = 0; i < n; ++i) {
      const Vec5 q = to_primitive(gas, w[i]);
      smax = std::max(smax, std::abs(q[kU]) + sound_speed(gas, q[kT]));
    }
    const double dt = std::min(0.5 * dx / smax, t_end - t);
    residual(w, r1);
    for (int i = 0; i < n; ++i) w1[i] = w[i] + dt * r1[i];
    residual(w1, r2);
    for (int i = 0; i < n; ++i) w[i] = 0.5 * (w[i] + w1[i] + dt * r2[i]);
    t += dt;
    for (int i = 0; i < n; ++i) *min_p = std::min(*min_p, to_primitive(gas, w[i])[kP]);
  }
  const ExactRiemann exact(gas.gamma, L, Rr);
  double l1 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * dx;
    l1 += std::abs(w[i][kRho] - exact.sample((x - 0.5) / t_end).rho) * dx;
  }
  return l1;
}

}  // namespace

TEST_CASE("exact Riemann solver reproduces Toro's Sod star state", "[solver][verification]") {
  const ExactRiemann e(1.4, {1.0, 0.0, 1.0}, {0.125, 0.0, 0.1});
  CHECK(e.p_star() == Approx(0.30313).epsilon(1e-4));  // Toro table 4.3, test 1
  CHECK(e.sample(0.0).u == Approx(0.92745).epsilon(1e-4));
}

TEST_CASE("Sod shock tube: MUSCL + Roe converges to the exact solution", "[solver][verification]") {
  double min_p = 0;
  const double first = sod_l1(200, false, MusclSettings{}, &min_p);
  const double va200 = sod_l1(200, true, MusclSettings{}, &min_p);
  const double va400 = sod_l1(400, true, MusclSettings{}, &min_p);
  const double mm400 = sod_l1(400, true, MusclSettings{Limiter::Minmod}, &min_p);
  std::printf(
      "[sod] L1(rho): first order 200 %.4e, van Albada 200 %.4e 400 %.4e, minmod 400 %.4e\n", first,
      va200, va400, mm400);
  CHECK(min_p > 0.0);
  CHECK(va200 < 0.6 * first);  // second order in smooth parts beats first order
  CHECK(va400 < 0.7 * va200);  // converges (order ~1 in L1 with discontinuities)
  CHECK(va400 < 3e-3);
  CHECK(mm400 < 4e-3);
}

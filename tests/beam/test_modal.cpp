// Natural frequencies and lateral-torsional buckling against closed forms.
#include <catch2/catch.hpp>
#include <cmath>

#include "beam/modal.hpp"
#include "beam/statics.hpp"

using namespace flapwing::beam;

namespace {
Section steel_plate() {  // the paper's plate: 0.1 x 0.001 m, E = 210 GPa, nu = 0.3, rho = 7800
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

double nearest(const std::vector<double>& f, double target) {
  double best = f[0];
  for (double x : f)
    if (std::abs(x - target) < std::abs(best - target)) best = x;
  return best;
}

Section i_beam() {  // IPE 300-like centre-line dimensions
  Section s = i_section(0.2893, 0.150, 0.0107, 0.0071);
  s.E = 210e9;
  s.set_poisson(0.3);
  s.rho = 7850.0;
  return s;
}
}  // namespace

TEST_CASE("cantilever bending frequencies match Euler-Bernoulli", "[beam][verification]") {
  // f_n = (beta_n L)^2 / (2 pi L^2) sqrt(EI / rho A), beta_n L = 1.87510, 4.69409, 7.85476
  // (beam_benchmarks.md item 3); 20 elements; tolerance 0.5 %.
  const Section s = steel_plate();
  const double L = 0.3;
  Structure st = chain(s, L, 20);
  st.fix_all(0);
  const Modes m = natural_modes(st, st.initial_state(), 12);
  const double c = std::sqrt(s.E * s.Iy / (s.rho * s.A)) / (2.0 * M_PI * L * L);
  for (double bl : {1.87510407, 4.69409113, 7.85475744}) {
    const double ref = bl * bl * c;
    const double got = nearest(m.frequency_hz, ref);
    INFO("beta L = " << bl << ": " << got << " Hz vs " << ref << " Hz");
    CHECK(std::abs(got - ref) / ref < 5e-3);
  }
  CHECK(std::abs(m.frequency_hz[0] - 9.313) / 9.313 < 1e-3);  // beam_benchmarks.md item 6
}

TEST_CASE("torsional frequencies with warping, fork supports", "[beam][verification]") {
  // omega_n^2 = [GJ (n pi/L)^2 + E Iw (n pi/L)^4] / (rho Ip) (beam_benchmarks.md item 3), and
  // without warping stiffness the St Venant cantilever omega_n = (2n-1) pi/(2L) sqrt(GJ/rho Ip).
  const Section s = i_beam();
  const double L = 4.0;
  const int n = 20;
  Structure st = chain(s, L, n);
  for (int i = 0; i <= n; ++i)
    for (int d : {0, 1, 2, 4, 5}) st.fix(i, d);  // torsion-only model: twist and warping free
  st.fix(0, 3);
  st.fix(n, 3);
  const Modes m = natural_modes(st, st.initial_state(), 6);
  const double rIp = s.rho * s.polar(), GJ = s.G * s.J, EIw = s.E * s.Iw;
  for (int k = 1; k <= 3; ++k) {
    const double p = k * M_PI / L;
    const double ref = std::sqrt((GJ * p * p + EIw * p * p * p * p) / rIp) / (2.0 * M_PI);
    INFO("mode " << k << ": " << m.frequency_hz[k - 1] << " Hz vs " << ref << " Hz");
    CHECK(std::abs(m.frequency_hz[k - 1] - ref) / ref < 5e-3);
  }
  // The warping stiffness matters here: St Venant alone would be off by more than 10 %.
  const double sv = std::sqrt(GJ / rIp) / (2.0 * L);
  CHECK(std::abs(m.frequency_hz[0] - sv) / sv > 0.1);

  Section sv_only = s;
  sv_only.Iw = 0.0;
  Structure cant = chain(sv_only, L, n);
  for (int i = 0; i <= n; ++i)
    for (int d : {0, 1, 2, 4, 5}) cant.fix(i, d);
  for (int d = 0; d < 6; ++d) cant.fix(0, d);  // with Iw = 0 the warping DOF stays free
  const Modes mc = natural_modes(cant, cant.initial_state(), 3);
  for (int k = 1; k <= 3; ++k) {
    const double ref = (2 * k - 1) * M_PI / (2 * L) * std::sqrt(GJ / rIp) / (2 * M_PI);
    INFO("St Venant mode " << k << ": " << mc.frequency_hz[k - 1] << " vs " << ref);
    CHECK(std::abs(mc.frequency_hz[k - 1] - ref) / ref < 5e-3);
  }
}

TEST_CASE("lateral-torsional buckling of a simply supported I-beam", "[beam][verification]") {
  // Timoshenko & Gere (1961), sec. 6.2: M_cr = (pi/L) sqrt(E Iz G J (1 + pi^2 E Iw/(G J L^2)))
  // for uniform moment about the strong axis, fork supports; 20 elements, tolerance 2 %.
  const Section s = i_beam();
  const double L = 6.0;
  const int n = 20;
  Structure st = chain(s, L, n);
  for (int e : {0, n}) {
    st.fix(e, 1);
    st.fix(e, 2);
    st.fix(e, 3);  // no lateral or vertical deflection and no twist at the forks
  }
  st.fix(0, 0);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  f[kNodeDofs * 0 + 4] = -1e4;  // end moments about the strong (y) axis: uniform bending
  f[kNodeDofs * n + 4] = 1e4;
  const Buckling b = linear_buckling(st, f, 3, 1e-2);
  REQUIRE(!b.load_factors.empty());
  const double Mcr =
      M_PI / L *
      std::sqrt(s.E * s.Iz * s.G * s.J * (1.0 + M_PI * M_PI * s.E * s.Iw / (s.G * s.J * L * L)));
  const double got = b.load_factors[0] * 1e4;
  INFO("M_cr = " << got << " vs Timoshenko & Gere " << Mcr);
  CHECK(std::abs(got - Mcr) / Mcr < 0.02);
}

TEST_CASE("modes about a deformed state: a pinned beam stiffened by tension",
          "[beam][verification]") {
  // Pinned-pinned Euler-Bernoulli beam under axial tension N (e.g. Meirovitch 2001):
  // omega_n^2 = [EI (n pi/L)^4 + N (n pi/L)^2] / (rho A). N = 50 pi^2 EI / L^2 raises f1 by a
  // factor sqrt(51). Modes about the statically loaded state, 20 elements, tolerance 0.5 %.
  Section s = thin_rectangle(0.02, 0.002);
  s.E = 70e9;
  s.set_poisson(0.33);
  s.rho = 2700.0;
  const double L = 1.0, EI = s.E * s.Iy, N = 50.0 * M_PI * M_PI * EI / (L * L);
  const int n = 20;
  Structure st = chain(s, L, n);
  for (int i = 0; i <= n; ++i)
    for (int d : {1, 3, 5, 6}) st.fix(i, d);  // bending in x-z only, no twist
  st.fix(0, 0);
  st.fix(0, 2);
  st.fix(n, 2);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  f[kNodeDofs * n] = N;
  BeamState state = st.initial_state();
  REQUIRE(solve_static(st, state, f, 1).converged);
  const Modes m = natural_modes(st, state, 8);
  for (int k = 1; k <= 3; ++k) {
    const double p = k * M_PI / L;
    const double ref = std::sqrt((EI * p * p * p * p + N * p * p) / (s.rho * s.A)) / (2 * M_PI);
    const double got = nearest(m.frequency_hz, ref);
    INFO("mode " << k << ": " << got << " Hz vs " << ref << " Hz (unloaded "
                 << std::sqrt(EI / (s.rho * s.A)) * p * p / (2 * M_PI) << ")");
    CHECK(std::abs(got - ref) / ref < 5e-3);
  }
}

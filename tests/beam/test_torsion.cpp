// Non-uniform (Vlasov) torsion: twist along the span against closed forms of
// E Iw phi'''' - GJ phi'' = m_x (beam_benchmarks.md item 4), k = sqrt(GJ / E Iw).
#include <catch2/catch.hpp>
#include <cmath>

#include "beam/statics.hpp"

using namespace flapwing::beam;

namespace {
Structure chain(const Section& s, double L, int n) {
  Structure st;
  for (int i = 0; i <= n; ++i) st.add_node(Vec3(L * i / n, 0.0, 0.0));
  for (int i = 0; i < n; ++i) st.add_element(i, i + 1, s, Vec3(0.0, 1.0, 0.0));
  return st;
}

// Twist of every node (rotation about x; small, so the x component of log R).
std::vector<double> twist(const BeamState& s) {
  std::vector<double> p;
  for (const Mat3& R : s.R) p.push_back(log_so3(R).x());
  return p;
}

// max |phi_h - phi| / max |phi| over the nodes.
template <class F>
double span_error(const Structure& st, const BeamState& s, F closed_form) {
  const std::vector<double> p = twist(s);
  double emax = 0.0, pmax = 0.0;
  for (int i = 0; i < st.nodes(); ++i) {
    const double ref = closed_form(st.initial_position(i).x());
    emax = std::max(emax, std::abs(p[i] - ref));
    pmax = std::max(pmax, std::abs(ref));
  }
  return emax / pmax;
}
}  // namespace

TEST_CASE("cantilever I-beam with restrained warping under a tip torque", "[beam][verification]") {
  // phi(x) = T/(GJ) [x - (sinh kL - sinh k(L - x)) / (k cosh kL)], phi(0) = phi'(0) = 0,
  // phi''(L) = 0; phi(L) = T/(GJ) [L - tanh(kL)/k]. 20 elements, tolerance 1 %.
  Section s = i_section(0.2893, 0.150, 0.0107, 0.0071);
  s.E = 210e9;
  s.set_poisson(0.3);
  const double L = 4.0, T = 5.0;
  const int n = 20;
  const double GJ = s.G * s.J, k = std::sqrt(GJ / (s.E * s.Iw));
  auto vlasov = [&](double x) {
    return T / GJ * (x - (std::sinh(k * L) - std::sinh(k * (L - x))) / (k * std::cosh(k * L)));
  };
  Structure st = chain(s, L, n);
  st.fix_all(0);  // clamped, warping restrained (alpha = 0)
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  f[kNodeDofs * n + 3] = T;
  BeamState state = st.initial_state();
  REQUIRE(solve_static(st, state, f, 1).converged);
  const double err = span_error(st, state, vlasov);
  INFO("kL = " << k * L << ", max twist error " << err);
  CHECK(err < 0.01);
  // Pure St Venant torsion (Iw = 0) misses it: phi = T x / GJ is far from the Vlasov twist.
  Section sv = s;
  sv.Iw = 0.0;
  Structure st_sv = chain(sv, L, n);
  for (int d = 0; d < 6; ++d) st_sv.fix(0, d);  // with Iw = 0 the warping DOF stays free
  BeamState s_sv = st_sv.initial_state();
  REQUIRE(solve_static(st_sv, s_sv, f, 1).converged);
  CHECK(span_error(st_sv, s_sv, [&](double x) { return T * x / GJ; }) < 1e-3);
  CHECK(span_error(st_sv, s_sv, vlasov) > 0.3);
}

TEST_CASE("box girder: simply supported, warping free, mid-span torque", "[beam][verification]") {
  // The paper's section-4 set-up: L = 60 m, E = 30 GPa, nu = 0.15, 30 elements, T = 26.9 MN m
  // at mid-span, fork supports (phi = 0, warping free). Closed form (derived from
  // E Iw phi'''' - GJ phi'' = 0 on each half with phi(0) = phi''(0) = 0, phi'(L/2) = 0 and
  // torque T/2): phi(x) = T/(2 GJ) [x - sinh(kx) / (k cosh(kL/2))] for x <= L/2, symmetric.
  // Section (the paper's Fig. 3 values are not legible in our copy of the paper): a
  // single-cell girder idealised with A = 8 m^2, Iy = 5 m^4, Iz = 30 m^4, J = 2 m^4 and
  // Iw = 125 m^6, giving kL = 4.9, where warping carries a large share of the torque.
  Section s;
  s.E = 30e9;
  s.set_poisson(0.15);
  s.A = 8.0;
  s.Iy = 5.0;
  s.Iz = 30.0;
  s.J = 2.0;
  s.Iw = 125.0;
  const double L = 60.0, T = 26.9e6;
  const int n = 30;
  const double GJ = s.G * s.J, k = std::sqrt(GJ / (s.E * s.Iw));
  auto vlasov = [&](double x) {
    const double y = std::min(x, L - x);
    return T / (2 * GJ) * (y - std::sinh(k * y) / (k * std::cosh(k * L / 2)));
  };
  auto solve = [&](const Section& sec) {
    Structure st = chain(sec, L, n);
    for (int e : {0, n})
      for (int d : {1, 2, 3}) st.fix(e, d);
    st.fix(0, 0);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
    f[kNodeDofs * (n / 2) + 3] = T;
    BeamState state = st.initial_state();
    REQUIRE(solve_static(st, state, f, 1).converged);
    return std::make_pair(st, state);
  };
  const auto [st, state] = solve(s);
  const double err = span_error(st, state, vlasov);
  INFO("kL = " << k * L << ", mid-span twist " << twist(state)[n / 2] << " rad, max error " << err);
  CHECK(err < 0.01);
  Section sv = s;
  sv.Iw = 0.0;
  const auto [st_sv, state_sv] = solve(sv);
  const double sv_err = span_error(st_sv, state_sv, vlasov);
  INFO("St Venant-only error against the Vlasov twist " << sv_err);
  CHECK(sv_err > 0.3);
}

TEST_CASE("shear-centre and centroid offsets couple bending, torsion and stretching",
          "[beam][verification]") {
  // Linear closed forms (small load), cantilever of length L, nodes on a reference line:
  // (a) tip force P along z at the reference line, shear centre at (ys, 0), Iw = 0: torque
  //     -ys P about the shear centre, phi(L) = -ys P L / GJ, and the reference line deflects
  //     w(L) = P L^3 / (3 EIy) + ys^2 P L / GJ; applying also the torque ys P (force through
  //     the shear centre) leaves no twist.
  // (b) axial tip force P at the reference line, centroid at (0, zc): constant moment, so
  //     w(L) = zc P L^2 / (2 EIy) (P L^2 / EIy = 1e-3 keeps tension stiffening negligible).
  // The root is clamped with the warping DOF fixed: the reference-line slope and phi' vanish,
  // so the shear-centre slope does too. 40 elements, tolerance 1 %.
  Section s = thin_rectangle(0.1, 0.004);
  s.E = 70e9;
  s.set_poisson(0.33);
  s.Iw = 0.0;
  const double L = 1.0;
  const int n = 40;
  auto cantilever = [&](const Section& sec) {
    Structure st = chain(sec, L, n);
    st.fix_all(0);
    return st;
  };
  {
    Section a = s;
    a.ys = 0.03;
    const Structure st = cantilever(a);
    const double P = 0.5, GJ = a.G * a.J, EIy = a.E * a.Iy;
    Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
    f[kNodeDofs * n + 2] = P;
    BeamState state = st.initial_state();
    REQUIRE(solve_static(st, state, f, 1).converged);
    const double phi = log_so3(state.R[n]).x(), w = state.x[n].z();
    const double phi_ref = -a.ys * P * L / GJ,
                 w_ref = P * L * L * L / (3 * EIy) + a.ys * a.ys * P * L / GJ;
    INFO("twist " << phi << " vs " << phi_ref << ", deflection " << w << " vs " << w_ref);
    CHECK(std::abs(phi - phi_ref) / std::abs(phi_ref) < 0.01);
    CHECK(std::abs(w - w_ref) / w_ref < 0.01);
    f[kNodeDofs * n + 3] = a.ys * P;
    BeamState through = st.initial_state();
    REQUIRE(solve_static(st, through, f, 1).converged);
    CHECK(std::abs(log_so3(through.R[n]).x()) < 1e-3 * std::abs(phi_ref));
  }
  {
    Section b = s;
    b.zc = 0.002;
    const Structure st = cantilever(b);
    const double EIy = b.E * b.Iy, P = 1e-3 * EIy / (L * L);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
    f[kNodeDofs * n + 0] = P;
    BeamState state = st.initial_state();
    REQUIRE(solve_static(st, state, f, 1).converged);
    const double w_ref = b.zc * P * L * L / (2 * EIy);
    INFO("eccentric axial load: w(L) = " << state.x[n].z() << " vs " << w_ref);
    CHECK(std::abs(state.x[n].z() - w_ref) / std::abs(w_ref) < 0.01);
  }
}

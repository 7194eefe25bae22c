// flapwing-beam dynamic case files: exact step counts, time functions of loads, a frame under
// a pulse load against the closed-form modal (Duhamel) solution, VTK series with a .pvd index,
// Rayleigh damping and prescribed motions from the case file.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "beam/case.hpp"
#include "beam/modal.hpp"
#include "mesh/error.hpp"

using namespace flapwing::beam;
using Catch::Contains;

namespace {
std::string out(const std::string& name) {
  return std::string(FLAPWING_BINARY_DIR) + "/" + name;
}

std::string run(const CaseSpec& spec, const std::string& name) {
  CaseSpec c = spec;
  c.output = out(name);
  std::ostringstream log;
  run_case(c, log);
  return log.str();
}

std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || !(std::isdigit(line[0]) || line[0] == '-')) continue;
    std::vector<double> r;
    std::stringstream ss(line);
    std::string tok;
    while (std::getline(ss, tok, ',')) r.push_back(std::stod(tok));
    rows.push_back(r);
  }
  return rows;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

// A steel portal frame, clamped at both column bases: columns 3 m, girder 4 m, 4 elements per
// member; a horizontal load at the top of the left column. Iy: in-plane bending (x-z plane),
// Iz: out of plane, so the first mode is the in-plane sway.
const std::string kPortal = R"(
[analysis]
type = "dynamic"
dt = DT
end_time = END
alpha = 0.0
vtk_every = 25
[section]
shape = "general"
A = 0.01
Iy = 1.0e-5
Iz = 4.0e-5
J = 2.0e-5
E = 2.0e11
nu = 0.3
rho = 7850.0
[[members]]
points = [[0.0, 0.0, 0.0], [0.0, 0.0, 3.0], [4.0, 0.0, 3.0], [4.0, 0.0, 0.0]]
elements = 4
[[supports]]
at = [0.0, 0.0, 0.0]
dofs = "all"
[[supports]]
at = [4.0, 0.0, 0.0]
dofs = "all"
[[loads]]
at = [0.0, 0.0, 3.0]
force = [1000.0, 0.0, 0.0]
time_function = FUNCTION
[monitor]
at = [0.0, 0.0, 3.0]
)";
}  // namespace

TEST_CASE("dt and end_time written to 12 digits give the intended step count", "[beam][unit]") {
  CHECK(step_count(1.0, 0.00166666666666) == 600);   // truncated 1/600
  CHECK(step_count(1.0, 0.001666666666667) == 600);  // rounded 1/600
  CHECK(step_count(2.25, 1.0e-3) == 2250);
  CHECK(step_count(1.0, 0.25) == 4);
  CHECK(step_count(1.0, 0.3) == 4);  // 3 steps of 0.3 and a last one of 0.1
  CHECK(step_count(0.1, 0.3) == 1);
  // A run: 600 steps (601 history rows with t = 0), ending on end_time.
  std::string text = replace(replace(replace(kPortal, "DT", "0.00166666666666"), "END", "1.0"),
                             "time_function = FUNCTION\n", "");
  text = replace(text, "vtk_every = 25", "output_every = 1");
  run(parse_case_text(text, "steps.toml"), "case_steps");
  const auto h = read_csv(out("case_steps") + "_history.csv");
  CHECK(h.size() == 601);
  CHECK(h.back()[0] == Approx(1.0).epsilon(1e-9));
  // Not a multiple: the last step is shorter and ends on end_time.
  text = replace(replace(text, "dt = 0.00166666666666", "dt = 0.3"), "end_time = 1.0",
                 "end_time = 1.0");
  run(parse_case_text(text, "steps.toml"), "case_steps_partial");
  const auto p = read_csv(out("case_steps_partial") + "_history.csv");
  REQUIRE(p.size() == 5);
  CHECK(p[3][0] == Approx(0.9));
  CHECK(p[4][0] == 1.0);
}

TEST_CASE("time functions of loads", "[beam][unit]") {
  TimeFunction f;
  CHECK(f(-1.0) == 1.0);
  f.kind = TimeFunction::Kind::ramp;
  f.start = 1.0;
  f.duration = 2.0;
  CHECK(f(0.5) == 0.0);
  CHECK(f(2.0) == 0.5);
  CHECK(f(5.0) == 1.0);
  f.kind = TimeFunction::Kind::pulse;
  CHECK(f(0.99) == 0.0);
  CHECK(f(1.0) == 1.0);
  CHECK(f(2.99) == 1.0);
  CHECK(f(3.0) == 0.0);
  f.kind = TimeFunction::Kind::sine;
  f.frequency = 0.25;
  f.phase = 0.0;
  CHECK(f(0.0) == 0.0);
  CHECK(f(2.0) == Approx(1.0));  // a quarter period after the start
  f.kind = TimeFunction::Kind::table;
  f.times = {0.0, 1.0, 3.0};
  f.values = {0.0, 2.0, -2.0};
  CHECK(f(-1.0) == 0.0);
  CHECK(f(0.5) == 1.0);
  CHECK(f(2.0) == 0.0);
  CHECK(f(9.0) == -2.0);
  // Case-file errors name the key.
  const std::string base = replace(replace(kPortal, "DT", "0.001"), "END", "0.01");
  auto bad = [&](const std::string& fn, const std::string& msg) {
    CHECK_THROWS_WITH(parse_case_text(replace(base, "FUNCTION", fn), "f.toml"), Contains(msg));
  };
  bad("{ type = \"ramp\" }", "missing key 'loads[0].time_function.duration'");
  bad("{ type = \"pulse\", duration = -1.0 }",
      "'loads[0].time_function.duration' = -1.000000 must be positive");
  bad("{ type = \"table\", times = [0.0, 0.0], values = [1.0, 2.0] }",
      "'loads[0].time_function.times' must increase strictly");
  bad("{ type = \"step\" }", "'loads[0].time_function.type' = 'step' is not one of constant");
  bad("{ type = \"sine\", frequency = 1.0, colour = 2 }",
      "unknown key 'loads[0].time_function.colour'");
  const std::string stat =
      replace(replace(base, "type = \"dynamic\"\ndt = 0.001\nend_time = 0.01\nalpha = 0.0\n",
                      "type = \"static\"\n"),
              "FUNCTION", "{ type = \"ramp\", duration = 1.0 }");
  CHECK_THROWS_WITH(parse_case_text(stat, "f.toml"),
                    Contains("'loads[0].time_function' is only valid in a dynamic analysis"));
}

TEST_CASE("portal frame under a triangular pulse matches the modal closed form",
          "[beam][verification]") {
  // Linear response of the discrete frame at rest to F g(t), g a symmetric triangular pulse
  // (0 -> 1 at t_d / 2 -> 0 at t_d): with M-orthonormal modes, q_n'' + w_n^2 q_n = phi_n^T F g,
  // and g = sum_k s_k (t - t_k)_+ (slopes 2/t_d, -4/t_d, 2/t_d at 0, t_d/2, t_d), so by the
  // ramp response of an undamped oscillator (Chopra, Dynamics of Structures, 2012, sec. 4.4 and
  // 4.9, Duhamel's integral) q_n = phi_n^T F sum_k s_k R_n(t - t_k),
  // R(tau) = (tau - sin(w tau) / w) / w^2. u = sum_n phi_n q_n over all modes. The sway load is
  // small (0.5 mm), so the co-rotational frame responds linearly; HHT with alpha = 0 at
  // T_1 / 200; tolerance 1 % of the peak sway over two periods.
  const std::string base = replace(replace(kPortal, "DT", "DTV"), "END", "ENDV");
  CaseSpec c = parse_case_text(
      replace(replace(replace(base, "DTV", "1.0"), "ENDV", "1.0"), "FUNCTION",
              "{ type = \"table\", times = [0.0, 0.5, 1.0], values = [0.0, 1.0, 0.0] }"),
      "portal.toml");
  const Structure st = build_structure(c);
  const Modes m = natural_modes(st, st.initial_state(), st.dofs());
  const double w1 = 2.0 * M_PI * m.frequency_hz[0], T1 = 2.0 * M_PI / w1;
  const double td = 0.5 * T1, dt = T1 / 200.0;
  std::ostringstream fn;
  fn.precision(15);
  fn << "{ type = \"table\", times = [0.0, " << td / 2 << ", " << td
     << "], values = [0.0, 1.0, 0.0] }";
  std::ostringstream dts, ends;
  dts.precision(15);
  ends.precision(15);
  dts << dt;
  ends << 400 * dt;
  c = parse_case_text(
      replace(replace(replace(base, "DTV", dts.str()), "ENDV", ends.str()), "FUNCTION", fn.str()),
      "portal.toml");
  run(c, "case_portal_pulse");
  const auto h = read_csv(out("case_portal_pulse") + "_history.csv");
  REQUIRE(h.size() == 401);
  const Eigen::VectorXd F = [&] {
    Eigen::VectorXd f = nodal_loads(c, st);  // the load pattern (t < 0: amplitudes)
    return f;
  }();
  const int node = c.monitor;
  const double t_k[3] = {0.0, 0.5 * td, td}, s_k[3] = {2.0 / td, -4.0 / td, 2.0 / td};
  auto exact = [&](double t) {
    double u = 0.0;
    for (int n = 0; n < m.shapes.cols(); ++n) {
      const double w = 2.0 * M_PI * m.frequency_hz[n], pf = m.shapes.col(n).dot(F);
      double q = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double tau = t - t_k[k];
        if (tau > 0.0) q += s_k[k] * (tau - std::sin(w * tau) / w) / (w * w);
      }
      u += m.shapes(kNodeDofs * node, n) * pf * q;
    }
    return u;
  };
  double err = 0.0, peak = 0.0;
  for (const auto& r : h) {
    const double u = r[4] - 0.0;  // tip_x of the monitor node, initially at x = 0
    peak = std::max(peak, std::abs(exact(r[0])));
    err = std::max(err, std::abs(u - exact(r[0])));
  }
  INFO("T1 = " << T1 << " s, peak sway " << peak << " m, max error " << err << " m");
  CHECK(peak > 1e-4);
  CHECK(err < 1e-2 * peak);
  // VTK series: every 25 steps and the last, indexed by the .pvd with their times.
  std::ifstream pvd(out("case_portal_pulse") + ".pvd");
  REQUIRE(pvd.good());
  std::string text((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Contains("file=\"case_portal_pulse_400.vtp\""));
  CHECK_THAT(text,
             Contains("<DataSet timestep=\"0\" part=\"0\" file=\"case_portal_pulse_0.vtp\"/>"));
  std::ifstream vtp(out("case_portal_pulse") + "_400.vtp");
  std::string first;
  std::getline(vtp, first);
  CHECK(first == "<?xml version=\"1.0\"?>");
}

TEST_CASE("case file: Rayleigh damping and prescribed motion", "[beam][verification]") {
  // The portal's sway after a pulse of T1 / 4 decays at the damping ratio of its first mode,
  // zeta = a_M / (2 w1) = 5 % (Chopra eq. 2.2.9: ratio of successive peaks
  // exp(2 pi zeta / sqrt(1 - zeta^2))); tolerance 3 % on the decrement over three periods.
  const std::string base = replace(replace(kPortal, "DT", "DTV"), "END", "ENDV");
  CaseSpec c0 = parse_case_text(replace(replace(replace(base, "DTV", "1.0"), "ENDV", "1.0"),
                                        "FUNCTION", "{ type = \"pulse\", duration = 0.001 }"),
                                "portal.toml");
  const Structure st = build_structure(c0);
  const Modes m = natural_modes(st, st.initial_state(), 1);
  const double w1 = 2.0 * M_PI * m.frequency_hz[0];
  const double T1 = 2.0 * M_PI / w1, zeta = 0.05;
  const int top = c0.monitor;
  CHECK(std::abs(m.shapes(kNodeDofs * top, 0)) > 10.0 * std::abs(m.shapes(kNodeDofs * top + 1, 0)));
  std::ostringstream text;
  text.precision(15);
  text << replace(
      replace(replace(base, "DTV", std::to_string(T1 / 200)), "ENDV", std::to_string(6 * T1)),
      "FUNCTION", "{ type = \"pulse\", duration = " + std::to_string(T1 / 4) + " }");
  const std::string damped = replace(
      text.str(), "alpha = 0.0", "alpha = 0.0\ndamping_mass = " + std::to_string(2 * zeta * w1));
  run(parse_case_text(damped, "portal.toml"), "case_portal_damped");
  const auto h = read_csv(out("case_portal_damped") + "_history.csv");
  // The largest sway in each period after the pulse (higher modes ride on the first).
  std::vector<double> peaks(5, 0.0);
  for (const auto& r : h) {
    const int j = static_cast<int>(std::floor((r[0] - T1 / 4) / T1));
    if (j >= 0 && j < 5) peaks[j] = std::max(peaks[j], r[4]);
  }
  REQUIRE(peaks.size() >= 4);
  const double delta = std::log(peaks[0] / peaks[3]) / 3.0,
               ref = 2.0 * M_PI * zeta / std::sqrt(1.0 - zeta * zeta);
  INFO("decrement " << delta << " vs " << ref);
  CHECK(std::abs(delta - ref) / ref < 3e-2);
  // Prescribed motion: the right column base driven sideways by a ramp to 1 mm; after the ramp
  // (and the decay of the transient, heavily damped) the base sits at 1 mm exactly.
  std::string moved = replace(damped, "[[loads]]", R"([[prescribed]]
at = [4.0, 0.0, 0.0]
dof = "ux"
value = 1.0e-3
time_function = { type = "ramp", duration = 0.05 }
[[loads]])");
  const CaseSpec cm = parse_case_text(moved, "portal.toml");
  run(cm, "case_portal_moved");
  std::ifstream nodes(out("case_portal_moved") + "_nodes.csv");
  std::string line;
  int base_node = -1;
  for (int i = 0; i < static_cast<int>(cm.nodes.size()); ++i)
    if ((cm.nodes[i] - Vec3(4.0, 0.0, 0.0)).norm() < 1e-12) base_node = i;
  REQUIRE(base_node >= 0);
  const auto rows = read_csv(out("case_portal_moved") + "_nodes.csv");
  CHECK(rows[base_node][4] == Approx(4.001).epsilon(1e-12));
  CHECK(rows[base_node][6] == Approx(0.0).margin(1e-15));
  // A prescribed rotation needs the node's other rotations held.
  const std::string rotated =
      replace(replace(moved, "dof = \"ux\"", "dof = \"ry\""),
              "at = [4.0, 0.0, 0.0]\ndofs = \"all\"", "at = [4.0, 0.0, 0.0]\ndofs = [\"ux\"]");
  CHECK_THROWS_WITH(parse_case_text(rotated, "portal.toml"),
                    Contains("a prescribed rotation needs the other rotations"));
}

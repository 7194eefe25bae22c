// flapwing-beam case files for static paths and stability: members, arcs and joints, step
// cutting, arc length through a limit point, linear buckling with warping, modes of an unstable
// state. Each case is run through parse_case_text + run_case and checked on its CSV output
// against the published or closed-form value named in the test.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "beam/case.hpp"
#include "mesh/error.hpp"

using namespace flapwing::beam;
using Catch::Contains;

namespace {
// Runs a case (output under the build directory) and returns the log.
std::string run(const std::string& text, const std::string& name) {
  CaseSpec c = parse_case_text(text, name + ".toml");
  c.output = std::string(FLAPWING_BINARY_DIR) + "/" + name;
  std::ostringstream log;
  run_case(c, log);
  return log.str();
}

// Numeric rows of a CSV (header and '#' lines skipped).
std::vector<std::vector<double>> read_csv(const std::string& name, const std::string& suffix) {
  std::ifstream in(std::string(FLAPWING_BINARY_DIR) + "/" + name + suffix);
  REQUIRE(in.good());
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || !(std::isdigit(line[0]) || line[0] == '-')) continue;
    std::vector<double> r;
    std::stringstream ss(line);
    std::string tok;
    while (std::getline(ss, tok, ',')) r.push_back(std::stod(tok));
    rows.push_back(r);
  }
  return rows;
}

// Bathe & Bolourchi (1979): 1 x 1 square, E = 1e7, nu = 0, GJ = EI (beam_benchmarks.md item 1).
const char* kSquare = R"(
shape = "general"
A = 1.0
Iy = 0.0833333333333333
Iz = 0.0833333333333333
J = 0.166666666666667
E = 1.0e7
nu = 0.0
)";
}  // namespace

TEST_CASE("case file: 45-degree bend as an arc member", "[beam][verification]") {
  // Bathe & Bolourchi (1979) 45-degree bend, R = 100, 8 elements, dead tip load normal to the
  // plane; tip positions of Simo & Vu-Quoc (1986), Table 1 (beam_benchmarks.md item 1):
  // P = 300: (22.33, 58.84, 40.08), P = 600: (15.79, 47.23, 53.37). Load steps 150 up to 600,
  // tolerance 0.5 % per coordinate (the library test of the same bend agrees to 0.3 %). The
  // arc turns right-handed about `normal`: from (0, 0, 0) about (100, 0, 0) towards +y.
  const std::string text = std::string(R"(
[analysis]
type = "static"
load_steps = 4
[section])") + kSquare + R"(
[[members]]
type = "arc"
start = [0.0, 0.0, 0.0]
center = [100.0, 0.0, 0.0]
angle_deg = 45.0
normal = [0.0, 0.0, -1.0]
elements = 8
[[supports]]
at = [0.0, 0.0, 0.0]
dofs = "all"
[[loads]]
node = -1
force = [0.0, 0.0, 600.0]
)";
  run(text, "case_bend45");
  const auto path = read_csv("case_bend45", "_path.csv");
  REQUIRE(path.size() == 4);
  const Vec3 tip0(100.0 - 100.0 * std::cos(M_PI / 4), 100.0 * std::sin(M_PI / 4), 0.0);
  const Vec3 ref[2] = {Vec3(22.33, 58.84, 40.08), Vec3(15.79, 47.23, 53.37)};
  for (int k = 0; k < 2; ++k) {
    const auto& row = path[2 * k + 1];  // lambda = 0.5 and 1
    const Vec3 tip = tip0 + Vec3(row[4], row[5], row[6]);
    INFO("P = " << 600 * row[1] << ": tip " << tip.transpose() << " vs " << ref[k].transpose());
    for (int d = 0; d < 3; ++d) CHECK(std::abs(tip[d] - ref[k][d]) / ref[k][d] < 5e-3);
  }
}

TEST_CASE("case file: step cutting rolls a cantilever into a circle in one load step",
          "[beam][verification]") {
  // End moment M = 2 pi EI / L: the tip returns to the root (beam_benchmarks.md item 2). One
  // requested load step: Newton from the straight beam fails, the step is halved until it
  // converges and the increments grow back (the path CSV counts the cuts).
  const std::string text = std::string(R"(
[analysis]
type = "static"
load_steps = 1
[section])") + kSquare + R"(
[mesh]
start = [0.0, 0.0, 0.0]
end = [10.0, 0.0, 0.0]
elements = 20
[[supports]]
node = 0
dofs = "all"
[[loads]]
node = -1
moment = [0.0, 0.0, 523598.775598299]
)";  // 2 pi EI / L = 2 pi 8.33333e5 / 10
  const std::string log = run(text, "case_circle");
  const auto path = read_csv("case_circle", "_path.csv");
  REQUIRE(path.size() > 1);
  int cuts = 0;
  for (const auto& r : path) cuts += int(r[3]);
  INFO(log);
  CHECK(cuts >= 1);
  CHECK(path.back()[1] == 1.0);
  // Tip displacement = root - tip position: (-10, 0, 0) to 1e-4 L.
  CHECK(std::abs(path.back()[4] + 10.0) < 1e-3);
  CHECK(std::abs(path.back()[5]) < 1e-3);
}

TEST_CASE("case file: Lee's frame traced through its limit point by arc length",
          "[beam][verification]") {
  // Lee's frame (Lee, Manuel & Rossow 1968): two members of length 120 joined at a rigid corner,
  // pinned at (0, 0) and (120, 120), E = 720, A = 6, I = 2, a vertical load P on the beam 24
  // from the corner. Limit load P_max = 1.854 (P L^2 / EI = 18.5; Schweizerhof & Wriggers 1986,
  // also Battini & Pacoste 2002), after which the path snaps back with the load falling. In
  // plane: ux, uy, rz free. 10 elements per member (the beam graded 2 + 8 around the load).
  const std::string text = R"(
[analysis]
type = "static"
control = "arc_length"
[control]
arc_length = 2.0
max_steps = 120
at = [24.0, 120.0, 0.0]
dof = "uy"
max_displacement = 75.0
[section]
shape = "general"
A = 6.0
Iy = 2.0
Iz = 2.0
J = 4.0
E = 720.0
nu = 0.3
[[members]]
points = [[0.0, 0.0, 0.0], [0.0, 120.0, 0.0]]
elements = 10
y_axis = [0.0, 0.0, 1.0]
[[members]]
points = [[0.0, 120.0, 0.0], [24.0, 120.0, 0.0], [120.0, 120.0, 0.0]]
elements = 4
y_axis = [0.0, 0.0, 1.0]
[[supports]]
node = "all"
dofs = ["uz", "rx", "ry"]
[[supports]]
at = [0.0, 0.0, 0.0]
dofs = ["ux", "uy"]
[[supports]]
at = [120.0, 120.0, 0.0]
dofs = ["ux", "uy"]
[[loads]]
at = [24.0, 120.0, 0.0]
force = [0.0, -1.0, 0.0]
[monitor]
at = [24.0, 120.0, 0.0]
)";
  const std::string log = run(text, "case_lee");
  const auto path = read_csv("case_lee", "_path.csv");
  REQUIRE(path.size() > 10);
  size_t peak = 0;
  for (size_t k = 0; k < path.size(); ++k)
    if (path[k][1] > path[peak][1]) peak = k;
  INFO("peak load " << path[peak][1] << " at step " << path[peak][0] << ", vertical displacement "
                    << path[peak][5] << "; last " << path.back()[1] << " at " << path.back()[5]);
  CHECK(std::abs(path[peak][1] - 1.854) / 1.854 < 1e-2);
  // Traced through: the load falls well below the peak while the deflection grows.
  CHECK(path.back()[1] < 0.5 * path[peak][1]);
  CHECK(path.back()[5] < path[peak][5]);
}

TEST_CASE("case file: lateral-torsional buckling with warping", "[beam][verification]") {
  // Simply supported I-beam (IPE 300-like centre-line dimensions), fork supports, uniform
  // moment: M_cr = (pi/L) sqrt(E Iz G J (1 + pi^2 E Iw / (G J L^2))) (Timoshenko & Gere 1961,
  // sec. 6.2, eq. 6-22; beam_benchmarks.md item 5); tolerance 1 %. Without the warping term the
  // buckling moment would be 29 % lower at L = 6 m.
  const std::string text = R"(
[analysis]
type = "buckling"
modes = 2
[section]
shape = "i"
h = 0.2893
b = 0.150
tf = 0.0107
tw = 0.0071
E = 210e9
nu = 0.3
[mesh]
start = [0.0, 0.0, 0.0]
end = [6.0, 0.0, 0.0]
elements = 20
[[supports]]
node = 0
dofs = ["ux", "uy", "uz", "rx"]
[[supports]]
node = -1
dofs = ["uy", "uz", "rx"]
[[loads]]
node = 0
moment = [0.0, -1.0e4, 0.0]
[[loads]]
node = -1
moment = [0.0, 1.0e4, 0.0]
)";
  run(text, "case_ltb");
  const auto b = read_csv("case_ltb", "_buckling.csv");
  REQUIRE(b.size() == 2);
  const Section s = [] {
    Section x = i_section(0.2893, 0.150, 0.0107, 0.0071);
    x.E = 210e9;
    x.set_poisson(0.3);
    return x;
  }();
  const double L = 6.0;
  const double Mcr =
      M_PI / L *
      std::sqrt(s.E * s.Iz * s.G * s.J * (1.0 + M_PI * M_PI * s.E * s.Iw / (s.G * s.J * L * L)));
  INFO("M_cr " << b[0][1] * 1e4 << " vs " << Mcr);
  CHECK(std::abs(b[0][1] * 1e4 - Mcr) / Mcr < 1e-2);
  // The buckling shape: translations and rotations each scaled to 1 at their largest.
  const auto shapes = read_csv("case_ltb", "_buckling_shapes.csv");
  double umax = 0.0, rmax = 0.0;
  for (const auto& r : shapes)
    if (r[0] == 1.0) {
      umax = std::max(umax, Vec3(r[2], r[3], r[4]).norm());
      rmax = std::max(rmax, Vec3(r[5], r[6], r[7]).norm());
    }
  CHECK(umax == Approx(1.0));
  CHECK(rmax == Approx(1.0));
}

TEST_CASE("case file: modes of a column above its Euler load are reported unstable",
          "[beam][verification]") {
  // Pinned-pinned column under axial compression P: omega_1^2 = (pi/L)^4 EI/(rho A) (1 - P/P_E),
  // P_E = pi^2 EI / L^2 (e.g. Meirovitch 2001, Fundamentals of Vibrations, sec. 8.13 with an
  // axial force). At P = 1.5 P_E: omega_1^2 = -0.5 (pi/L)^4 EI/(rho A) < 0, reported as a
  // negative eigenvalue with a warning (tolerance 1 %, 20 elements). EA = 1e10 keeps the
  // shortening (3e-4) out of the comparison.
  const double L = 2.0, EI = 1e7 / 12.0, rhoA = 1.0;
  const double PE = M_PI * M_PI * EI / (L * L), w0sq = std::pow(M_PI / L, 4) * EI / rhoA;
  std::ostringstream text;
  text.precision(15);
  text << R"(
[analysis]
type = "modal"
modes = 3
[section]
shape = "general"
A = 1000.0
Iy = 0.0833333333333333
Iz = 0.0833333333333333
J = 0.166666666666667
E = 1.0e7
nu = 0.0
rho = 1.0e-3
[mesh]
start = [0.0, 0.0, 0.0]
end = [2.0, 0.0, 0.0]
elements = 20
[[supports]]
node = 0
dofs = ["ux", "uy", "uz", "rx"]
[[supports]]
node = -1
dofs = ["uy", "uz"]
[[loads]]
node = -1
force = [)"
       << -1.5 * PE << R"(, 0.0, 0.0]
)";
  const std::string log = run(text.str(), "case_unstable");
  INFO(log);
  CHECK_THAT(log, Contains("warning"));
  const auto m = read_csv("case_unstable", "_modes.csv");
  REQUIRE(m.size() == 3);
  // Two bending planes (y and z) buckle alike: the two lowest eigenvalues.
  for (int k = 0; k < 2; ++k) {
    CHECK(m[k][2] == Approx(-0.5 * w0sq).epsilon(1e-2));
    CHECK(m[k][1] == Approx(-std::sqrt(0.5 * w0sq) / (2 * M_PI)).epsilon(1e-2));
  }
  CHECK(m[2][2] > 0.0);
}

TEST_CASE("case file: geometry, joints and their errors", "[beam][unit]") {
  const std::string portal = R"(
[analysis]
type = "static"
[sections]
[[sections]]
name = "column"
shape = "rectangle"
b = 0.2
t = 0.1
E = 2e11
nu = 0.3
[[sections]]
name = "girder"
shape = "rectangle"
b = 0.3
t = 0.1
E = 2e11
nu = 0.3
[[members]]
points = [[0.0, 0.0, 0.0], [0.0, 0.0, 3.0], [4.0, 0.0, 3.0], [4.0, 0.0, 0.0]]
elements = 4
grading = 2.0
section = "column"
[[supports]]
at = [0.0, 0.0, 0.0]
dofs = "all"
)";
  // [sections] and [[sections]] in one file is a TOML error; the valid portal below.
  CHECK_THROWS_AS(parse_case_text(portal, "portal.toml"), flapwing::InputError);
  std::string ok = portal;
  ok.erase(ok.find("[sections]\n"), 11);
  const CaseSpec c = parse_case_text(ok, "portal.toml");
  CHECK(c.nodes.size() == 13);  // 3 segments x 4 elements, joints shared
  CHECK(c.elements.size() == 12);
  // Grading 2: the last element of a segment is twice the first, lengths in geometric ratio.
  const double l1 = (c.nodes[1] - c.nodes[0]).norm(), l4 = (c.nodes[4] - c.nodes[3]).norm();
  CHECK(l4 / l1 == Approx(2.0));
  CHECK((c.nodes[4] - Vec3(0.0, 0.0, 3.0)).norm() < 1e-12);
  auto bad = [&](const std::string& from, const std::string& to, const std::string& msg) {
    std::string t = ok;
    const size_t p = t.find(from);
    REQUIRE(p != std::string::npos);
    t.replace(p, from.size(), to);
    CHECK_THROWS_WITH(parse_case_text(t, "portal.toml"), Contains(msg));
  };
  bad("section = \"column\"", "section = \"beam\"",
      "'members[0].section' = 'beam' is not the name of a [[sections]] entry");
  bad("section = \"column\"\n", "",
      "'members[0].section' is required: there is no [section] and several [[sections]]");
  bad("at = [0.0, 0.0, 0.0]", "at = [0.0, 0.0, 0.5]",
      "'supports[0].at' = (0, 0, 0.5) is not a node");
  bad("grading = 2.0", "grading = -1.0", "'members[0].grading' must be positive");
  bad("elements = 4", "elements = 0", "'members[0].elements' must be at least 1");
  bad("[[members]]", "[[members]]\ntype = \"spline\"",
      "'members[0].type' = 'spline' is not one of line, arc");
  // The default y axis (0, 1, 0) of a member along y.
  bad("[4.0, 0.0, 0.0]]", "[4.0, 0.0, 0.0], [4.0, 2.0, 0.0]]",
      "'members[0].y_axis' is parallel to the element axis");
}

TEST_CASE("case file: stepped cantilever with a section per member, prescribed tip motion",
          "[beam][verification]") {
  // Two members, I1 on [0, a] and I2 on [a, L], joined at x = a, tip load P: by virtual work
  // (e.g. Gere & Timoshenko, Mechanics of Materials, sec. 9.9)
  //   delta = P / (3 E) [(L^3 - (L - a)^3) / I1 + (L - a)^3 / I2].
  // Small load (delta / L ~ 1e-4): tolerance 1e-3. Then the same tip deflection prescribed
  // (load control, no load) gives the same deflected shape: a tip load is the only force.
  const std::string text = R"(
[analysis]
type = "static"
load_steps = 2
[[sections]]
name = "thick"
shape = "general"
A = 0.01
Iy = 2.0e-6
Iz = 2.0e-6
J = 4.0e-6
E = 2.0e11
nu = 0.3
[[sections]]
name = "thin"
shape = "general"
A = 0.005
Iy = 5.0e-7
Iz = 5.0e-7
J = 1.0e-6
E = 2.0e11
nu = 0.3
[[members]]
points = [[0.0, 0.0, 0.0], [1.2, 0.0, 0.0]]
elements = 6
section = "thick"
[[members]]
points = [[1.2, 0.0, 0.0], [2.0, 0.0, 0.0]]
elements = 4
grading = 0.5
section = "thin"
[[supports]]
at = [0.0, 0.0, 0.0]
dofs = "all"
LOAD
)";
  const double P = 100.0, E = 2e11, L = 2.0, a = 1.2, I1 = 2e-6, I2 = 5e-7;
  const double delta =
      P / (3.0 * E) * ((std::pow(L, 3) - std::pow(L - a, 3)) / I1 + std::pow(L - a, 3) / I2);
  std::string loaded = text;
  loaded.replace(loaded.find("LOAD"), 4, "[[loads]]\nnode = -1\nforce = [0.0, 0.0, 100.0]\n");
  run(loaded, "case_stepped");
  const auto nodes = read_csv("case_stepped", "_nodes.csv");
  REQUIRE(nodes.size() == 11);
  INFO("tip deflection " << nodes.back()[6] << " vs " << delta);
  CHECK(nodes.back()[6] == Approx(delta).epsilon(1e-3));
  std::ostringstream p;
  p.precision(15);
  p << "[[prescribed]]\nnode = -1\ndof = \"uz\"\nvalue = " << nodes.back()[6] << '\n';
  std::string moved = text;
  moved.replace(moved.find("LOAD"), 4, p.str());
  run(moved, "case_stepped_moved");
  const auto m = read_csv("case_stepped_moved", "_nodes.csv");
  REQUIRE(m.size() == 11);
  for (size_t i = 0; i < m.size(); ++i) CHECK(m[i][6] == Approx(nodes[i][6]).margin(1e-6 * delta));
}

// flapwing-beam case files: bad input is an InputError whose message names the key; a valid
// static case runs and writes its CSV and VTK files.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "beam/case.hpp"
#include "mesh/error.hpp"

using namespace flapwing::beam;
using Catch::Contains;

namespace {
const std::string kValid = R"(
[analysis]
type = "static"
load_steps = 3
[section]
shape = "general"
A = 1.0
Iy = 0.0833333333
Iz = 0.0833333333
J = 0.1666666667
E = 1.0e7
nu = 0.0
[mesh]
start = [0.0, 0.0, 0.0]
end = [10.0, 0.0, 0.0]
elements = 10
[[supports]]
node = 0
dofs = "all"
[[loads]]
node = -1
force = [0.0, 0.0, 100.0]
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

void expect_error(const std::string& text, const std::string& fragment) {
  INFO("expecting an InputError containing: " << fragment);
  CHECK_THROWS_AS(parse_case_text(text, "case.toml"), flapwing::InputError);
  CHECK_THROWS_WITH(parse_case_text(text, "case.toml"), Contains(fragment));
}
}  // namespace

TEST_CASE("invalid case files are input errors naming the key", "[beam][unit]") {
  REQUIRE_NOTHROW(parse_case_text(kValid, "case.toml"));
  expect_error(replace(kValid, "Iy = 0.0833333333", "Iy = -1.0"),
               "section.Iy = -1 must be positive");
  expect_error(replace(kValid, "E = 1.0e7", "E = 0.0"), "section.E = 0 must be positive");
  expect_error(replace(kValid, "E = 1.0e7\n", ""), "missing material: key 'section.E'");
  expect_error(replace(kValid, "nu = 0.0\n", ""),
               "missing material: key 'section.G' or 'section.nu'");
  expect_error(replace(kValid, "end = [10.0, 0.0, 0.0]", "end = [0.0, 0.0, 0.0]"),
               "'mesh.end' equals 'mesh.start': zero-length elements");
  expect_error(replace(kValid, "elements = 10", "elements = 10\ncolour = 3"),
               "unknown key 'mesh.colour'");
  expect_error(replace(kValid, "load_steps = 3", "load_step = 3"),
               "unknown key 'analysis.load_step'");
  expect_error(replace(kValid, "[mesh]", "[meshes]"), "unknown key 'meshes'");
  expect_error(replace(kValid, "type = \"static\"", "type = \"quasi\""),
               "'analysis.type' = 'quasi' is not one of static, dynamic, modal");
  expect_error(replace(kValid, "node = -1", "node = 11"), "'loads[0].node' = 11 is outside 0..10");
  expect_error(replace(kValid, "dofs = \"all\"", "dofs = [\"ux\", \"twist\"]"),
               "'supports[0].dofs' entry 'twist'");
  expect_error(replace(kValid, "shape = \"general\"", "shape = \"tube\""),
               "'section.shape' = 'tube'");
  expect_error(replace(kValid, "type = \"static\"\nload_steps = 3",
                       "type = \"dynamic\"\ndt = 1e-3\nend_time = 0.1"),
               "'section.rho' must be positive for a dynamic analysis");
  expect_error(replace(kValid, "type = \"static\"\nload_steps = 3",
                       "type = \"dynamic\"\ndt = 1e-3\nend_time = 0.1\nalpha = 0.2"),
               "'analysis.alpha' must lie in [-1/3, 0]");
  expect_error(replace(kValid, "A = 1.0", "A = \"big\""), "'section.A' must be a number");
  expect_error(replace(kValid, "[section]", "[section\n"), "case.toml:");
}

TEST_CASE("analysis.mass selects the inertia", "[beam][unit]") {
  const std::string dynamic = replace(replace(kValid, "type = \"static\"\nload_steps = 3",
                                              "type = \"dynamic\"\ndt = 1e-3\nend_time = 0.1"),
                                      "nu = 0.0", "nu = 0.0\nrho = 1.0");
  CHECK(parse_case_text(dynamic, "case.toml").mass == MassModel::corotated);  // the default
  const std::pair<const char*, MassModel> options[] = {{"consistent", MassModel::consistent},
                                                       {"corotated", MassModel::corotated},
                                                       {"constant", MassModel::constant}};
  for (const auto& [name, model] : options)
    CHECK(parse_case_text(replace(dynamic, "end_time = 0.1",
                                  "end_time = 0.1\nmass = \"" + std::string(name) + "\""),
                          "case.toml")
              .mass == model);
  expect_error(replace(dynamic, "end_time = 0.1", "end_time = 0.1\nmass = \"lumped\""),
               "'analysis.mass' = 'lumped' is not one of consistent, corotated, constant");
}

TEST_CASE("a static case runs and writes CSV and VTK", "[beam][unit]") {
  CaseSpec c = parse_case_text(kValid, "case.toml");
  c.output = std::string(FLAPWING_BINARY_DIR) + "/beam_case_test";
  std::ostringstream log;
  run_case(c, log);
  std::ifstream csv(c.output + "_steps.csv"), vtk(c.output + ".vtk");
  REQUIRE(csv.good());
  REQUIRE(vtk.good());
  std::string line, last;
  while (std::getline(csv, line)) last = line;
  CHECK(last.rfind("3,1,", 0) == 0);  // third step, load factor 1
  std::getline(vtk, line);
  CHECK(line == "# vtk DataFile Version 3.0");
  // Small load: the tip deflection is the Euler-Bernoulli P L^3 / (3 EI) = 0.04 within 0.5 %.
  std::ifstream nodes(c.output + "_nodes.csv");
  while (std::getline(nodes, line)) last = line;
  double v[11];
  std::stringstream ss(last);
  for (double& x : v) {
    std::string tok;
    std::getline(ss, tok, ',');
    x = std::stod(tok);
  }
  CHECK(v[6] == Approx(100.0 * 1000.0 / (3.0 * 1e7 / 12.0)).epsilon(5e-3));
}

TEST_CASE("root_motion.frame = floating with pitch runs and writes absolute positions",
          "[beam][unit]") {
  // The plate of examples/plate-plunge with plunge and 20 degrees of pitch about the
  // quarter-chord axis for 0.1 s (alpha = 0, dt = 1 ms): the floating-frame run (eq. 34) writes
  // absolute final positions, which agree with the absolute-frame run to 1e-5 m (observed
  // 2.4e-8 m; the tip has moved ~0.015 m).
  const std::string text = R"(
[analysis]
type = "dynamic"
dt = 1.0e-3
end_time = 0.1
alpha = 0.0
output_every = 10
[section]
shape = "rectangle"
b = 0.1
t = 0.001
E = 210e9
nu = 0.3
rho = 7800.0
[mesh]
start = [0.0, 0.0, 0.0]
end = [0.3, 0.0, 0.0]
elements = 10
[root_motion]
plunge_amplitude = 0.0175
pitch_amplitude_deg = 20.0
frequency = 1.78
pitch_axis = [1.0, 0.0, 0.0]
pivot = [0.0, -0.025, 0.0]
frame = "FRAME"
)";
  auto tip = [&](const std::string& frame) {
    CaseSpec c = parse_case_text(replace(text, "FRAME", frame), "case.toml");
    CHECK(c.floating_frame == (frame == "floating"));
    c.output = std::string(FLAPWING_BINARY_DIR) + "/beam_case_frame_" + frame;
    std::ostringstream log;
    run_case(c, log);
    std::ifstream nodes(c.output + "_nodes.csv");
    std::string line, last;
    while (std::getline(nodes, line)) last = line;
    double v[11];
    std::stringstream ss(last);
    for (double& x : v) {
      std::string tok;
      std::getline(ss, tok, ',');
      x = std::stod(tok);
    }
    return Eigen::Vector3d(v[4], v[5], v[6]);
  };
  const Eigen::Vector3d a = tip("absolute"), f = tip("floating");
  INFO("absolute tip " << a.transpose() << ", floating tip " << f.transpose() << ", difference "
                       << (a - f).norm());
  CHECK((a - f).norm() < 1e-5);
  CHECK((a - Eigen::Vector3d(0.3, 0.0, 0.0)).norm() > 0.01);
}

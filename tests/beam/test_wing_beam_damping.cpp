// [structure] damping_mass / damping_stiffness of the FSI beam: the default is undamped, and the
// settings reach the HHT integrator as Rayleigh coefficients (the same response as HhtAlpha
// with those coefficients; the closed-form check of the damping itself is test_damping.cpp).
#include <catch2/catch.hpp>

#include "beam/hht.hpp"
#include "coupling/wing_beam.hpp"

using namespace flapwing;

namespace {
// Tip deflection history of the wing beam under a tip load held for 5 steps, then released.
std::vector<double> wing_history(const std::string& extra) {
  const io::Settings s = io::Settings::parse("[structure]\nmodel = \"beam\"\n" + extra, "test");
  mesh::RigidMotion motion;  // at rest
  coupling::WingBeam wb(s, motion);
  wb.start(0.0);
  std::vector<double> z;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(wb.structure().dofs());
  const int tip = wb.nodes() - 1;
  for (int k = 0; k < 60; ++k) {
    f[beam::kNodeDofs * tip + 2] = k < 5 ? 0.05 : 0.0;
    REQUIRE(wb.solve(2e-3, f).converged);
    wb.accept();
    z.push_back(wb.accepted().x[tip].z());
  }
  return z;
}

std::vector<double> hht_history(const coupling::WingBeam& wb, double aM, double bK) {
  beam::HhtOptions o;  // the [structure] defaults: alpha -0.05, tolerance 1e-8
  o.rayleigh_mass = aM;
  o.rayleigh_stiffness = bK;
  beam::HhtAlpha hht(wb.structure(), o);
  hht.set_root_motion(beam::RootMotion{}, {0});
  hht.initialize(beam::rigid_frame_state(wb.structure(), beam::RootMotion{}, 0.0));
  std::vector<double> z;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(wb.structure().dofs());
  const int tip = wb.nodes() - 1;
  for (int k = 0; k < 60; ++k) {
    f[beam::kNodeDofs * tip + 2] = k < 5 ? 0.05 : 0.0;
    hht.set_loads(f);
    hht.step(2e-3);
    z.push_back(hht.current().x[tip].z());
  }
  return z;
}
}  // namespace

TEST_CASE("FSI beam: Rayleigh damping from [structure]", "[beam][unit]") {
  const io::Settings s = io::Settings::parse("[structure]\nmodel = \"beam\"\n", "test");
  CHECK(s.real("structure.damping_mass") == 0.0);
  CHECK(s.real("structure.damping_stiffness") == 0.0);
  coupling::WingBeam wb(s, mesh::RigidMotion{});
  const std::vector<double> undamped = wing_history(""),
                            damped = wing_history("damping_mass = 4.0\ndamping_stiffness = 1e-3\n");
  const std::vector<double> ref0 = hht_history(wb, 0.0, 0.0), ref = hht_history(wb, 4.0, 1e-3);
  double diff = 0.0, effect = 0.0, scale = 0.0;
  for (size_t k = 0; k < damped.size(); ++k) {
    scale = std::max(scale, std::abs(undamped[k] - wb.reference()[0].z()));
    CHECK(undamped[k] == Approx(ref0[k]).margin(1e-12));
    diff = std::max(diff, std::abs(damped[k] - ref[k]));
    effect = std::max(effect, std::abs(damped[k] - undamped[k]));
  }
  INFO("max |damped - HhtAlpha| " << diff << ", damping effect " << effect << ", amplitude "
                                  << scale);
  CHECK(diff < 1e-12);
  CHECK(effect > 0.05 * scale);
  CHECK_THROWS(io::Settings::parse("[structure]\ndamping_mass = -1.0\n", "test"));
}

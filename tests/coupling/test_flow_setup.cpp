// The typed boundary between the case settings and the flow solver (coupling/flow_setup.cpp):
// every FlowConfig field the schema (io/settings_schema.cpp) has a default for is filled from it,
// so the schema is the one place of the program's defaults, and a FlowConfig that misses a
// field is refused by solver::validate with the field's name.
#include <catch2/catch.hpp>

#include "coupling/flow_setup.hpp"
#include "mesh/error.hpp"

using Catch::Matchers::Contains;
using namespace flapwing;

TEST_CASE("flow setup: the schema's defaults give a valid FlowConfig with those values", "[unit]") {
  const io::Settings s = io::Settings::parse("", "defaults");
  const solver::FlowConfig c = coupling::flow_config(s);
  CHECK_NOTHROW(solver::validate(c));
  CHECK(c.cfl == s.real("numerics.cfl"));
  CHECK(c.cfl_start == s.real("numerics.cfl_start"));
  CHECK(c.cfl_ramp == s.integer("numerics.cfl_ramp"));
  CHECK(c.unsteady_floor_length == s.real("numerics.unsteady_floor_length"));
  CHECK(c.anderson_depth == s.integer("numerics.anderson_depth"));
  CHECK(c.viscous_time_step_weight == s.real("numerics.viscous_time_step_weight"));
  CHECK(c.ur_epsilon == s.real("numerics.ur_epsilon"));
  CHECK(c.gas.mach == s.real("flow.mach"));
  CHECK(c.second_order);
  CHECK(c.viscous);
  CHECK(c.implicit_viscous);
  CHECK(c.dissipation_floors == solver::DissipationFloors::Steady);
  CHECK(c.far_field_ur == solver::FarFieldUr::Dissipation);
  CHECK(c.sweep_order == std::array<int, 3>{0, 1, 2});
  CHECK(c.residual_norm == solver::ResidualNorm::Plain);
}

TEST_CASE("flow setup: a FlowConfig with a field left out is refused, naming it", "[unit]") {
  solver::FlowConfig c = coupling::flow_config(io::Settings::parse("", "defaults"));
  c.cfl = 0.0;
  CHECK_THROWS_WITH(solver::validate(c), Contains("FlowConfig.cfl = 0"));
  c = coupling::flow_config(io::Settings::parse("", "defaults"));
  c.sweep_order = {0, 0, 0};
  CHECK_THROWS_WITH(solver::validate(c), Contains("sweep_order"));
  c = coupling::flow_config(io::Settings::parse("[time]\nmode = \"unsteady\"\n", "case"));
  c.dt = 0.0;
  CHECK_THROWS_WITH(solver::validate(c), Contains("FlowConfig.dt"));
  CHECK_THROWS_WITH(solver::validate(solver::FlowConfig{}), Contains("FlowConfig.cfl"));
}

#pragma once
// The flow settings the solver tests were measured with. solver::FlowConfig has no defaults of
// its own (the program's are in io/settings_schema.cpp); these are the values every solver
// test and the flow verification cases start from and then change what they vary. They differ
// from the program's defaults in the pseudo-time iteration only (CFL 20 without a ramp, unsteady
// floor length 1, no Anderson mixing), which changes the path of an iteration, not the solution
// it converges to.
#include "solver/flow_config.hpp"

namespace flapwing::test {

inline solver::FlowConfig recorded_config() {
  solver::FlowConfig c;
  c.second_order = true;
  c.viscous = true;
  c.cfl = 20.0;
  c.viscous_time_step_weight = 0.5;
  c.cfl_start = 0.0;
  c.cfl_ramp = 0;
  c.ur_epsilon = 1.0;
  c.ur_stagnation = 0.0;
  c.dissipation_floors = solver::DissipationFloors::Steady;
  c.unsteady_floor_length = 1.0;
  c.far_field_ur = solver::FarFieldUr::Dissipation;
  c.sweep_order = {0, 1, 2};
  c.unsteady = false;
  c.dt = 0.0;
  c.implicit_viscous = true;
  c.implicit = solver::ImplicitOperator::Block;
  c.impermeable_walls = false;
  c.anderson_depth = 0;
  c.residual_norm = solver::ResidualNorm::Plain;
  return c;
}

}  // namespace flapwing::test

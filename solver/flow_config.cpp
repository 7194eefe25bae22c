#include "solver/flow_config.hpp"

#include <algorithm>
#include <sstream>

#include "mesh/error.hpp"

namespace flapwing::solver {

namespace {

// InputError "FlowConfig.<field> = <value>: <what>" unless ok.
void require(bool ok, const char* field, double value, const char* what) {
  if (ok) return;
  std::ostringstream o;
  o << "FlowConfig." << field << " = " << value << ": " << what
    << " (the program sets it from the case settings, io/settings_schema.cpp)";
  throw InputError(o.str());
}

}  // namespace

void validate(const FlowConfig& cfg) {
  require(cfg.gas.mach > 0.0, "gas.mach", cfg.gas.mach, "must be positive");
  require(cfg.cfl > 0.0, "cfl", cfg.cfl, "must be positive");
  require(cfg.cfl_ramp >= 0, "cfl_ramp", double(cfg.cfl_ramp), "must not be negative");
  require(cfg.cfl_ramp == 0 || cfg.cfl_start > 0.0, "cfl_start", cfg.cfl_start,
          "must be positive when cfl_ramp > 0");
  require(cfg.viscous_time_step_weight > 0.0, "viscous_time_step_weight",
          cfg.viscous_time_step_weight, "must be positive");
  require(cfg.ur_epsilon > 0.0, "ur_epsilon", cfg.ur_epsilon, "must be positive");
  require(cfg.ur_stagnation >= 0.0, "ur_stagnation", cfg.ur_stagnation, "must not be negative");
  require(cfg.unsteady_floor_length > 0.0, "unsteady_floor_length", cfg.unsteady_floor_length,
          "must be positive");
  require(!cfg.unsteady || cfg.dt > 0.0, "dt", cfg.dt, "must be positive in an unsteady run");
  require(cfg.anderson_depth >= 0, "anderson_depth", cfg.anderson_depth, "must not be negative");
  std::array<int, 3> order = cfg.sweep_order;
  std::sort(order.begin(), order.end());
  require(order == std::array<int, 3>{0, 1, 2}, "sweep_order[0]", cfg.sweep_order[0],
          "the sweep order must be a permutation of the directions 0, 1, 2");
}

}  // namespace flapwing::solver

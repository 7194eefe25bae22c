// The settings schema: every key flapwing reads, its type, default, range and unit.
// Later modules add their sections here.
#include <limits>

#include "io/settings.hpp"

namespace flapwing::io {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

const std::vector<KeySpec>& settings_schema() {
  using T = KeyType;
  static const std::vector<KeySpec> schema = {
      {"case.title", T::String, "\"\"", -kInf, kInf, {}, "free text shown in logs and outputs"},
      // Flow conditions (non-dimensional by the free stream; dimensional values convert loads).
      {"flow.mach", T::Real, "0.05", 1e-4, 0.95, {}, "free-stream Mach number"},
      {"flow.reynolds", T::Real, "1.0e4", 1e-3, 1e9, {}, "Reynolds number U L / nu"},
      {"flow.prandtl", T::Real, "0.72", 1e-3, 1e3, {}, "Prandtl number"},
      {"flow.gamma", T::Real, "1.4", 1.01, 2.0, {}, "ratio of specific heats"},
      {"flow.viscosity", T::String, "\"constant\"", -kInf, kInf,
       {"constant", "sutherland", "inviscid"}, "viscosity law"},
      {"flow.sutherland_ratio", T::Real, "0.3831", 0.0, 10.0, {},
       "Sutherland constant over free-stream temperature S / T_inf (110.4 K / 288.15 K)"},
      {"flow.angle_of_attack", T::Real, "0.0", -90.0, 90.0, {},
       "free-stream angle in the x-z plane, degrees"},
      {"flow.sideslip", T::Real, "0.0", -90.0, 90.0, {},
       "free-stream angle in the x-y plane, degrees"},
      {"flow.length", T::Real, "1.0", 1e-9, 1e9, {},
       "reference length L in grid units (grid coordinates are metres)"},
      {"flow.velocity", T::Real, "1.0", 1e-9, 1e9, {}, "free-stream speed U, m/s"},
      {"flow.density", T::Real, "1.0", 1e-9, 1e9, {}, "free-stream density rho, kg/m^3"},
      // Numerics of the flow solver.
      {"numerics.precondition", T::Boolean, "true", -kInf, kInf, {},
       "Weiss-Smith low-Mach preconditioning (false: standard Roe)"},
      {"numerics.cfl", T::Real, "10.0", 1e-3, 1e6, {}, "pseudo-time CFL number"},
      {"numerics.cfl_start", T::Real, "1.0", 1e-3, 1e6, {},
       "CFL of the first pseudo-iteration of a run (ramps linearly to numerics.cfl)"},
      {"numerics.cfl_ramp", T::Integer, "50", 0, 1e9, {},
       "pseudo-iterations of the CFL ramp (0: numerics.cfl from the start)"},
      {"numerics.second_order", T::Boolean, "true", -kInf, kInf, {},
       "MUSCL reconstruction (false: first-order upwind)"},
      {"numerics.limiter", T::String, "\"van_albada\"", -kInf, kInf,
       {"van_albada", "minmod", "none"}, "MUSCL limiter"},
      {"numerics.kappa", T::Real, "0.333333333333333333", -1.0, 1.0, {},
       "kappa of the unlimited MUSCL scheme (limiter = none)"},
      {"numerics.entropy_fix", T::Real, "0.05", 0.0, 1.0, {},
       "Harten entropy fix on the acoustic waves, fraction of the spectral radius"},
      {"numerics.ur_epsilon", T::Real, "1.0", 1e-8, 1.0, {},
       "floor of the preconditioning reference velocity Ur >= eps U_inf; 1 is robust in "
       "stagnation regions and slow flow, smaller values (1e-3) can stall or diverge"},
      {"numerics.implicit_viscous", T::Boolean, "true", -kInf, kInf, {},
       "thin-layer viscous Jacobians in the AF-ADI factors"},
      // Time stepping.
      {"time.mode", T::String, "\"steady\"", -kInf, kInf, {"steady", "unsteady"},
       "steady (pseudo time only) or unsteady (dual time stepping, BDF2)"},
      {"time.steps", T::Integer, "1", 0, 1e9, {},
       "physical time steps (unsteady); steady runs do one 'step' of pseudo iterations"},
      {"time.dt", T::Real, "0.01", 1e-12, 1e9, {}, "physical time step, s"},
      {"pseudo.max_iterations", T::Integer, "200", 1, 1e9, {},
       "pseudo-time iterations per physical step (steady: in all)"},
      {"pseudo.drop", T::Real, "3.0", 0.0, 20.0, {},
       "stop a step's pseudo iterations after this residual drop, decades"},
      // Boundary data.
      {"bc.outlet_pressure", T::Real, "0.0", -1e6, 1e6, {},
       "static pressure of outlets, (p - p_inf) / (rho U^2)"},
      {"bc.wall_temperature", T::Real, "0.0", 0.0, 1e3, {},
       "wall temperature T_w / T_inf of every wall (0: adiabatic walls)"},
      {"bc.sliding_family", T::String, "\"\"", -kInf, kInf, {},
       "walls of this family slide with bc.sliding_velocity (e.g. a cavity lid)"},
      {"bc.sliding_velocity", T::Vec3, "[0.0, 0.0, 0.0]", -1e3, 1e3, {},
       "sliding wall velocity / U"},
      // Loads.
      {"loads.reference_area", T::Real, "1.0", 1e-12, 1e12, {},
       "reference area of the force coefficients, grid units^2"},
      {"loads.moment_centre", T::Vec3, "[0.0, 0.0, 0.0]", -1e12, 1e12, {},
       "point the moments are taken about, grid units"},
      // Output.
      {"output.directory", T::String, "\".\"", -kInf, kInf, {}, "where outputs are written"},
      {"output.prefix", T::String, "\"flapwing\"", -kInf, kInf, {}, "file name prefix"},
      {"output.volume_interval", T::Integer, "0", 0, 1e9, {},
       "steps between volume outputs (0: first and last step only)"},
      {"output.surface_interval", T::Integer, "0", 0, 1e9, {},
       "steps between wall-surface outputs (0: first and last step only)"},
      {"output.checkpoint_interval", T::Integer, "0", 0, 1e9, {},
       "steps between checkpoints (0: last step only)"},
      {"output.checkpoint_keep", T::Integer, "3", 1, 1000, {}, "checkpoints kept on disk"},
      // Partition.
      {"partition.min_pieces", T::Integer, "0", 0, 1e6, {},
       "0: cut zones as the rank count and max_imbalance need; N > 0: cut them into N pieces "
       "whatever the rank count (identical results on any rank count)"},
      {"partition.max_imbalance", T::Real, "0.10", 0.0, 10.0, {},
       "allowed load imbalance, max / mean - 1"},
      {"partition.min_cells", T::Integer, "4", 2, 1e6, {},
       "a cut never leaves fewer cells than this in the cut direction"},
  };
  return schema;
}

}  // namespace flapwing::io

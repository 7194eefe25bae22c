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
      // Prescribed rigid motion of the whole grid (mesh/motion.hpp; Heathcote et al. 2008):
      // plunge z_m(t) = z0 cos(2 pi f t) along +z, pitch theta_m(t) = theta0 sin(2 pi f t + phase).
      {"motion.plunge_amplitude", T::Real, "0.0", 0.0, 1e6, {}, "plunge amplitude z0, m"},
      {"motion.frequency", T::Real, "0.0", 0.0, 1e9, {},
       "motion frequency f, Hz (reduced frequency k = pi f c / U)"},
      {"motion.pitch_amplitude", T::Real, "0.0", -90.0, 90.0, {},
       "pitch amplitude theta0, degrees (positive: nose up)"},
      {"motion.pitch_phase", T::Real, "0.0", -360.0, 360.0, {}, "pitch phase, degrees"},
      {"motion.pivot", T::Vec3, "[0.025, 0.0, 0.0]", -1e12, 1e12, {},
       "a point of the pitch axis, m (default: quarter chord of the Heathcote wing)"},
      {"motion.axis", T::Vec3, "[0.0, 1.0, 0.0]", -1e12, 1e12, {},
       "pitch axis direction (normalised; default the span, +y)"},
      // The wing structure: a co-rotational beam along the span (beam/), driven at its root.
      {"structure.model", T::String, "\"rigid\"", -kInf, kInf, {"rigid", "beam"},
       "rigid: the wing follows the prescribed motion; beam: flexible wing (FSI)"},
      {"structure.elements", T::Integer, "10", 1, 10000, {}, "beam elements along the span"},
      {"structure.root", T::Vec3, "[0.05, 0.0, 0.0]", -1e12, 1e12, {},
       "beam root node, m (on the elastic axis, in the root plane)"},
      {"structure.tip", T::Vec3, "[0.05, 0.3, 0.0]", -1e12, 1e12, {}, "beam tip node, m"},
      {"structure.chord_axis", T::Vec3, "[1.0, 0.0, 0.0]", -1e12, 1e12, {},
       "direction of the section width (chord), the section's local y axis"},
      {"structure.section", T::String, "\"rectangle\"", -kInf, kInf, {"rectangle"},
       "cross-section shape: solid thin rectangle width x thickness (the paper's steel plate)"},
      {"structure.width", T::Real, "0.1", 1e-12, 1e12, {}, "section width along the chord, m"},
      {"structure.thickness", T::Real, "0.001", 1e-12, 1e12, {}, "section thickness, m"},
      {"structure.youngs_modulus", T::Real, "210.0e9", 1e-12, 1e15, {}, "Young's modulus E, Pa"},
      {"structure.poisson_ratio", T::Real, "0.3", -0.99, 0.499, {}, "Poisson's ratio nu"},
      {"structure.density", T::Real, "7800.0", 1e-12, 1e6, {}, "material density, kg/m^3"},
      {"structure.mass", T::String, "\"consistent\"", -kInf, kInf, {"consistent", "constant"},
       "inertia: consistent co-rotational (Le et al.) or constant (Timoshenko) mass"},
      {"structure.hht_alpha", T::Real, "-0.05", -0.333333333333333, 0.0, {},
       "HHT-alpha parameter (gamma, beta follow)"},
      {"structure.newton_tolerance", T::Real, "1.0e-8", 1e-15, 1e-2, {},
       "HHT Newton tolerance on the relative residual"},
      // Elastic grid deformation (mesh/deform.hpp).
      {"deform.support_radius", T::Real, "0.5", 1e-12, 1e12, {},
       "Wendland C2 support radius, m"},
      {"deform.tolerance", T::Real, "1.0e-3", 1e-12, 1.0, {},
       "greedy RBF selection: max wall error / max wall displacement"},
      {"deform.max_centres", T::Integer, "3000", 1, 1e7, {}, "RBF centre limit"},
      {"deform.interior", T::String, "\"rbf\"", -kInf, kInf, {"rbf", "tfi"},
       "RBF at every node, or RBF on block faces + transfinite interpolation inside"},
      // Implicit fluid-structure coupling (sub-iterations per physical step).
      {"coupling.max_subiterations", T::Integer, "20", 1, 100000, {},
       "sub-iteration cap per step (a step that reaches it is reported as not converged)"},
      {"coupling.tolerance", T::Real, "1.0e-4", 1e-14, 1.0, {},
       "interface residual |x~ - x| / max(|x~|, 1e-6 sqrt(n)) of the beam displacements"},
      {"coupling.fluid_drop", T::Real, "1.5", 0.0, 20.0, {},
       "a step has converged when, besides the interface residual, the fluid residual is this "
       "many decades below the first residual of the step"},
      {"coupling.accelerator", T::String, "\"iqn-ils\"", -kInf, kInf,
       {"constant", "aitken", "iqn-ils"}, "sub-iteration acceleration"},
      {"coupling.relaxation", T::Real, "0.5", 1e-6, 2.0, {},
       "constant relaxation factor; first relaxation of Aitken and IQN-ILS"},
      {"coupling.max_relaxation", T::Real, "1.0", 1e-6, 2.0, {}, "cap of the Aitken factor"},
      {"coupling.reuse", T::Integer, "0", 0, 1000, {},
       "IQN-ILS: past steps whose secant data are reused (0: none; reuse misleads the first "
       "steps of an impulsive start)"},
      {"coupling.filter", T::Real, "1.0e-8", 0.0, 1.0, {}, "IQN-ILS QR filter threshold"},
      {"coupling.log_subiterations", T::Boolean, "false", -kInf, kInf, {},
       "print every sub-iteration (residuals, loads, beam Newton iterations)"},
      {"coupling.predictor", T::String, "\"linear\"", -kInf, kInf, {"linear", "constant"},
       "first guess of a step's displacements: extrapolated from two steps, or the last one"},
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

#pragma once
// Settings -> flow-solver configuration, and the unit conversions between the case (SI units,
// grid in metres) and the solver (non-dimensional by rho_inf, U_inf, L; see solver/README.md).
#include "io/settings.hpp"
#include "mesh/deform.hpp"
#include "mesh/motion.hpp"
#include "solver/flow_config.hpp"

namespace flapwing::coupling {

solver::FlowConfig flow_config(const io::Settings& s);

// The settings a physical step of the moving wing reads (coupling/wing_coupling.cpp), typed
// once: pseudo-time iteration, sub-iterations, predictor, the moment centre (non-dimensional).
struct StepOptions {
  int max_iterations;          // pseudo.max_iterations
  double drop;                 // pseudo.drop, decades
  int max_subiterations;       // coupling.max_subiterations
  double tolerance;            // coupling.tolerance (interface residual)
  double fluid_drop;           // coupling.fluid_drop, decades
  bool linear_predictor;       // coupling.predictor = "linear"
  bool log_subiterations;      // coupling.log_subiterations
  solver::Vec3 moment_centre;  // loads.moment_centre over the reference length
};
StepOptions step_options(const io::Settings& s);

// Reference scales from the [flow] settings.
struct Scales {
  double length;                                     // L, m (grid units)
  double velocity;                                   // U, m/s
  double density;                                    // rho, kg/m^3
  double time() const { return length / velocity; }  // s
  double force() const { return density * velocity * velocity * length * length; }  // N
};
Scales scales(const io::Settings& s);

// The physical time step, s: time.dt, or one time.steps_per_period-th of the motion's period.
// InputError when time.steps_per_period is set without a motion frequency or together with a
// time.dt other than its default.
double time_step(const io::Settings& s);
// The last step of an unsteady run: time.steps, or the step nearest to time.periods periods.
long last_step(const io::Settings& s);

// The prescribed motion of the [motion] settings (SI, angles converted to radians).
mesh::RigidMotion rigid_motion(const io::Settings& s);
// The RBF options of the [deform] settings.
mesh::DeformOptions deform_options(const io::Settings& s);

}  // namespace flapwing::coupling

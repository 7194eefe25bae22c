#include "coupling/flow_setup.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mesh/error.hpp"

namespace flapwing::coupling {

Scales scales(const io::Settings& s) {
  return {s.real("flow.length"), s.real("flow.velocity"), s.real("flow.density")};
}

solver::FlowConfig flow_config(const io::Settings& s) {
  solver::FlowConfig c;
  c.gas.gamma = s.real("flow.gamma");
  c.gas.mach = s.real("flow.mach");
  c.gas.reynolds = s.real("flow.reynolds");
  c.gas.prandtl = s.real("flow.prandtl");
  const std::string law = s.text("flow.viscosity");
  c.viscous = law != "inviscid";
  c.gas.viscosity_law =
      law == "sutherland" ? solver::ViscosityLaw::Sutherland : solver::ViscosityLaw::Constant;
  c.gas.sutherland_ratio = s.real("flow.sutherland_ratio");
  c.roe.precondition = s.flag("numerics.precondition");
  c.roe.entropy_fix = s.real("numerics.entropy_fix");
  c.cfl = s.real("numerics.cfl");
  c.cfl_start = s.real("numerics.cfl_start");
  c.cfl_ramp = s.integer("numerics.cfl_ramp");
  c.second_order = s.flag("numerics.second_order");
  const std::string lim = s.text("numerics.limiter");
  c.muscl.limiter = lim == "minmod" ? solver::Limiter::Minmod
                    : lim == "none" ? solver::Limiter::None
                                    : solver::Limiter::VanAlbada;
  c.muscl.kappa = s.real("numerics.kappa");
  c.ur_epsilon = s.real("numerics.ur_epsilon");
  c.ur_stagnation = s.real("numerics.ur_stagnation");
  const std::string diss = s.text("numerics.dissipation_ur");
  c.dissipation_floors = diss == "preconditioner" ? solver::DissipationFloors::Preconditioner
                         : diss == "inviscid"     ? solver::DissipationFloors::Inviscid
                                                  : solver::DissipationFloors::Steady;
  c.unsteady_floor_length = s.real("numerics.unsteady_floor_length");
  c.far_field_ur = s.text("numerics.far_field_ur") == "dissipation"
                       ? solver::FarFieldUr::Dissipation
                       : solver::FarFieldUr::Pseudo;
  c.viscous_time_step_weight = s.real("numerics.viscous_time_step_weight");
  c.implicit_viscous = s.flag("numerics.implicit_viscous");
  c.impermeable_walls = s.flag("numerics.impermeable_walls");
  c.anderson_depth = int(s.integer("numerics.anderson_depth"));
  c.residual_norm = s.text("numerics.residual_norm") == "plain" ? solver::ResidualNorm::Plain
                                                                : solver::ResidualNorm::Scaled;
  const std::string order = s.text("numerics.sweep_order");
  for (int a = 0; a < 3; ++a) c.sweep_order[a] = order[a] - 'i';
  c.implicit = s.text("numerics.implicit") == "diagonal" ? solver::ImplicitOperator::Diagonal
                                                         : solver::ImplicitOperator::Block;
  c.unsteady = s.text("time.mode") == "unsteady";
  c.dt = time_step(s) / scales(s).time();
  const double a = s.real("flow.angle_of_attack") * M_PI / 180.0;
  const double b = s.real("flow.sideslip") * M_PI / 180.0;
  c.q_inf = solver::free_stream(
      c.gas, solver::Vec3(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b)));
  c.outlet_pressure = c.gas.free_stream_pressure() + s.real("bc.outlet_pressure");
  // Families: the wall temperature applies to every wall; sliding to one family.
  c.default_wall_temperature = s.real("bc.wall_temperature");
  if (!s.text("bc.sliding_family").empty()) {
    const auto v = s.vec3("bc.sliding_velocity");
    c.wall_velocity.emplace_back(s.text("bc.sliding_family"), solver::Vec3(v[0], v[1], v[2]));
  }
  return c;
}

namespace {

// motion.frequency, which `key` = `value` needs: InputError when there is no prescribed motion.
double needed_frequency(const io::Settings& s, const std::string& key, const std::string& value) {
  const double f = s.real("motion.frequency");
  if (!(f > 0.0))
    throw InputError("settings: '" + key + "' = " + value +
                     " needs a prescribed motion ('motion.frequency' > 0; it is " +
                     std::to_string(f) + ")");
  return f;
}

// The schema's default of a number key.
double schema_default(const std::string& key) {
  for (const io::KeySpec& k : io::settings_schema())
    if (k.key == key) return std::stod(k.def);
  throw InputError("settings: no key '" + key + "' in the schema");
}

}  // namespace

double time_step(const io::Settings& s) {
  const long n = s.integer("time.steps_per_period");
  if (n == 0) return s.real("time.dt");
  const double f = needed_frequency(s, "time.steps_per_period", std::to_string(n));
  if (s.real("time.dt") != schema_default("time.dt"))
    throw InputError("settings: 'time.steps_per_period' = " + std::to_string(n) +
                     " and 'time.dt' = " + std::to_string(s.real("time.dt")) +
                     " both set the time step: remove one of them");
  return 1.0 / (f * double(n));
}

long last_step(const io::Settings& s) {
  const double periods = s.real("time.periods");
  if (periods == 0.0) return s.integer("time.steps");
  const double f = needed_frequency(s, "time.periods", std::to_string(periods));
  return std::max(1L, std::lround(periods / (f * time_step(s))));
}

StepOptions step_options(const io::Settings& s) {
  StepOptions o;
  o.max_iterations = int(s.integer("pseudo.max_iterations"));
  o.drop = s.real("pseudo.drop");
  o.max_subiterations = int(s.integer("coupling.max_subiterations"));
  o.tolerance = s.real("coupling.tolerance");
  o.fluid_drop = s.real("coupling.fluid_drop");
  o.linear_predictor = s.text("coupling.predictor") == "linear";
  o.log_subiterations = s.flag("coupling.log_subiterations");
  const auto c = s.vec3("loads.moment_centre");
  o.moment_centre = solver::Vec3(c[0], c[1], c[2]) / scales(s).length;
  return o;
}

mesh::RigidMotion rigid_motion(const io::Settings& s) {
  mesh::RigidMotion m;
  m.plunge_amplitude = s.real("motion.plunge_amplitude");
  m.frequency = s.real("motion.frequency");
  m.pitch_amplitude = s.real("motion.pitch_amplitude") * M_PI / 180.0;
  m.pitch_phase = s.real("motion.pitch_phase") * M_PI / 180.0;
  m.pivot = s.vec3("motion.pivot");
  m.axis = s.vec3("motion.axis");
  const auto& a = m.axis;
  if (!(a[0] * a[0] + a[1] * a[1] + a[2] * a[2] > 0.0))
    throw InputError("settings: 'motion.axis' = [0, 0, 0] is not a direction");
  if ((m.plunge_amplitude != 0.0 || m.pitch_amplitude != 0.0) && m.frequency <= 0.0)
    throw InputError("settings: 'motion.frequency' = " + std::to_string(m.frequency) +
                     " but the plunge or pitch amplitude is not zero: give the frequency in Hz");
  return m;
}

mesh::DeformOptions deform_options(const io::Settings& s) {
  mesh::DeformOptions o;
  o.support_radius = s.real("deform.support_radius");
  o.tolerance = s.real("deform.tolerance");
  o.max_centres = int(s.integer("deform.max_centres"));
  o.interior = s.text("deform.interior") == "tfi" ? mesh::DeformOptions::Interior::Tfi
                                                  : mesh::DeformOptions::Interior::Rbf;
  return o;
}

}  // namespace flapwing::coupling

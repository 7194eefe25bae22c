#include "coupling/wing_beam.hpp"

#include "beam/section.hpp"
#include "mesh/error.hpp"

namespace flapwing::coupling {

namespace {

beam::Vec3 vec(const std::array<double, 3>& a) {
  return beam::Vec3(a[0], a[1], a[2]);
}

beam::Section wing_section(const io::Settings& s) {
  const double width = s.real("structure.width"), thickness = s.real("structure.thickness");
  if (thickness > width)
    throw InputError("settings: 'structure.thickness' = " + std::to_string(thickness) +
                     " m exceeds 'structure.width' = " + std::to_string(width) +
                     " m (thin rectangle)");
  beam::Section sec = beam::thin_rectangle(width, thickness);
  sec.E = s.real("structure.youngs_modulus");
  sec.set_poisson(s.real("structure.poisson_ratio"));
  sec.rho = s.real("structure.density");
  sec.validate("structure.");
  return sec;
}

}  // namespace

WingBeam::WingBeam(const io::Settings& s, const mesh::RigidMotion& motion) {
  const beam::Vec3 root = vec(s.vec3("structure.root")), tip = vec(s.vec3("structure.tip"));
  const beam::Vec3 chord = vec(s.vec3("structure.chord_axis"));
  const double length = (tip - root).norm();
  if (!(length > 0.0))
    throw InputError("settings: 'structure.root' and 'structure.tip' are the same point");
  if (!(chord.cross(tip - root).norm() > 1e-6 * length * chord.norm()))
    throw InputError("settings: 'structure.chord_axis' is zero or parallel to the beam axis");
  const int elements = int(s.integer("structure.elements"));
  const beam::Section sec = wing_section(s);
  for (int n = 0; n <= elements; ++n) {
    X_.push_back(root + (tip - root) * (double(n) / elements));
    st_.add_node(X_.back());
  }
  for (int e = 0; e < elements; ++e) st_.add_element(e, e + 1, sec, chord);
  st_.set_mass_model(beam::parse_mass_model(s.text("structure.mass"), "structure.mass"));
  root_.z0 = motion.plunge_amplitude;
  root_.theta0 = motion.pitch_amplitude;
  root_.frequency = motion.frequency;
  root_.phase_theta = motion.pitch_phase;
  root_.direction = beam::Vec3(0.0, 0.0, 1.0);  // mesh::RigidMotion plunges along +z
  root_.axis = vec(motion.axis);
  root_.pivot = vec(motion.pivot);
  beam::HhtOptions o;
  o.alpha = s.real("structure.hht_alpha");
  o.tolerance = s.real("structure.newton_tolerance");
  o.rayleigh_mass = s.real("structure.damping_mass");
  o.rayleigh_stiffness = s.real("structure.damping_stiffness");
  hht_ = std::make_unique<beam::HhtAlpha>(st_, o);
  hht_->set_root_motion(root_, {0});
}

void WingBeam::start(double t0) {
  hht_->set_loads(Eigen::VectorXd::Zero(st_.dofs()));
  hht_->initialize(beam::rigid_frame_state(st_, root_, t0));
}

beam::StepReport WingBeam::solve(double dt, const Eigen::VectorXd& loads) {
  hht_->set_loads(loads);
  return hht_->solve_step(dt);
}

void WingBeam::accept() {
  hht_->accept();
}

}  // namespace flapwing::coupling

// Drivers of the standalone runs: static load stepping, HHT-alpha dynamics with root motion,
// modal analysis (about the deformed state when loads are given).
#include <cmath>
#include <fstream>
#include <iomanip>

#include "beam/case.hpp"
#include "beam/modal.hpp"
#include "beam/statics.hpp"
#include "mesh/error.hpp"

namespace flapwing::beam {

namespace {
std::ofstream open_csv(const std::string& path) {
  std::ofstream o(path);
  if (!o) throw RunError("cannot write " + path);
  o << std::setprecision(12);
  return o;
}

void write_nodes_csv(const std::string& path, const Structure& st, const BeamState& s) {
  std::ofstream o = open_csv(path);
  o << "node,X,Y,Z,x,y,z,rx,ry,rz,warping\n";
  for (int i = 0; i < st.nodes(); ++i) {
    const Vec3& X = st.initial_position(i);
    const Vec3 r = log_so3(s.R[i]);
    o << i << ',' << X.x() << ',' << X.y() << ',' << X.z() << ',' << s.x[i].x() << ',' << s.x[i].y()
      << ',' << s.x[i].z() << ',' << r.x() << ',' << r.y() << ',' << r.z() << ',' << s.alpha[i]
      << '\n';
  }
}

void run_static(const CaseSpec& c, std::ostream& log) {
  const Structure st = build_structure(c);
  const Eigen::VectorXd f = nodal_loads(c, st);
  BeamState s = st.initial_state();
  std::ofstream h = open_csv(c.output + "_steps.csv");
  h << "step,lambda,iterations,tip_x,tip_y,tip_z\n";
  const int tip = st.nodes() - 1;
  for (int k = 1; k <= c.load_steps; ++k) {
    const double lambda = double(k) / c.load_steps;
    const StaticResult r = solve_static(st, s, lambda * f, 1);
    if (!r.converged)
      throw RunError("static: Newton did not converge at load factor " + std::to_string(lambda));
    h << k << ',' << lambda << ',' << r.steps[0].iterations << ',' << s.x[tip].x() << ','
      << s.x[tip].y() << ',' << s.x[tip].z() << '\n';
    log << "load factor " << lambda << ": " << r.steps[0].iterations << " Newton iterations, tip "
        << s.x[tip].transpose() << '\n';
  }
  write_nodes_csv(c.output + "_nodes.csv", st, s);
  write_vtk(c.output + ".vtk", st, s, "flapwing-beam static");
}

void run_dynamic(const CaseSpec& c, std::ostream& log) {
  Structure st = build_structure(c);
  st.set_mass_model(c.mass);
  HhtOptions opt;
  opt.alpha = c.alpha;
  opt.floating_frame = c.floating_frame;
  HhtAlpha hht(st, opt);
  hht.set_loads(nodal_loads(c, st));
  if (c.root_motion) {
    hht.set_root_motion(c.motion, {0});
    hht.initialize(c.floating_frame ? st.initial_state() : rigid_frame_state(st, c.motion, 0.0));
  } else {
    hht.initialize(st.initial_state());
  }
  std::ofstream h = open_csv(c.output + "_history.csv");
  h << "t,root_x,root_y,root_z,tip_x,tip_y,tip_z,tip_twist,kinetic,strain,iterations\n";
  const int tip = st.nodes() - 1;
  auto record = [&](int iterations) {
    const BeamState s = hht.absolute(hht.current());  // floating frame: mapped to absolute
    // Elastic twist of the tip relative to the root frame, about the tip axis.
    const Vec3 rel = log_so3(s.R[0].transpose() * s.R[tip]);
    const Vec3 axis = (c.end - c.start).normalized();
    h << s.t << ',' << s.x[0].x() << ',' << s.x[0].y() << ',' << s.x[0].z() << ',' << s.x[tip].x()
      << ',' << s.x[tip].y() << ',' << s.x[tip].z() << ',' << rel.dot(axis) << ','
      << hht.kinetic_energy() << ',' << hht.strain_energy() << ',' << iterations << '\n';
  };
  record(0);
  const int steps = static_cast<int>(std::ceil(c.end_time / c.dt - 1e-9));
  int total = 0;
  for (int k = 1; k <= steps; ++k) {
    const StepReport r = hht.step(c.dt);
    total += r.iterations;
    if (k % c.output_every == 0 || k == steps) record(r.iterations);
  }
  log << steps << " steps, " << double(total) / steps << " Newton iterations per step, tip at "
      << hht.absolute(hht.current()).x[tip].transpose() << '\n';
  const BeamState final_state = hht.absolute(hht.current());
  write_nodes_csv(c.output + "_nodes.csv", st, final_state);
  write_vtk(c.output + ".vtk", st, final_state, "flapwing-beam dynamic, t = final");
}

void run_modal(const CaseSpec& c, std::ostream& log) {
  const Structure st = build_structure(c);
  BeamState s = st.initial_state();
  const Eigen::VectorXd f = nodal_loads(c, st);
  if (f.norm() > 0.0) {
    if (!solve_static(st, s, f, 10).converged)
      throw RunError("modal: static pre-load did not converge");
    log << "modes about the deformed state under the given loads\n";
  }
  const Modes m = natural_modes(st, s, c.modes);
  std::ofstream o = open_csv(c.output + "_modes.csv");
  o << "mode,frequency_hz\n";
  const double L = (c.end - c.start).norm();
  for (size_t k = 0; k < m.frequency_hz.size(); ++k) {
    o << k + 1 << ',' << m.frequency_hz[k] << '\n';
    log << "mode " << k + 1 << ": " << m.frequency_hz[k] << " Hz\n";
    // Shape for ParaView: translations scaled to 0.1 L at the largest, rotations likewise.
    Eigen::VectorXd phi = m.shapes.col(k);
    double umax = 0.0;
    for (int i = 0; i < st.nodes(); ++i)
      umax = std::max(umax, phi.segment<3>(kNodeDofs * i).norm());
    BeamState shape = s;
    shape.increment(phi * (umax > 0.0 ? 0.1 * L / umax : 1.0));
    write_vtk(c.output + "_mode" + std::to_string(k + 1) + ".vtk", st, shape,
              "flapwing-beam mode " + std::to_string(k + 1));
  }
}
}  // namespace

void run_case(const CaseSpec& c, std::ostream& log) {
  if (c.type == "static") {
    run_static(c, log);
  } else if (c.type == "dynamic") {
    run_dynamic(c, log);
  } else {
    run_modal(c, log);
  }
}

}  // namespace flapwing::beam

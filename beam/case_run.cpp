// Drivers of the standalone runs: static load paths (load control with step cutting,
// displacement control, arc length), HHT-alpha dynamics with time-dependent loads, prescribed
// motions, Rayleigh damping and root motion, modal analysis (about the deformed state when
// loads are given) and linear buckling.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>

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

double model_size(const Structure& st) {
  Vec3 lo = st.initial_position(0), hi = lo;
  for (int i = 0; i < st.nodes(); ++i) {
    lo = lo.cwiseMin(st.initial_position(i));
    hi = hi.cwiseMax(st.initial_position(i));
  }
  return (hi - lo).norm();
}

// VTK XML series <output>_<k>.vtp indexed by <output>.pvd (paths relative to the index).
class VtkSeries {
 public:
  VtkSeries(const CaseSpec& c) : prefix_(c.output), every_(c.vtk_every) {}
  void add(int step, double time, const Structure& st, const BeamState& s, bool force = false) {
    if (every_ <= 0 || (step % every_ != 0 && !force)) return;
    const std::string file = prefix_ + "_" + std::to_string(step) + ".vtp";
    write_vtp(file, st, s);
    files_.push_back({time, file.substr(file.find_last_of('/') + 1)});
    write_pvd(prefix_ + ".pvd", files_);  // kept current, so an interrupted run is readable
  }

 private:
  std::string prefix_;
  int every_;
  std::vector<std::pair<double, std::string>> files_;
};

// Sets the prescribed DOFs of s to value * g (g = lambda or f(t)): translations from the
// initial position, rotations as the nodal rotation vector, warping amplitudes.
void apply_prescribed(const CaseSpec& c, const Structure& st, BeamState& s, double t,
                      bool dynamic) {
  std::map<int, Vec3> rotation;
  for (const auto& p : c.prescribed) {
    const double v = p.value * (dynamic ? p.function(t) : t);
    if (p.dof < 3) {
      s.x[p.node][p.dof] = st.initial_position(p.node)[p.dof] + v;
    } else if (p.dof < 6) {
      auto it = rotation.emplace(p.node, Vec3::Zero()).first;
      it->second[p.dof - 3] = v;
    } else {
      s.alpha[p.node] = v;
    }
  }
  for (const auto& [n, th] : rotation) s.R[n] = exp_so3(th);
}

void write_path_row(std::ostream& o, int step, const PathPoint& p, const Structure& st,
                    const BeamState& s, int node) {
  const Vec3 u = s.x[node] - st.initial_position(node), r = log_so3(s.R[node]);
  o << step << ',' << p.lambda << ',' << p.iterations << ',' << p.cuts << ',' << u.x() << ','
    << u.y() << ',' << u.z() << ',' << r.x() << ',' << r.y() << ',' << r.z() << ',' << s.alpha[node]
    << '\n';
}

void run_static(const CaseSpec& c, std::ostream& log) {
  const Structure st = build_structure(c);
  const Eigen::VectorXd f = nodal_loads(c, st);
  BeamState s = st.initial_state();
  std::ofstream h = open_csv(c.output + "_steps.csv");
  h << "step,lambda,iterations,tip_x,tip_y,tip_z\n";
  std::ofstream path = open_csv(c.output + "_path.csv");
  path << "# node " << c.monitor << ": load factor and displacements (rotation vector)\n"
       << "step,lambda,iterations,cuts,ux,uy,uz,rx,ry,rz,warping\n";
  VtkSeries series(c);
  series.add(0, 0.0, st, s);
  const int tip = c.monitor;
  int k = 0;
  auto on_step = [&](const PathPoint& p, const BeamState& st_s) {
    ++k;
    h << k << ',' << p.lambda << ',' << p.iterations << ',' << st_s.x[tip].x() << ','
      << st_s.x[tip].y() << ',' << st_s.x[tip].z() << '\n';
    write_path_row(path, k, p, st, st_s, tip);
    series.add(k, k, st, st_s);
    log << "step " << k << ": load factor " << p.lambda << ", " << p.iterations
        << " Newton iterations" << (p.cuts ? ", " + std::to_string(p.cuts) + " cuts" : "")
        << ", node " << tip << " at " << st_s.x[tip].transpose() << '\n';
  };
  if (c.control == "load") {
    LoadPathOptions opt;
    opt.increment = 1.0 / c.load_steps;
    opt.min_increment = c.min_increment;
    if (!c.prescribed.empty())
      opt.prescribe = [&](double lambda, BeamState& x) {
        apply_prescribed(c, st, x, lambda, false);
      };
    const PathResult r = solve_load_path(st, s, f, opt, on_step);
    if (!r.completed) throw RunError("static: " + r.message);
  } else if (c.control == "displacement") {
    const int dof = kNodeDofs * c.control_node + c.control_dof;
    const StaticResult r = solve_displacement_control(st, s, f, dof, c.control_value, c.load_steps,
                                                      NewtonOptions{}, on_step);
    if (!r.converged)
      throw RunError("static: displacement control did not converge in step " +
                     std::to_string(r.steps.size()));
  } else {
    ArcLengthOptions opt;
    opt.arc_length = c.arc_length;
    opt.max_steps = c.max_steps;
    opt.max_load_factor = c.max_load_factor;
    if (c.control_dof >= 0) {
      opt.stop_dof = kNodeDofs * c.control_node + c.control_dof;
      opt.stop_displacement = c.max_displacement;
    }
    const PathResult r = solve_arc_length(st, s, f, opt, on_step);
    if (!r.completed) throw RunError("static: " + r.message);
  }
  write_nodes_csv(c.output + "_nodes.csv", st, s);
  write_vtk(c.output + ".vtk", st, s, "flapwing-beam static");
}

// Unit axis of the element at node n (the last element touching it).
Vec3 axis_at(const Structure& st, int n) {
  Vec3 a = Vec3::UnitX();
  for (int e = 0; e < st.elements(); ++e) {
    const auto cn = st.connectivity(e);
    if (cn[0] == n || cn[1] == n)
      a = (st.initial_position(cn[1]) - st.initial_position(cn[0])).normalized();
  }
  return a;
}

void run_dynamic(const CaseSpec& c, std::ostream& log) {
  Structure st = build_structure(c);
  st.set_mass_model(c.mass);
  HhtOptions opt;
  opt.alpha = c.alpha;
  opt.floating_frame = c.floating_frame;
  opt.rayleigh_mass = c.rayleigh_mass;
  opt.rayleigh_stiffness = c.rayleigh_stiffness;
  HhtAlpha hht(st, opt);
  if (!c.prescribed.empty())
    hht.set_prescribed_motion([&](double t, BeamState& s) { apply_prescribed(c, st, s, t, true); });
  hht.set_loads(nodal_loads(c, st, 0.0));
  if (c.root_motion) {
    hht.set_root_motion(c.motion, {0});
    hht.initialize(c.floating_frame ? st.initial_state() : rigid_frame_state(st, c.motion, 0.0));
  } else {
    hht.initialize(st.initial_state());
  }
  std::ofstream h = open_csv(c.output + "_history.csv");
  h << "t,root_x,root_y,root_z,tip_x,tip_y,tip_z,tip_twist,kinetic,strain,iterations\n";
  const int tip = c.monitor;
  const Vec3 axis = axis_at(st, tip);
  VtkSeries series(c);
  auto record = [&](int iterations) {
    const BeamState s = hht.absolute(hht.current());  // floating frame: mapped to absolute
    // Elastic twist of the tip relative to the root frame, about the tip axis.
    const Vec3 rel = log_so3(s.R[0].transpose() * s.R[tip]);
    h << s.t << ',' << s.x[0].x() << ',' << s.x[0].y() << ',' << s.x[0].z() << ',' << s.x[tip].x()
      << ',' << s.x[tip].y() << ',' << s.x[tip].z() << ',' << rel.dot(axis) << ','
      << hht.kinetic_energy() << ',' << hht.strain_energy() << ',' << iterations << '\n';
  };
  record(0);
  series.add(0, 0.0, st, hht.absolute(hht.current()));
  const int steps = step_count(c.end_time, c.dt);
  const bool exact = std::abs(steps * c.dt - c.end_time) <= 1e-9 * c.end_time;
  int total = 0;
  for (int k = 1; k <= steps; ++k) {
    // Constant dt; a last, shorter step ends on end_time when it is not a multiple of dt.
    const double dt = (k == steps && !exact) ? c.end_time - hht.time() : c.dt;
    hht.set_loads(nodal_loads(c, st, hht.time() + dt));
    const StepReport r = hht.step(dt);
    total += r.iterations;
    if (k % c.output_every == 0 || k == steps) record(r.iterations);
    series.add(k, hht.time(), st, hht.absolute(hht.current()), k == steps);
  }
  log << steps << " steps, " << double(total) / steps << " Newton iterations per step, node " << tip
      << " at " << hht.absolute(hht.current()).x[tip].transpose() << '\n';
  const BeamState final_state = hht.absolute(hht.current());
  write_nodes_csv(c.output + "_nodes.csv", st, final_state);
  write_vtk(c.output + ".vtk", st, final_state, "flapwing-beam dynamic, t = final");
}

// Shapes for ParaView and CSV: translations and rotations scaled separately (scale_shape).
void write_shapes(const CaseSpec& c, const Structure& st, const BeamState& s,
                  const Eigen::MatrixXd& shapes, const std::string& what) {
  const double L = model_size(st);
  std::ofstream o = open_csv(c.output + "_" + what + "_shapes.csv");
  o << "# translations scaled to 1 at their largest, rotations and warping likewise\n"
    << "mode,node,ux,uy,uz,rx,ry,rz,warping\n";
  for (int k = 0; k < shapes.cols(); ++k) {
    const Eigen::VectorXd unit = scale_shape(shapes.col(k), 1.0, 1.0);
    for (int i = 0; i < st.nodes(); ++i) {
      o << k + 1 << ',' << i;
      for (int d = 0; d < kNodeDofs; ++d) o << ',' << unit[kNodeDofs * i + d];
      o << '\n';
    }
    BeamState shape = s;
    shape.increment(scale_shape(shapes.col(k), 0.1 * L, 0.3));
    write_vtk(c.output + "_mode" + std::to_string(k + 1) + ".vtk", st, shape,
              "flapwing-beam " + what + " mode " + std::to_string(k + 1));
  }
}

void run_modal(const CaseSpec& c, std::ostream& log) {
  const Structure st = build_structure(c);
  BeamState s = st.initial_state();
  const Eigen::VectorXd f = nodal_loads(c, st);
  if (f.norm() > 0.0) {
    LoadPathOptions opt;
    opt.increment = 0.1;
    const PathResult r = solve_load_path(st, s, f, opt);
    if (!r.completed) throw RunError("modal: static pre-load did not converge: " + r.message);
    log << "modes about the deformed state under the given loads\n";
  }
  const Modes m = natural_modes(st, s, c.modes);
  std::ofstream o = open_csv(c.output + "_modes.csv");
  o << "mode,frequency_hz,omega_squared\n";
  for (size_t k = 0; k < m.frequency_hz.size(); ++k) {
    o << k + 1 << ',' << m.frequency_hz[k] << ',' << m.eigenvalues[k] << '\n';
    log << "mode " << k + 1 << ": " << m.frequency_hz[k] << " Hz";
    if (m.eigenvalues[k] < 0.0)
      log << " (omega^2 = " << m.eigenvalues[k] << " < 0: unstable, growth rate "
          << std::sqrt(-m.eigenvalues[k]) << " 1/s)";
    log << '\n';
  }
  if (m.unstable() > 0)
    log << "warning: " << m.unstable() << " negative eigenvalue(s): the state is unstable (above "
        << "a critical load); their frequencies are written negative, -sqrt(-omega^2) / (2 pi)\n";
  write_shapes(c, st, s, m.shapes, "modal");
}

void run_buckling(const CaseSpec& c, std::ostream& log) {
  const Structure st = build_structure(c);
  const Eigen::VectorXd f = nodal_loads(c, st);
  if (!(f.norm() > 0.0))
    throw InputError("buckling: no [[loads]] or [distributed_load]: the reference load is zero");
  const Buckling b = linear_buckling(st, f, c.modes);
  if (b.load_factors.empty())
    throw RunError("buckling: no positive critical load factor for this reference load");
  std::ofstream o = open_csv(c.output + "_buckling.csv");
  o << "mode,load_factor\n";
  for (size_t k = 0; k < b.load_factors.size(); ++k) {
    o << k + 1 << ',' << b.load_factors[k] << '\n';
    log << "buckling mode " << k + 1 << ": load factor " << b.load_factors[k] << '\n';
  }
  write_shapes(c, st, st.initial_state(), b.shapes, "buckling");
}
}  // namespace

void run_case(const CaseSpec& c, std::ostream& log) {
  if (c.type == "static") {
    run_static(c, log);
  } else if (c.type == "dynamic") {
    run_dynamic(c, log);
  } else if (c.type == "buckling") {
    run_buckling(c, log);
  } else {
    run_modal(c, log);
  }
}

}  // namespace flapwing::beam

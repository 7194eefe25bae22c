#include "coupling/wing_coupling.hpp"

#include <cmath>
#include <iomanip>
#include <limits>

#include <sstream>

#include "beam/case.hpp"
#include "coupling/flow_setup.hpp"
#include "mesh/error.hpp"
#include "mesh/fault.hpp"
#include "mesh/profile.hpp"
#include "mesh/zone_data.hpp"

namespace flapwing::coupling {

namespace {

beam::Vec3 to_eigen(const mesh::Vec3& a) {
  return beam::Vec3(a[0], a[1], a[2]);
}
mesh::Vec3 to_array(const beam::Vec3& a) {
  return {a[0], a[1], a[2]};
}

using mesh::on_root;
using mesh::together;

AcceleratorOptions accelerator_options(const io::Settings& s) {
  AcceleratorOptions o;
  o.method = s.text("coupling.accelerator");
  o.relaxation = s.real("coupling.relaxation");
  o.max_relaxation = s.real("coupling.max_relaxation");
  o.reuse = int(s.integer("coupling.reuse"));
  o.filter = s.real("coupling.filter");
  return o;
}

// Relative interface residual |xt - x| / max(|xt|, 1e-6 sqrt(n)) (the floor: a micro-chord per
// component, so that a step that starts from rest is not judged against zero).
double relative_residual(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) {
  const double scale = std::max(xt.norm(), 1e-6 * std::sqrt(double(xt.size())));
  return (xt - x).norm() / scale;
}

}  // namespace

WingCoupling::WingCoupling(CaseSetup& setup, solver::FlowSolver& flow, const mesh::Comm& comm)
    : setup_(setup), flow_(flow), comm_(comm), options_(step_options(setup.settings)) {
  const io::Settings& s = setup.settings;
  const Scales sc = scales(s);
  length_ = sc.length;
  force_scale_ = sc.force();
  time_scale_ = sc.time();
  motion_ = rigid_motion(s);
  tip_ = s.vec3("structure.tip");
  const bool flexible = s.text("structure.model") == "beam";
  moving_ = flexible || motion_.plunge_amplitude != 0.0 || motion_.pitch_amplitude != 0.0;
  if (!moving_) return;
  if (s.text("time.mode") != "unsteady")
    throw InputError(setup.file.path +
                     ": a moving or flexible wing needs 'time.mode' = "
                     "\"unsteady\" (it is \"" +
                     s.text("time.mode") + "\")");
  if (flexible && !(motion_.frequency > 0.0))
    throw InputError(
        "settings: 'structure.model' = \"beam\" needs a prescribed root motion "
        "('motion.frequency' > 0)");
  ale_ = setup.grid.get();
  try {
    ale_->set_motion(
        setup.file.grid, motion_,
        flexible ? std::optional<mesh::DeformOptions>(deform_options(s)) : std::nullopt);
  } catch (const InputError& e) {
    throw InputError(setup.file.path + ": " + e.what());
  }
  if (flexible) {
    beam_ = std::make_unique<WingBeam>(s, motion_);
    for (const auto& p : ale_->wall_points()) wall_reference_.push_back(to_eigen(p));
    wall_stations_ = stations_of(beam_->reference(), wall_reference_);
    if (comm.is_root()) {
      accelerator_ = make_accelerator(accelerator_options(s));
      set_face_stations();
    }
    x_n_ = x_nm1_ = Eigen::VectorXd::Zero(6 * beam_->nodes());
  }
}

void WingCoupling::start(double t0) {
  if (!moving_) return;
  together(comm_, [&] { ale_->place(t0, nullptr); });
  ale_->start();
  if (beam_) {
    on_root(comm_, [&] { beam_->start(t0); });
    x_n_.setZero();
    x_nm1_.setZero();
  }
  set_tip(t0, beam_ ? &x_n_ : nullptr);
}

void WingCoupling::set_tip(double t, const Eigen::VectorXd* x) {
  if (!x) {
    tip_z_ = motion_.position(tip_, t)[2];
    tip_twist_ = 0.0;
    return;
  }
  std::vector<beam::Vec3> bx;
  std::vector<beam::Mat3> bR;
  from_beam_interface_vector(motion_, t, length_, beam_->reference(), *x, bx, bR);
  tip_z_ = bx.back()[2];
  // The interface vector holds the elastic rotation vector log(R_m^T R) of every node.
  const auto& X = beam_->reference();
  tip_twist_ = x->tail<3>().dot((X.back() - X.front()).normalized());
}

void WingCoupling::stage_grid(double t_new, double dt, const Eigen::VectorXd* x,
                              std::vector<beam::Vec3>* beam_x, std::vector<beam::Mat3>* beam_R) {
  together(comm_, [&] {
    if (!x) {
      ale_->place(t_new, nullptr);
      return;
    }
    const mesh::ProfileScope scope(mesh::Phase::Deformation);
    from_beam_interface_vector(motion_, t_new, length_, beam_->reference(), *x, *beam_x, *beam_R);
    const auto cur =
        follow_sections(beam_->reference(), *beam_x, *beam_R, wall_stations_, wall_reference_);
    const auto d = body_frame_displacements(motion_, t_new, cur, wall_reference_);
    std::vector<mesh::Vec3> disp;
    for (const auto& v : d) disp.push_back(to_array(v));
    ale_->place(t_new, &disp);
  });
  ale_->stage(dt / time_scale_);
}

beam::Vec3 WingCoupling::reference_face_centre(const FaceKey& key) const {
  const mesh::Block& z = setup_.file.grid.blocks[key.zone];
  const mesh::Patch& p = z.patches[key.patch];
  const int d = mesh::face_dir(p.face);
  const int t0 = (d + 1) % 3, t1 = (d + 2) % 3;
  mesh::Ijk n{key.i, key.j, key.k};
  if (mesh::face_is_max(p.face)) n[d] += 1;
  beam::Vec3 c = beam::Vec3::Zero();
  for (int a = 0; a < 4; ++a) {
    mesh::Ijk q = n;
    q[t0] += a & 1;
    q[t1] += a >> 1;
    const double* x = z.node(q[0], q[1], q[2]);
    c += 0.25 * beam::Vec3(x[0], x[1], x[2]);
  }
  return c;
}

void WingCoupling::set_face_stations() {
  // Keyed as solver::wall_face_loads keys a face: zone, zone patch, the zone cell inside.
  const auto& zones = setup_.file.grid.blocks;
  for (int zi = 0; zi < int(zones.size()); ++zi)
    for (int zp = 0; zp < int(zones[zi].patches.size()); ++zp) {
      const mesh::Block& z = zones[zi];
      const mesh::Patch& p = z.patches[zp];
      if (p.kind != mesh::BcKind::Wall) continue;
      const int d = mesh::face_dir(p.face);
      const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2;
      mesh::Ijk c{0, 0, 0};
      c[d] = mesh::face_is_max(p.face) ? z.cells[d] - 1 : 0;
      for (c[t1] = p.range.lo[t1]; c[t1] < p.range.hi[t1]; ++c[t1])
        for (c[t0] = p.range.lo[t0]; c[t0] < p.range.hi[t0]; ++c[t0]) {
          const FaceKey key{zi, zp, c[0], c[1], c[2]};
          face_stations_.emplace(key,
                                 stations_of(beam_->reference(), {reference_face_centre(key)})[0]);
        }
    }
}

Eigen::VectorXd WingCoupling::gathered_beam_loads(const std::vector<solver::WallFaceLoad>& faces,
                                                  const std::vector<beam::Vec3>& beam_x) {
  constexpr int kPer = 11;
  std::vector<double> mine;
  mine.reserve(kPer * faces.size());
  for (const auto& f : faces) {
    const solver::Vec3 F = f.pressure + f.viscous;
    mine.insert(mine.end(), {double(f.zone), double(f.zone_patch), double(f.zone_cell[0]),
                             double(f.zone_cell[1]), double(f.zone_cell[2]), f.centre[0],
                             f.centre[1], f.centre[2], F[0], F[1], F[2]});
  }
  const std::vector<double> all = comm_.gather(mine, nullptr);  // MPI_Gatherv to rank 0
  if (!comm_.is_root()) return {};
  // A fixed order of the faces whatever the partition: the sums do not depend on it.
  std::vector<std::pair<FaceKey, std::size_t>> order;
  for (std::size_t e = 0; e < all.size(); e += kPer)
    order.push_back(
        {FaceKey{int(all[e]), int(all[e + 1]), int(all[e + 2]), int(all[e + 3]), int(all[e + 4])},
         e});
  std::sort(order.begin(), order.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Station> st;
  std::vector<beam::Vec3> pos, force;
  for (const auto& [key, e] : order) {
    const auto it = face_stations_.find(key);
    FLAPWING_ASSERT(it != face_stations_.end());  // every wall face of the zones
    st.push_back(it->second);
    pos.push_back(length_ * beam::Vec3(all[e + 5], all[e + 6], all[e + 7]));
    force.push_back(force_scale_ * beam::Vec3(all[e + 8], all[e + 9], all[e + 10]));
  }
  return nodal_loads(beam_x, st, pos, force);
}

CoupledStep WingCoupling::step(double t, double dt, std::ostream* log) {
  const StepOptions& o = options_;
  const int max_iter = o.max_iterations;
  const double drop = o.drop;
  const solver::Vec3& about = o.moment_centre;
  CoupledStep out;
  if (moving_ && !beam_) stage_grid(t + dt, dt, nullptr);
  if (!beam_) {  // a wing at rest or in prescribed rigid motion: one fluid solve
    const solver::PseudoReport rep = flow_.solve(max_iter, drop);
    flow_.residual();
    const mesh::ProfileScope scope(mesh::Phase::Loads);
    out.loads = solver::integrate_loads(
        solver::wall_face_loads(flow_, setup_.part, setup_.metrics()), about, comm_);
    out.subiterations = 1;
    out.pseudo_iterations = rep.iterations;
    out.residual_first = rep.first.total();
    out.residual_last = rep.last.total();
    out.fluid_drop = rep.drop_decades();
    out.converged = out.fluid_drop >= drop;
    if (moving_) {
      ale_->accept();
      set_tip(t + dt, nullptr);
    }
    out.tip_z = tip_z_;
    return out;
  }
  // Flexible wing: implicit coupling sub-iterations.
  const int max_sub = o.max_subiterations;
  const double tol = o.tolerance;
  const double fluid_drop = o.fluid_drop;
  Eigen::VectorXd x = x_n_;
  if (ale_->steps() >= 2 && o.linear_predictor) x = 2.0 * x_n_ - x_nm1_;
  double r0 = 0.0;
  std::vector<beam::Vec3> bx;
  std::vector<beam::Mat3> bR;
  std::vector<solver::WallFaceLoad> faces;
  for (int k = 1; k <= max_sub; ++k) {
    stage_grid(t + dt, dt, &x, &bx, &bR);
    // Each sub-iteration converges the fluid on its grid by pseudo.drop decades (or to that
    // level below the first residual of the step): fluid loads that are not converged would
    // keep the interface residual from falling.
    const solver::PseudoReport rep =
        flow_.solve(max_iter, drop, k == 1 ? 0.0 : r0 * std::pow(10.0, -2.0 * drop));
    if (k == 1) r0 = rep.first.total();
    flow_.residual();
    {
      const mesh::ProfileScope scope(mesh::Phase::Loads);
      faces = solver::wall_face_loads(flow_, setup_.part, setup_.metrics());
    }
    out.subiterations = k;
    out.pseudo_iterations += rep.iterations;
    out.residual_first = r0;
    out.residual_last = rep.last.total();
    out.fluid_drop = std::log10(r0 / rep.last.total());
    const bool fluid_ok = out.fluid_drop >= fluid_drop;
    const mesh::ProfileScope beam_scope(mesh::Phase::Beam);
    const Eigen::VectorXd f = gathered_beam_loads(faces, bx);
    // Rank 0: beam step, residual, next interface value; broadcast [status, residual, x].
    std::vector<double> msg;
    on_root(comm_, [&] {
      if (fault_injected("beam"))
        throw RunError("beam: the HHT-alpha step failed at t = " + std::to_string(t + dt) +
                       " s (injected fault)");
      const beam::StepReport br = beam_->solve(dt, f);
      const beam::BeamState& tr = beam_->trial();
      const Eigen::VectorXd xt =
          beam_interface_vector(motion_, t + dt, length_, beam_->reference(), tr.x, tr.R);
      const double res = relative_residual(x, xt);
      if (log && o.log_subiterations)
        *log << "    sub-iteration " << k << ": pseudo " << rep.iterations << ", fluid drop "
             << std::setprecision(3) << out.fluid_drop << ", |x| " << x.norm() << ", |x~| "
             << xt.norm() << ", residual " << res << ", |f| " << f.norm() << " N, beam Newton "
             << br.iterations << "\n";
      const bool done = res <= tol && fluid_ok;
      Eigen::VectorXd next = x;
      if (!done && k < max_sub) next = accelerator_->update(x, xt);
      msg.assign(2, 0.0);
      msg[0] = !br.converged ? 2.0 : done ? 1.0 : 0.0;
      msg[1] = res;
      msg.insert(msg.end(), next.data(), next.data() + next.size());
    });
    comm_.broadcast(msg);
    if (msg[0] == 2.0)
      throw RunError("beam: the HHT-alpha Newton iterations did not converge at t = " +
                     std::to_string(t + dt) + " s (sub-iteration " + std::to_string(k) + ")");
    out.interface_residual = msg[1];
    out.converged = msg[0] == 1.0;
    if (out.converged || k == max_sub) break;
    x = Eigen::Map<const Eigen::VectorXd>(msg.data() + 2, Eigen::Index(msg.size() - 2));
  }
  if (!out.converged && log && comm_.is_root())
    *log << "  WARNING: step at t = " << std::setprecision(6) << t + dt << " s reached " << max_sub
         << " sub-iterations without converging (interface residual " << std::setprecision(3)
         << out.interface_residual << " (" << tol << "), fluid drop " << out.fluid_drop << " ("
         << fluid_drop << ") decades); accepted and marked in the history\n";
  {
    const mesh::ProfileScope scope(mesh::Phase::Loads);
    out.loads = solver::integrate_loads(faces, about, comm_);
  }
  ale_->accept();
  on_root(comm_, [&] {
    beam_->accept();
    accelerator_->end_step();
  });
  x_nm1_ = x_n_;
  x_n_ = x;
  set_tip(t + dt, &x_n_);
  out.tip_z = tip_z_;
  out.tip_twist = tip_twist_;
  return out;
}

std::string WingCoupling::write_beam(const std::string& base, long step, double t) const {
  if (!beam_) return {};
  std::ostringstream path;
  path << base << ".beam_" << std::setw(8) << std::setfill('0') << step << ".vtk";
  std::ostringstream title;
  title << "flapwing beam, step " << step << ", t = " << std::setprecision(9) << t << " s";
  // Elastic twist (rotation about the span, degrees) and elastic displacement (in the frame
  // moving with the root, m) of every node, from the interface vector (transfer.hpp).
  const auto& X = beam_->reference();
  const beam::Vec3 span = (X.back() - X.front()).normalized();
  beam::VtkPointArray twist{"twist", 1, {}}, elastic{"elastic_displacement", 3, {}};
  for (std::size_t i = 0; i < X.size(); ++i) {
    const auto u = x_n_.segment<3>(kInterfaceNodeDofs * i);
    twist.values.push_back(x_n_.segment<3>(kInterfaceNodeDofs * i + 3).dot(span) * 180.0 / M_PI);
    for (int c = 0; c < 3; ++c) elastic.values.push_back(length_ * u[c]);
  }
  on_root(comm_, [&] {
    beam::write_vtk(path.str(), beam_->structure(), beam_->accepted(), title.str(),
                    {twist, elastic});
  });
  return comm_.is_root() ? path.str() : std::string();
}

void WingCoupling::save(io::Checkpoint& c,
                        std::map<std::string, mesh::ZoneGather>& zone_fields) const {
  if (!moving_) return;
  auto level = [this](const std::vector<std::vector<double>>& v) -> mesh::ZoneGather {
    std::vector<const std::vector<double>*> p;
    for (const auto& x : v) p.push_back(&x);
    return [this, p](int z) {
      return mesh::gather_zone_nodes(setup_.part, setup_.file.grid, p, comm_, z);
    };
  };
  zone_fields["grid_n"] = level(ale_->level_n());
  zone_fields["grid_nm1"] = level(ale_->level_nm1());
  zone_fields["grid_nm2"] = level(ale_->level_nm2());
  c.integers["grid_steps"] = {std::int64_t(ale_->steps())};
  if (!beam_) return;
  c.global["interface_n"] = std::vector<double>(x_n_.data(), x_n_.data() + x_n_.size());
  c.global["interface_nm1"] = std::vector<double>(x_nm1_.data(), x_nm1_.data() + x_nm1_.size());
  std::vector<double> centres;
  for (int i : ale_->rbf_centres()) centres.push_back(double(i));
  c.global["rbf_centres"] = centres;
  if (comm_.is_root()) {
    c.global["beam"] = beam_->save();
    c.global["accelerator"] = accelerator_->save();
  }
}

void WingCoupling::restore(const io::Checkpoint& c, double dt) {
  auto need = [&](const auto& map, const std::string& name) -> const auto& {
    const auto it = map.find(name);
    if (it == map.end())
      throw InputError("checkpoint: no '" + name +
                       "' (was it written by a run of another kind "
                       "of case? a moving or flexible wing needs its grid and beam state)");
    return it->second;
  };
  if (!moving_) return;
  const auto& zones = setup_.file.grid;
  std::vector<std::vector<double>> lv[3];
  const char* names[3] = {"grid_n", "grid_nm1", "grid_nm2"};
  for (int q = 0; q < 3; ++q) {
    const auto& z = need(c.zone_fields, names[q]);
    for (int p : setup_.part.local) {
      const mesh::Block& piece = setup_.part.pieces.blocks[p];
      if (z[piece.zone].size() != std::size_t(3 * zones.blocks[piece.zone].num_nodes()))
        throw InputError(std::string("checkpoint: '") + names[q] + "' of zone '" +
                         zones.blocks[piece.zone].name + "' does not match the case grid");
      lv[q].push_back(mesh::extract_piece_nodes(z[piece.zone], zones.blocks[piece.zone], piece));
    }
  }
  const auto& gs = need(c.integers, "grid_steps");
  ale_->restore(std::move(lv[0]), std::move(lv[1]), std::move(lv[2]), int(gs.at(0)),
                dt / time_scale_);
  if (!beam_) {
    set_tip(c.time, nullptr);
    return;
  }
  if (c.global.find("interface_n") == c.global.end()) {
    // A checkpoint of the rigid wing continued as a flexible one: the beam starts undeformed,
    // moving rigidly with its root at the checkpoint's time, from the rigid run's flow and grid.
    on_root(comm_, [&] { beam_->start(c.time); });
    x_n_.setZero();
    x_nm1_.setZero();
    started_from_rigid_ = true;
    set_tip(c.time, &x_n_);
    return;
  }
  const auto& xn = need(c.global, "interface_n");
  const auto& xm = need(c.global, "interface_nm1");
  if (long(xn.size()) != x_n_.size() || long(xm.size()) != x_n_.size())
    throw InputError("checkpoint: the beam has " + std::to_string(xn.size() / 6) +
                     " nodes, the case " + std::to_string(x_n_.size() / 6));
  x_n_ = Eigen::Map<const Eigen::VectorXd>(xn.data(), Eigen::Index(xn.size()));
  x_nm1_ = Eigen::Map<const Eigen::VectorXd>(xm.data(), Eigen::Index(xm.size()));
  std::vector<int> centres;
  for (double v : need(c.global, "rbf_centres")) centres.push_back(int(v));
  ale_->set_rbf_centres(centres);
  on_root(comm_, [&] {
    beam_->restore(need(c.global, "beam"));
    accelerator_->restore(need(c.global, "accelerator"));
  });
  set_tip(c.time, &x_n_);
}

}  // namespace flapwing::coupling

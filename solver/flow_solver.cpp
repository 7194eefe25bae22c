#include "solver/flow_solver.hpp"

#include <cmath>
#include <sstream>

#include "mesh/error.hpp"
#include "mesh/moving_grid.hpp"
#include "mesh/profile.hpp"
#include "solver/residual.hpp"

namespace flapwing::solver {

double ResidualNorms::total() const {
  double s = 0.0;
  for (int e = 0; e < 5; ++e) s += (weight[e] * rms[e]) * (weight[e] * rms[e]);
  return std::sqrt(s);
}

double PseudoReport::drop_decades() const {
  const double a = first.total(), b = last.total();
  return (a > 0.0 && b > 0.0) ? std::log10(a / b) : 0.0;
}

FlowSolver::FlowSolver(const mesh::Partition& part, const mesh::HaloExchange& halo,
                       const mesh::Comm& comm, const FlowConfig& cfg)
    : part_(part), halo_(halo), comm_(comm), cfg_(cfg) {
  validate(cfg);
  for (int p : part.local) {
    const mesh::Block& b = part.pieces.blocks[p];
    blocks_.emplace_back(b.cells);
    bmaps_.push_back(make_boundary_map(b, cfg));
    adi_.emplace_back();
    at_rest_.emplace_back();
  }
  configure_mixer();
}

void FlowSolver::configure_mixer() {
  // Weights of p, u, v, w, T (solver/anderson.hpp): rho U^2 = 1, U = 1, (gamma - 1) M^2.
  const double dt_ref = (cfg_.gas.gamma - 1.0) * cfg_.gas.mach * cfg_.gas.mach;
  mixer_.configure(cfg_.anderson_depth, {1.0, 1.0, 1.0, 1.0, 1.0 / dt_ref});
}

void FlowSolver::set_geometry(const mesh::MovingGrid& grid) {
  set_geometry(&grid.metrics(), &grid.motion());
}

void FlowSolver::set_geometry(const std::vector<mesh::BlockMetrics>* metrics,
                              const std::vector<GridMotion>* motion) {
  FLAPWING_ASSERT(metrics && metrics->size() == blocks_.size());
  FLAPWING_ASSERT(!motion || motion->size() == blocks_.size());
  metrics_ = metrics;
  motion_ = motion;
  mixer_.reset();
}

void FlowSolver::set_uniform_state(const Vec5& q) {
  for (BlockFlow& b : blocks_) {
    auto& raw = b.q.raw();
    for (std::size_t c = 0; c < raw.size(); c += 5)
      for (int v = 0; v < 5; ++v) raw[c + v] = q[v];
  }
  mixer_.reset();
}

void FlowSolver::start_time_step() {
  FLAPWING_ASSERT(metrics_);
  for (std::size_t l = 0; l < blocks_.size(); ++l) {
    BlockFlow& b = blocks_[l];
    std::swap(b.vw_n, b.vw_nm1);
    volume_times_conservative(cfg_, (*metrics_)[l], b.q.view(), b.vw_n.view());
  }
  levels_ = levels_ == TimeLevels::Steady ? TimeLevels::Bdf1 : TimeLevels::Bdf2;
  mixer_.reset();
}

void FlowSolver::fill_ghosts() {
  const mesh::ProfileScope scope(mesh::Phase::Ghosts);
  for (std::size_t l = 0; l < blocks_.size(); ++l) {
    const GridMotion& gm = motion_ ? (*motion_)[l] : at_rest_[l];
    fill_boundary_ghosts(cfg_, part_.pieces.blocks[part_.local[l]], (*metrics_)[l], gm,
                         blocks_[l].q.view());
    if (ghost_hook) ghost_hook(int(l), blocks_[l].q.view());
  }
  std::vector<mesh::CellField*> q;
  for (BlockFlow& b : blocks_) q.push_back(&b.q);
  halo_.exchange(q);
}

void FlowSolver::assemble_residual() {
  FLAPWING_ASSERT(metrics_);
  const mesh::ProfileScope scope(mesh::Phase::Residual);
  fill_ghosts();
  if (cfg_.viscous) {
    std::vector<mesh::CellField*> g;
    for (std::size_t l = 0; l < blocks_.size(); ++l) {
      cell_gradients((*metrics_)[l], blocks_[l].q.view(), blocks_[l].grad.view());
      extrapolate_boundary_gradients(part_.pieces.blocks[part_.local[l]], blocks_[l].grad.view());
      g.push_back(&blocks_[l].grad);
    }
    halo_.exchange(g);
  }
  // Inviscid minus viscous fluxes and the physical time term in one sweep over the faces.
  for (std::size_t l = 0; l < blocks_.size(); ++l) {
    BlockFlow& b = blocks_[l];
    const GridMotion& gm = motion_ ? (*motion_)[l] : at_rest_[l];
    block_residual(cfg_, levels_, (*metrics_)[l], gm, b.q.view(), b.grad.view(), b.vw_n.view(),
                   b.vw_nm1.view(), b.res.view(), &bmaps_[l]);
    if (residual_hook) residual_hook(int(l), b.res.view());
  }
}

ResidualNorms FlowSolver::norms() const {
  const mesh::ProfileScope scope(mesh::Phase::Norms);
  std::vector<double> s(6, 0.0);
  for (std::size_t l = 0; l < blocks_.size(); ++l) {
    const mesh::Ijk& n = (*metrics_)[l].cells;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const double inv = 1.0 / (*metrics_)[l].volume(i, j, k, 0);
          const double* r = blocks_[l].res(i, j, k);
          for (int e = 0; e < 5; ++e) s[e] += (r[e] * inv) * (r[e] * inv);
        }
    s[5] += double(n[0]) * n[1] * n[2];
  }
  const std::vector<double> t = comm_.sum_ordered(s);
  ResidualNorms out;
  for (int e = 0; e < 5; ++e) out.rms[e] = std::sqrt(t[e] / t[5]);
  if (cfg_.residual_norm == ResidualNorm::Scaled) {
    // Free-stream flux scales (non-dimensional: rho = U = 1): rho U, rho U^2, rho U H.
    const GasModel& g = cfg_.gas;
    out.weight[kRhoE] = 1.0 / (g.cp() + 0.5);  // H_inf = c_p T_inf + U^2 / 2
  }
  return out;
}

ResidualNorms FlowSolver::residual() {
  assemble_residual();
  return norms();
}

namespace {
bool physical_state(const double* q) {
  return q[kP] > 0.0 && q[kT] > 0.0 && std::isfinite(q[kP] + q[kU] + q[kV] + q[kW] + q[kT]);
}
}  // namespace

void FlowSolver::accelerate(double residual) {
  const mesh::ProfileScope scope(mesh::Phase::Anderson);
  if (cfg_.anderson_depth != mixer_.depth()) configure_mixer();
  if (mixer_.mix(blocks_, part_.local, residual, comm_) == 0) return;
  // A mixed step that leaves the physical states is replaced by the plain update.
  bool bad = false;
  for (std::size_t l = 0; l < blocks_.size() && !bad; ++l) {
    const BlockFlow& b = blocks_[l];
    const mesh::Ijk& n = b.q.cells();
    for (int k = 0; k < n[2] && !bad; ++k)
      for (int j = 0; j < n[1] && !bad; ++j) {
        const double* q = b.q(0, j, k);
        const double* d = b.dq(0, j, k);
        for (int i = 0; i < n[0]; ++i) {
          double s[5];
          for (int v = 0; v < 5; ++v) s[v] = q[5 * i + v] + d[5 * i + v];
          bad |= !physical_state(s);
        }
      }
  }
  if (comm_.any(bad)) mixer_.fall_back(blocks_);
}

void FlowSolver::update() {
  const mesh::ProfileScope scope(mesh::Phase::Update);
  // q += dq with the check of check_state in the same pass (the first bad cell in the same order).
  std::string bad;
  for (std::size_t l = 0; l < blocks_.size(); ++l) {
    BlockFlow& b = blocks_[l];
    const mesh::Ijk& n = b.q.cells();
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j) {
        double* q = b.q(0, j, k);
        const double* d = b.dq(0, j, k);
        bool ok = true;
        for (int c = 0; c < 5 * n[0]; ++c) q[c] += d[c];
        for (int i = 0; i < n[0]; ++i) ok &= physical_state(q + 5 * i);
        if (ok || !bad.empty()) continue;
        for (int i = 0; i < n[0] && bad.empty(); ++i)
          if (!physical_state(q + 5 * i)) bad = bad_state_message(l, i, j, k);
      }
  }
  raise_if_bad(bad);
}

std::string FlowSolver::bad_state_message(std::size_t l, int i, int j, int k) const {
  const double* q = blocks_[l].q(i, j, k);
  const mesh::Block& piece = part_.pieces.blocks[part_.local[l]];
  const double* x = (*metrics_)[l].centre(i, j, k);
  std::ostringstream o;
  o << "non-physical flow state in zone '"
    << (piece.zone < int(zone_names.size()) ? zone_names[piece.zone] : piece.name) << "' cell ("
    << i + piece.zone_offset[0] + 1 << ", " << j + piece.zone_offset[1] + 1 << ", "
    << k + piece.zone_offset[2] + 1 << ") at (" << x[0] << ", " << x[1] << ", " << x[2]
    << "): p = " << q[kP] << ", T = " << q[kT] << ", u = (" << q[kU] << ", " << q[kV] << ", "
    << q[kW] << ")";
  return o.str();
}

void FlowSolver::raise_if_bad(const std::string& bad) const {
  const std::string first = comm_.first_message(bad, !bad.empty());
  if (!first.empty()) throw RunError(first);
}

void FlowSolver::check_state() const {
  const mesh::ProfileScope scope(mesh::Phase::Update);
  std::string bad;
  for (std::size_t l = 0; l < blocks_.size() && bad.empty(); ++l) {
    const BlockFlow& b = blocks_[l];
    const mesh::Ijk& n = b.q.cells();
    for (int k = 0; k < n[2] && bad.empty(); ++k)
      for (int j = 0; j < n[1] && bad.empty(); ++j)
        for (int i = 0; i < n[0] && bad.empty(); ++i)
          if (!physical_state(b.q(i, j, k))) bad = bad_state_message(l, i, j, k);
  }
  raise_if_bad(bad);
}

double FlowSolver::current_cfl() const {
  if (cfg_.cfl_ramp <= 0 || cfg_.cfl_start <= 0.0 || iterations_done_ >= cfg_.cfl_ramp)
    return cfg_.cfl;
  const double f = double(iterations_done_) / double(cfg_.cfl_ramp);
  return cfg_.cfl_start + f * (cfg_.cfl - cfg_.cfl_start);
}

ResidualNorms FlowSolver::iterate() {
  check_state();
  assemble_residual();
  const ResidualNorms r = norms();
  FlowConfig step_cfg = cfg_;
  step_cfg.cfl = current_cfl();
  for (std::size_t l = 0; l < blocks_.size(); ++l) {
    const mesh::ProfileScope scope(mesh::Phase::Implicit);
    BlockFlow& b = blocks_[l];
    const GridMotion& gm = motion_ ? (*motion_)[l] : at_rest_[l];
    local_time_steps(step_cfg, (*metrics_)[l], gm, b.q.view(), b.dtau.view());
    adi_[l].solve(cfg_, levels_, (*metrics_)[l], gm, bmaps_[l], b.q.view(), b.dtau.view(),
                  b.res.view(), b.dq.view());
  }
  accelerate(r.total());
  update();
  ++iterations_done_;
  return r;
}

PseudoReport FlowSolver::solve(int max_iter, double drop, double target) {
  PseudoReport rep;
  mixer_.reset();
  for (int it = 0; it < max_iter; ++it) {
    const ResidualNorms r = iterate();
    if (it == 0) rep.first = r;
    rep.last = r;
    rep.iterations = it + 1;
    if (rep.drop_decades() >= drop || r.total() <= target) break;
  }
  return rep;
}

}  // namespace flapwing::solver

#include "beam/hht.hpp"

#include <cmath>
#include <cstring>

#include "beam/statics.hpp"
#include "mesh/error.hpp"

namespace flapwing::beam {

void RootMotion::evaluate(double t, const Vec3& X, Vec3& x, Mat3& R, Eigen::Matrix<double, 7, 1>& v,
                          Eigen::Matrix<double, 7, 1>& a) const {
  const double w = 2.0 * M_PI * frequency;
  const double z = z0 * std::cos(w * t + phase_z), zd = -w * z0 * std::sin(w * t + phase_z),
               zdd = -w * w * z;
  const double th = theta0 * std::sin(w * t + phase_theta),
               thd = w * theta0 * std::cos(w * t + phase_theta), thdd = -w * w * th;
  const Vec3 n = axis.normalized(), d = direction.normalized();
  R = exp_so3(th * n);
  const Vec3 r = R * (X - pivot);
  x = pivot + r + z * d;
  const Vec3 om = thd * n, omd = thdd * n;
  v.setZero();
  a.setZero();
  v.head<3>() = zd * d + om.cross(r);
  v.segment<3>(3) = om;
  a.head<3>() = zdd * d + omd.cross(r) + om.cross(om.cross(r));
  a.segment<3>(3) = omd;
}

BeamState rigid_frame_state(const Structure& st, const RootMotion& m, double t) {
  BeamState s = st.initial_state();
  s.t = t;
  for (int n = 0; n < st.nodes(); ++n) {
    Eigen::Matrix<double, 7, 1> v, a;
    m.evaluate(t, st.initial_position(n), s.x[n], s.R[n], v, a);
    s.v.segment<7>(kNodeDofs * n) = v;
    s.a.segment<7>(kNodeDofs * n) = a;
  }
  return s;
}

HhtAlpha::HhtAlpha(const Structure& st, const HhtOptions& opt) : st_(st), opt_(opt) {
  if (!(opt.alpha >= -1.0 / 3.0 - 1e-15 && opt.alpha <= 0.0))
    throw InputError("hht: alpha = " + std::to_string(opt.alpha) + " must lie in [-1/3, 0]");
  gamma_ = 0.5 - opt.alpha;
  beta_ = 0.25 * (1.0 - opt.alpha) * (1.0 - opt.alpha);
  constrained_ = st.fixed_mask();
  driven_dof_.assign(st.dofs(), 0);
  f_ext_ = Eigen::VectorXd::Zero(st.dofs());
  S_ = st.make_band();
  rate_jacobian_.assign(st.nodes(), Mat3::Identity());
  dq_ = Eigen::VectorXd::Zero(st.dofs());
  initialize(st.initial_state());
}

void HhtAlpha::set_root_motion(const RootMotion& m, const std::vector<int>& driven_nodes) {
  if (opt_.floating_frame && m.theta0 != 0.0)
    throw InputError("hht: the floating frame (eq. 34) supports plunge only, not theta0 = " +
                     std::to_string(m.theta0));
  motion_ = m;
  driven_ = driven_nodes;
  constrained_ = st_.fixed_mask();
  driven_dof_.assign(st_.dofs(), 0);
  for (int n : driven_)
    for (int d = 0; d < kNodeDofs; ++d) {
      constrained_[kNodeDofs * n + d] = 1;
      driven_dof_[kNodeDofs * n + d] = 1;
    }
}

void HhtAlpha::set_loads(const Eigen::VectorXd& f) {
  FLAPWING_ASSERT(f.size() == st_.dofs());
  f_ext_ = f;
}

Vec3 HhtAlpha::frame_offset() const {
  if (!opt_.floating_frame) return Vec3::Zero();
  Vec3 x;
  Mat3 R;
  Eigen::Matrix<double, 7, 1> v, a;
  motion_.evaluate(trial_.t, motion_.pivot, x, R, v, a);  // no pitch: x = pivot + z_m d
  return x - motion_.pivot;
}

void HhtAlpha::prescribe(BeamState& s, double t) const {
  if (opt_.floating_frame) {  // driven nodes rest at their initial place in the frame
    for (int n : driven_) {
      s.x[n] = st_.initial_position(n);
      s.R[n] = Mat3::Identity();
      s.alpha[n] = 0.0;
      s.v.segment<7>(kNodeDofs * n).setZero();
      s.a.segment<7>(kNodeDofs * n).setZero();
    }
    return;
  }
  for (int n : driven_) {
    Eigen::Matrix<double, 7, 1> v, a;
    motion_.evaluate(t, st_.initial_position(n), s.x[n], s.R[n], v, a);
    s.alpha[n] = 0.0;
    s.v.segment<7>(kNodeDofs * n) = v;
    s.a.segment<7>(kNodeDofs * n) = a;
  }
}

void HhtAlpha::rigid_predictor(const BeamState& s0, BeamState& s) const {
  // Carry the free nodes along with the rigid increment of the (first) driven node's frame,
  // so that Newton does not start with the whole root increment strained into one element.
  if (driven_.empty() || opt_.floating_frame) return;
  const int r = driven_[0];
  const Mat3 dR = s.R[r] * s0.R[r].transpose();
  for (int n = 0; n < s.nodes(); ++n) {
    if (driven_dof_[kNodeDofs * n]) continue;
    s.x[n] = s.x[r] + dR * (s0.x[n] - s0.x[r]);
    s.R[n] = dR * s0.R[n];
  }
}

double HhtAlpha::free_norm(const Eigen::VectorXd& r) const {
  double s = 0.0;
  for (int i = 0; i < r.size(); ++i)
    if (!constrained(i)) s += r[i] * r[i];
  return std::sqrt(s);
}

void HhtAlpha::initialize(const BeamState& s) {
  state_ = s;
  prescribe(state_, state_.t);
  // Initial acceleration of the free DOFs from M a = f_ext - f_int - g(v) - M_fp a_p.
  st_.internal(state_, &f_int_n_, nullptr);
  Eigen::VectorXd a = state_.a;
  for (int i = 0; i < st_.dofs(); ++i)
    if (!constrained(i)) a[i] = 0.0;
  S_.set_zero();
  BeamState s0 = state_;
  s0.a = a;
  Eigen::VectorXd fk = st_.inertia(state_, state_.v, total_acceleration(s0), &S_, 1.0, 0.0);
  Eigen::VectorXd r = f_ext_ - f_int_n_ - fk;
  bool any_mass = false;
  for (int i = 0; i < st_.dofs(); ++i) {
    if (constrained(i)) {
      S_.constrain(i);
      r[i] = 0.0;
    } else if (S_(i, i) != 0.0) {
      any_mass = true;
    }
  }
  if (any_mass && S_.factorize()) {
    S_.solve(r);
    for (int i = 0; i < st_.dofs(); ++i)
      if (!constrained(i)) state_.a[i] = r[i];
  }
  f_ext_n_ = f_ext_;
  trial_ = state_;
  f_int_trial_ = f_int_n_;
}

void HhtAlpha::update_rates(BeamState& s, double h) const {
  const BeamState& s0 = state_;
  const double b = beta_, g = gamma_;
  for (int node = 0; node < s.nodes(); ++node) {
    const int k = kNodeDofs * node;
    // Total increment over the step, the rotation as the spatial incremental rotation vector
    // (R = exp(dtheta) R_n).
    dq_.segment<3>(k) = s.x[node] - s0.x[node];
    dq_.segment<3>(k + 3) = log_so3(s.R[node] * s0.R[node].transpose());
    dq_[k + 6] = s.alpha[node] - s0.alpha[node];
  }
  for (int i = 0; i < st_.dofs(); ++i) {
    if (driven_dof_[i]) continue;  // exact rates set by prescribe()
    // Eqs. (30)-(31).
    s.a[i] = (dq_[i] - h * s0.v[i] - h * h * (0.5 - b) * s0.a[i]) / (b * h * h);
    s.v[i] = s0.v[i] + h * ((1.0 - g) * s0.a[i] + g * s.a[i]);
  }
}

Eigen::VectorXd HhtAlpha::total_acceleration(const BeamState& s) const {
  if (!opt_.floating_frame) return s.a;
  // Floating frame, eq. (34): f_Km = M (a + A_frame) + g(v), A_frame uniform (plunge).
  Vec3 x;
  Mat3 R;
  Eigen::Matrix<double, 7, 1> v, a;
  motion_.evaluate(s.t, Vec3::Zero(), x, R, v, a);
  Eigen::VectorXd at = s.a;
  for (int n = 0; n < st_.nodes(); ++n) at.segment<3>(kNodeDofs * n) += a.head<3>();
  return at;
}

bool HhtAlpha::evaluate(BeamState& s, double h, bool matrices, Eigen::VectorXd& r,
                        double& relative) {
  const double al = opt_.alpha, b = beta_, g = gamma_;
  const int n = st_.dofs();
  update_rates(s, h);
  if (matrices) {
    S_.set_zero();
    st_.internal(s, &f_int_trial_, &S_);
    // Scale K by (1 + alpha), then add K_Dyn of eq. (32).
    for (int j = 0; j < n; ++j)
      for (int i = std::max(0, j - S_.upper()); i <= std::min(n - 1, j + S_.lower()); ++i)
        S_(i, j) *= (1.0 + al);
    // d(dtheta)/d(correction) = T_s^{-1}(dtheta) for the rotations (R <- exp(d) R), so that
    // d a / d(correction) = T / (beta h^2) and d v / d(correction) = gamma T / (beta h) by
    // eqs. (30)-(31); plus d f_k / dq at fixed rates (CorotationalBeam::inertia): the
    // iteration matrix is the exact derivative of the residual of eq. (35).
    for (int node = 0; node < s.nodes(); ++node)
      rate_jacobian_[node] = ts_inv(dq_.segment<3>(kNodeDofs * node + 3));
    fk_ = st_.inertia(s, s.v, total_acceleration(s), &S_, 1.0 / (b * h * h), g / (b * h), 1.0,
                      &rate_jacobian_);
    floor_ = roundoff_floor(S_, s);  // kept for the evaluations without matrices
  } else {
    st_.internal(s, &f_int_trial_, nullptr);
    fk_ = st_.inertia(s, s.v, total_acceleration(s), nullptr, 0.0, 0.0);
  }
  r = (1.0 + al) * (f_ext_ - f_int_trial_) - fk_ - al * (f_ext_n_ - f_int_n_);
  const double scale =
      std::max({free_norm(fk_), free_norm(f_int_trial_), free_norm(f_ext_), 1e-30});
  relative = free_norm(r) / scale;
  return free_norm(r) <= std::max(opt_.tolerance * scale, floor_);
}

Eigen::VectorXd HhtAlpha::step_residual(const BeamState& s, double dt, Eigen::MatrixXd* S) {
  FLAPWING_ASSERT(dt > 0.0 && s.nodes() == st_.nodes());
  BeamState t = s;
  t.t = state_.t + dt;
  Eigen::VectorXd r;
  double relative;
  const Eigen::VectorXd f_int_saved = f_int_trial_;
  const double floor_saved = floor_;
  evaluate(t, dt, S != nullptr, r, relative);
  f_int_trial_ = f_int_saved;
  floor_ = floor_saved;
  if (S) *S = S_.to_dense();
  return r;
}

StepReport HhtAlpha::solve_step(double h) {
  FLAPWING_ASSERT(h > 0.0);
  const int n = st_.dofs();
  const BeamState& s0 = state_;
  BeamState& s = trial_;
  s = s0;
  s.t = s0.t + h;
  prescribe(s, s.t);
  rigid_predictor(s0, s);
  StepReport rep;
  Eigen::VectorXd r(n);
  double relative = 0.0;
  floor_ = 0.0;
  bool expect_convergence = false;
  for (int it = 0; it <= opt_.max_iterations; ++it) {
    // When the last contraction predicts convergence, check it before assembling matrices.
    if (expect_convergence) {
      if (evaluate(s, h, false, r, relative)) {
        rep.residuals.push_back(relative);
        rep.converged = true;
        break;
      }
    }
    const bool done = evaluate(s, h, true, r, relative);
    rep.residuals.push_back(relative);
    if (done) {
      rep.converged = true;
      break;
    }
    if (it == opt_.max_iterations) break;
    const size_t k = rep.residuals.size();
    expect_convergence =
        k >= 2 &&
        rep.residuals[k - 1] * rep.residuals[k - 1] / rep.residuals[k - 2] < 0.1 * opt_.tolerance;
    for (int i = 0; i < n; ++i)
      if (constrained(i)) {
        S_.constrain(i);
        r[i] = 0.0;
      }
    if (!S_.factorize()) throw RunError("hht: singular iteration matrix");
    S_.solve(r);
    rep.corrections.push_back(free_norm(r));
    s.increment(r);
    rep.iterations = it + 1;
  }
  return rep;
}

void HhtAlpha::accept() {
  state_ = trial_;
  f_int_n_ = f_int_trial_;  // internal force of the final residual evaluation
  f_ext_n_ = f_ext_;
}

StepReport HhtAlpha::step(double dt) {
  StepReport r = solve_step(dt);
  if (!r.converged)
    throw RunError("hht: Newton did not converge at t = " + std::to_string(state_.t + dt));
  accept();
  return r;
}

std::vector<double> HhtAlpha::save() const {
  const int nn = state_.nodes(), n = st_.dofs();
  std::vector<double> d;
  d.reserve(1 + 13 * nn + 4 * n);
  d.push_back(state_.t);
  for (int i = 0; i < nn; ++i) {
    for (int k = 0; k < 3; ++k) d.push_back(state_.x[i][k]);
    for (int k = 0; k < 9; ++k) d.push_back(state_.R[i].data()[k]);
    d.push_back(state_.alpha[i]);
  }
  for (const Eigen::VectorXd* v : {&state_.v, &state_.a, &f_int_n_, &f_ext_n_})
    d.insert(d.end(), v->data(), v->data() + n);
  return d;
}

void HhtAlpha::restore(const std::vector<double>& d) {
  const int nn = st_.nodes(), n = st_.dofs();
  if (d.size() != static_cast<size_t>(1 + 13 * nn + 4 * n))
    throw InputError("hht: checkpoint of size " + std::to_string(d.size()) +
                     " does not match the structure");
  size_t p = 0;
  BeamState s = st_.initial_state();
  s.t = d[p++];
  for (int i = 0; i < nn; ++i) {
    for (int k = 0; k < 3; ++k) s.x[i][k] = d[p++];
    for (int k = 0; k < 9; ++k) s.R[i].data()[k] = d[p++];
    s.alpha[i] = d[p++];
  }
  for (Eigen::VectorXd* v : {&s.v, &s.a, &f_int_n_, &f_ext_n_}) {
    v->resize(n);
    std::memcpy(v->data(), d.data() + p, sizeof(double) * n);
    p += n;
  }
  state_ = s;
  trial_ = s;
  f_int_trial_ = f_int_n_;
}

}  // namespace flapwing::beam

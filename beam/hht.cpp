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
  if (!(opt.rayleigh_mass >= 0.0 && std::isfinite(opt.rayleigh_mass)))
    throw InputError("hht: Rayleigh mass coefficient = " + std::to_string(opt.rayleigh_mass) +
                     " must be finite and non-negative");
  if (!(opt.rayleigh_stiffness >= 0.0 && std::isfinite(opt.rayleigh_stiffness)))
    throw InputError("hht: Rayleigh stiffness coefficient = " +
                     std::to_string(opt.rayleigh_stiffness) + " must be finite and non-negative");
  if (damped()) C_ = st.make_band();
  constrained_ = st.fixed_mask();
  driven_dof_.assign(st.dofs(), 0);
  f_ext_ = Eigen::VectorXd::Zero(st.dofs());
  S_ = st.make_band();
  rate_jacobian_.assign(st.nodes(), Mat3::Identity());
  dq_ = Eigen::VectorXd::Zero(st.dofs());
  initialize(st.initial_state());
}

void HhtAlpha::set_root_motion(const RootMotion& m, const std::vector<int>& driven_nodes) {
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

HhtAlpha::Frame HhtAlpha::frame(double t) const {
  // The root frame of eq. (34): the rigid motion of RootMotion evaluated at the pivot, where
  // x = pivot + z_m d, R = Q = exp(theta_m axis), v = (z_m' d, w), a = (z_m'' d, w').
  Vec3 x;
  Mat3 R;
  Eigen::Matrix<double, 7, 1> v, a;
  motion_.evaluate(t, motion_.pivot, x, R, v, a);
  Frame F;
  F.c = x;
  F.Q = R;
  F.cd = v.head<3>();
  F.w = v.segment<3>(3);
  F.cdd = a.head<3>();
  F.wd = a.segment<3>(3);
  return F;
}

BeamState HhtAlpha::to_absolute(const BeamState& s, const Frame& F) const {
  // x = c + Q r, R = Q R_rel, r = x_rel - pivot; rates by differentiating in time with
  // Q' = skew(w) Q (relative angular rates are spatial in the frame: R_rel' = skew(w_rel) R_rel).
  BeamState b = s;
  const Mat3& Q = F.Q;
  for (int n = 0; n < s.nodes(); ++n) {
    const int k = kNodeDofs * n;
    const Vec3 r = Q * (s.x[n] - motion_.pivot);
    b.x[n] = F.c + r;
    b.R[n] = Q * s.R[n];
    const Vec3 vr = Q * s.v.segment<3>(k), wr = Q * s.v.segment<3>(k + 3);
    b.v.segment<3>(k) = F.cd + F.w.cross(r) + vr;
    b.v.segment<3>(k + 3) = F.w + wr;
    b.a.segment<3>(k) = F.cdd + F.wd.cross(r) + F.w.cross(F.w.cross(r)) + 2.0 * F.w.cross(vr) +
                        Q * s.a.segment<3>(k);
    b.a.segment<3>(k + 3) = F.wd + F.w.cross(wr) + Q * s.a.segment<3>(k + 3);
  }
  return b;
}

BeamState HhtAlpha::absolute(const BeamState& s) const {
  if (!opt_.floating_frame) return s;
  return to_absolute(s, frame(s.t));
}

Vec3 HhtAlpha::frame_offset() const {
  if (!opt_.floating_frame) return Vec3::Zero();
  const Frame F = frame(trial_.t);
  return F.c - F.Q * motion_.pivot;
}

Mat3 HhtAlpha::frame_rotation() const {
  if (!opt_.floating_frame) return Mat3::Identity();
  return frame(trial_.t).Q;
}

double HhtAlpha::kinetic_energy() const {
  return st_.kinetic_energy(opt_.floating_frame ? absolute(trial_) : trial_);
}

Eigen::VectorXd HhtAlpha::loads_at(const Eigen::VectorXd& f, double t) const {
  if (!opt_.floating_frame) return f;
  // Global loads into the frame: force and moment by Q^T, bimoment unchanged.
  const Mat3 Qt = frame(t).Q.transpose();
  Eigen::VectorXd g = f;
  for (int n = 0; n < st_.nodes(); ++n) {
    g.segment<3>(kNodeDofs * n) = Qt * f.segment<3>(kNodeDofs * n);
    g.segment<3>(kNodeDofs * n + 3) = Qt * f.segment<3>(kNodeDofs * n + 3);
  }
  return g;
}

void HhtAlpha::prescribe(BeamState& s, double t) const {
  if (prescribed_) prescribed_(t, s);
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
  Eigen::VectorXd fk;
  if (opt_.floating_frame) {
    // d f_k / d a_rel = P M Q (the absolute acceleration carries Q a_rel).
    const Frame F = frame(state_.t);
    const BeamState sa = to_absolute(s0, F);
    Mat7 T = Mat7::Identity();
    T.block<3, 3>(0, 0) = F.Q;
    T.block<3, 3>(3, 3) = F.Q;
    frame_ta_.assign(st_.nodes(), T);
    fk = st_.inertia_in_frame(sa, sa.v, sa.a, F.Q, &S_, &frame_ta_, nullptr, nullptr);
  } else {
    fk = st_.inertia(state_, state_.v, s0.a, &S_, 1.0, 0.0);
  }
  damping_ready_ = false;
  prepare_damping();
  Eigen::VectorXd r = loads_at(f_ext_, state_.t) - f_int_n_ - fk;
  if (damped()) r -= f_d_n_;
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
  f_ext_n_ = loads_at(f_ext_, state_.t);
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

void HhtAlpha::prepare_damping() {
  if (!damped() || damping_ready_) return;
  // C = a_M M + b_K sym(K) at the accepted state (in the frame with floating_frame: both are
  // objective, so the relative configuration gives them in frame components).
  C_.set_zero();
  const int n = st_.dofs();
  if (opt_.rayleigh_stiffness != 0.0) {
    st_.internal(state_, nullptr, &C_);
    for (int j = 0; j < n; ++j)
      for (int i = j; i <= std::min(n - 1, j + C_.lower()); ++i) {
        const double m = 0.5 * opt_.rayleigh_stiffness * (C_(i, j) + C_(j, i));
        C_(i, j) = m;
        C_(j, i) = m;
      }
  }
  if (opt_.rayleigh_mass != 0.0) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    st_.inertia(state_, zero, zero, &C_, opt_.rayleigh_mass, 0.0);
  }
  f_d_n_ = C_.multiply(relative_velocity(state_));
  damping_ready_ = true;
}

Eigen::VectorXd HhtAlpha::relative_velocity(const BeamState& s) const {
  if (opt_.floating_frame || driven_.empty()) return s.v;
  // Rigid velocity field of the root frame at the current positions: c' + w x (x - c), w.
  const Frame F = frame(s.t);
  Eigen::VectorXd v = s.v;
  for (int node = 0; node < s.nodes(); ++node) {
    const int k = kNodeDofs * node;
    v.segment<3>(k) -= F.cd + F.w.cross(s.x[node] - F.c);
    v.segment<3>(k + 3) -= F.w;
  }
  return v;
}

Eigen::VectorXd HhtAlpha::damping_force(const BeamState& s, double h, bool matrices) {
  const Eigen::VectorXd fd = C_.multiply(relative_velocity(s));
  if (!matrices) return fd;
  // d v_rel / d(correction) per node: (cv I - skew(w), cv T_s^{-1}, cv) with w the frame's
  // angular velocity in the inertial frame with root motion (the rigid field moves with x).
  const double cv = gamma_ / (beta_ * h), scale = 1.0 + opt_.alpha;
  const Mat3 W = (opt_.floating_frame || driven_.empty()) ? Mat3::Zero() : skew(frame(s.t).w);
  const int n = st_.dofs();
  for (int node = 0; node < s.nodes(); ++node) {
    Mat7 D = Mat7::Zero();
    D.block<3, 3>(0, 0) = cv * Mat3::Identity() - W;
    D.block<3, 3>(3, 3) = cv * rate_jacobian_[node];
    D(6, 6) = cv;
    const int c0 = kNodeDofs * node;
    for (int i = std::max(0, c0 - C_.upper()); i <= std::min(n - 1, c0 + 6 + C_.lower()); ++i) {
      Eigen::Matrix<double, 1, 7> row;
      for (int l = 0; l < 7; ++l) row[l] = C_.in_band(i, c0 + l) ? C_(i, c0 + l) : 0.0;
      const Eigen::Matrix<double, 1, 7> cd = row * D;
      for (int l = 0; l < 7; ++l)
        if (S_.in_band(i, c0 + l)) S_.add(i, c0 + l, scale * cd[l]);
    }
  }
  return fd;
}

Eigen::VectorXd HhtAlpha::inertia_force(const BeamState& s, double h, bool matrices) {
  const double ca = 1.0 / (beta_ * h * h), cv = gamma_ / (beta_ * h);
  if (matrices)  // d(dtheta)/d(correction) = T_s^{-1}(dtheta) (R <- exp(d) R)
    for (int node = 0; node < s.nodes(); ++node)
      rate_jacobian_[node] = ts_inv(dq_.segment<3>(kNodeDofs * node + 3));
  if (!opt_.floating_frame) {
    // d a / d(correction) = T / (beta h^2) and d v / d(correction) = gamma T / (beta h) by
    // eqs. (30)-(31); plus d f_k / dq at fixed rates (CorotationalBeam::inertia): the
    // iteration matrix is the exact derivative of the residual of eq. (35).
    if (!matrices) return st_.inertia(s, s.v, s.a, nullptr, 0.0, 0.0);
    return st_.inertia(s, s.v, s.a, &S_, ca, cv, 1.0, &rate_jacobian_);
  }
  // Floating frame (eq. 34): the absolute inertia force of the relative motion carried by the
  // frame, rotated into the frame, P f_k(q_abs, v_abs, a_abs) (see HhtOptions).
  const Frame F = frame(s.t);
  const BeamState sa = to_absolute(s, F);
  if (!matrices)
    return st_.inertia_in_frame(sa, sa.v, sa.a, F.Q, nullptr, nullptr, nullptr, nullptr);
  // Chain rule, per node, for the correction d in the frame (x_rel += d_u, R_rel <- exp(d_w)
  // R_rel): the absolute correction is (Q d_u, Q d_w, d_alpha); with dv_rel = cv T d and
  // da_rel = ca T d (eqs. 30-31), v_abs and a_abs vary as
  //   dv_u = (skew(w) + cv) Q d_u,   da_u = (skew(w') + skew(w)^2 + 2 cv skew(w) + ca) Q d_u
  //   dv_w = cv Q T d_w,             da_w = (cv skew(w) + ca) Q T d_w
  // (the w' x r, centripetal and Coriolis terms through r = x_rel - pivot and v_rel, the Euler
  // term w x Q omega_rel through omega_rel); warping as without the frame.
  const Mat3 W = skew(F.w), Wd = skew(F.wd), I = Mat3::Identity();
  const Mat3 Tv_u = (W + cv * I) * F.Q, Ta_u = (Wd + W * W + 2.0 * cv * W + ca * I) * F.Q;
  const Mat3 Tv_w = cv * F.Q, Ta_w = (cv * W + ca * I) * F.Q;
  frame_ta_.resize(s.nodes());
  frame_tv_.resize(s.nodes());
  frame_tq_.resize(s.nodes());
  for (int node = 0; node < s.nodes(); ++node) {
    const Mat3& T = rate_jacobian_[node];
    Mat7& ta = frame_ta_[node];
    Mat7& tv = frame_tv_[node];
    Mat7& tq = frame_tq_[node];
    ta.setZero();
    tv.setZero();
    tq.setZero();
    tq.block<3, 3>(0, 0) = F.Q;
    tq.block<3, 3>(3, 3) = F.Q;
    tq(6, 6) = 1.0;
    tv.block<3, 3>(0, 0) = Tv_u;
    tv.block<3, 3>(3, 3) = Tv_w * T;
    tv(6, 6) = cv;
    ta.block<3, 3>(0, 0) = Ta_u;
    ta.block<3, 3>(3, 3) = Ta_w * T;
    ta(6, 6) = ca;
  }
  return st_.inertia_in_frame(sa, sa.v, sa.a, F.Q, &S_, &frame_ta_, &frame_tv_, &frame_tq_);
}

bool HhtAlpha::evaluate(BeamState& s, double h, bool matrices, Eigen::VectorXd& r,
                        double& relative) {
  const double al = opt_.alpha;
  const int n = st_.dofs();
  update_rates(s, h);
  if (matrices) {
    S_.set_zero();
    st_.internal(s, &f_int_trial_, &S_);
    // Scale K by (1 + alpha), then add K_Dyn of eq. (32). With the floating frame the
    // internal force and tangent are those of the relative configuration: the co-rotational
    // element is objective, f_int(Q q) = P^T f_int(q).
    for (int j = 0; j < n; ++j)
      for (int i = std::max(0, j - S_.upper()); i <= std::min(n - 1, j + S_.lower()); ++i)
        S_(i, j) *= (1.0 + al);
    fk_ = inertia_force(s, h, true);
    floor_ = roundoff_floor(S_, s);  // kept for the evaluations without matrices
  } else {
    st_.internal(s, &f_int_trial_, nullptr);
    fk_ = inertia_force(s, h, false);
  }
  const Eigen::VectorXd fe = loads_at(f_ext_, s.t);
  r = (1.0 + al) * (fe - f_int_trial_) - fk_ - al * (f_ext_n_ - f_int_n_);
  double fd_norm = 0.0;
  if (damped()) {  // Rayleigh damping beside the internal force, alpha-weighted as f_int
    const Eigen::VectorXd fd = damping_force(s, h, matrices);
    r -= (1.0 + al) * fd - al * f_d_n_;
    fd_norm = free_norm(fd);
  }
  const double scale =
      std::max({free_norm(fk_), free_norm(f_int_trial_), free_norm(fe), fd_norm, 1e-30});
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
  prepare_damping();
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
  prepare_damping();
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
  f_ext_n_ = loads_at(f_ext_, trial_.t);
  damping_ready_ = false;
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
  damping_ready_ = false;
}

}  // namespace flapwing::beam

#pragma once
// HHT-alpha time integration (Hilber, Hughes & Taylor 1977) of the co-rotational beam, paper
// section 3.4, eqs. (28)-(37): Newmark kinematics (28)-(31) on the spatial incremental
// rotation, the HHT equilibrium (35) solved by Newton-Raphson with the iteration matrix
// (1 + alpha) K_G + K_Dyn (eqs. 32, 36), here with the rotation-rate Jacobian T_s^{-1}(dtheta)
// and the full inertia stiffness d f_k/dq (co-rotated mass and gyroscopic force; Le, Battini &
// Hjiaj 2014): the exact derivative of the residual, so Newton is quadratic. Newton starts from q_n
// carried rigidly with the increment of the root frame (without root motion: from q_n, where the
// first iteration is the predictor of eqs. 36-37). Prescribed root motion (plunge z_m(t), pitch
// theta_m(t)) is imposed on driven nodes as exact rigid-body kinematics, or (floating_frame)
// through the moving root frame of eq. (34), with loads supplied from outside each step (the
// coupling may re-solve a step with new loads before accepting it).
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "beam/structure.hpp"

namespace flapwing::beam {

struct HhtOptions {
  double alpha = -0.05;  // in [-1/3, 0]; gamma = 1/2 - alpha, beta = (1 - alpha)^2 / 4
  int max_iterations = 30;
  double tolerance = 1e-8;  // on |residual| / max(|f_k|, |f_int|, |f_ext|)
  // false: driven nodes follow the root motion exactly in the inertial frame. true: the
  // floating frame of Cho et al. (2016), eq. (34), for plunge and pitch (relative kinematics
  // of a moving frame as in Geradin & Cardona 2001, Flexible Multibody Dynamics): the
  // structure is solved in the moving root frame,
  //   x_abs = c(t) + Q(t) (x_rel - pivot),  R_abs = Q(t) R_rel,
  // c = pivot + z_m d, Q = exp(theta_m axis), driven nodes held at their initial place in the
  // frame. The inertia force is the absolute one, f_k(q_abs, v_abs, a_abs), at the rates of
  // the relative motion carried by the frame (w, w' its angular velocity and acceleration,
  // r = x_rel - pivot):
  //   v = c' + w x Q r + Q v_rel,
  //   a = c'' + w' x Q r + w x (w x Q r) + 2 w x Q v_rel + Q a_rel,
  //   omega = w + Q omega_rel,  omega' = w' + w x Q omega_rel + Q omega_rel',
  // rotated into the frame by Q^T (for plunge only the paper's f_Km = f_K + M A_frame). The
  // internal force is that of the relative state (objectivity of the co-rotational element),
  // and the external loads, given in the global frame (set_loads, as the coupling passes
  // them), are rotated into the frame by Q(t)^T. The iteration matrix is the exact derivative
  // of this residual (chain rule through the frame).
  bool floating_frame = false;
  // Rayleigh damping C = a_M M + b_K K (Clough & Penzien 1993, sec. 12-3; damping ratio of a
  // mode of circular frequency w: zeta = a_M / (2 w) + b_K w / 2). M and the symmetric part of
  // the tangent K are those of the accepted state t_n, held for the step (the "committed"
  // tangent), and act on the velocity relative to the root frame (the absolute velocity
  // without root motion), so rigid motion of the root is not damped. The damping force
  // f_d = C v_rel enters eq. (35) next to f_int, (1 + alpha) f_d,n+1 - alpha f_d,n.
  double rayleigh_mass = 0.0;       // a_M, 1/s
  double rayleigh_stiffness = 0.0;  // b_K, s
};

// Rigid motion of the root frame: plunge z_m(t) = z0 cos(2 pi f t + phase_z) along
// `direction` and pitch theta_m(t) = theta0 sin(2 pi f t + phase_theta) about `axis` through
// `pivot` (paper section 5: z_m = z0 cos(2 pi f_m t), theta_m = theta0 sin(2 pi f_m t)).
struct RootMotion {
  double z0 = 0.0, theta0 = 0.0, frequency = 0.0;
  double phase_z = 0.0, phase_theta = 0.0;
  Vec3 direction = Vec3(0.0, 0.0, 1.0);
  Vec3 axis = Vec3(0.0, 1.0, 0.0);
  Vec3 pivot = Vec3::Zero();

  // Position, rotation, velocity (7) and acceleration (7) of a driven node at time t.
  void evaluate(double t, const Vec3& X, Vec3& x, Mat3& R, Eigen::Matrix<double, 7, 1>& v,
                Eigen::Matrix<double, 7, 1>& a) const;
};

// The whole structure moving rigidly with the root frame at time t (positions, rotations and
// rates): a start consistent with the prescribed motion.
BeamState rigid_frame_state(const Structure& st, const RootMotion& m, double t);

struct StepReport {
  bool converged = false;
  int iterations = 0;
  std::vector<double> residuals;    // |r| / scale at each evaluation
  std::vector<double> corrections;  // |correction| (free DOFs) of each Newton iteration
};

class HhtAlpha {
 public:
  HhtAlpha(const Structure& st, const HhtOptions& opt);
  // Starts from `s` (velocities included) at time s.t; the initial acceleration follows from
  // equilibrium with the loads set so far.
  void initialize(const BeamState& s);
  void set_root_motion(const RootMotion& m, const std::vector<int>& driven_nodes);
  // Motion of constrained DOFs (Structure::fix) other than the driven nodes: fn(t, s) sets
  // their positions, rotations or warping amplitudes at time t (with floating_frame: in the
  // frame); their rates follow from eqs. (30)-(31) like those of the free DOFs.
  void set_prescribed_motion(std::function<void(double, BeamState&)> fn) {
    prescribed_ = std::move(fn);
  }
  // External nodal forces and moments (7 per node, global frame) acting at t_{n+1}.
  void set_loads(const Eigen::VectorXd& f);
  // Solves t_n -> t_n + dt from the accepted state; may be called again (new loads) before
  // accept(). The trial state is then current().
  StepReport solve_step(double dt);
  void accept();
  StepReport step(double dt);

  // The trial (after accept(): accepted) state. Without floating_frame it is absolute; with
  // floating_frame it is relative to the root frame at its time (positions, rotations, rates
  // and accelerations as seen in the frame; driven nodes at rest at their initial place):
  // absolute(current()) maps it to the inertial frame.
  const BeamState& current() const { return trial_; }
  // Rigid map of the root frame at the current time (identity unless floating_frame):
  // absolute positions are frame_offset() + frame_rotation() * current().x[i] and absolute
  // rotations frame_rotation() * current().R[i]; with plunge only frame_offset() = z_m d.
  Vec3 frame_offset() const;
  Mat3 frame_rotation() const;
  // A state of this integrator (current(), accepted()) in the inertial frame at its time s.t:
  // positions, rotations, warping, velocities and accelerations (s itself unless
  // floating_frame).
  BeamState absolute(const BeamState& s) const;
  const BeamState& accepted() const { return state_; }
  double time() const { return state_.t; }
  double strain_energy() const { return st_.internal(trial_, nullptr, nullptr); }
  // Kinetic energy of the absolute motion (with floating_frame, of absolute(current())).
  double kinetic_energy() const;

  // Diagnostic (tests): the residual r of eq. (35) for the step of length dt from accepted()
  // at the configuration of `s` (positions, rotations, warping; the free rates follow from
  // eqs. 30-31, driven DOFs keep the rates of s; with floating_frame all of it relative to the
  // frame and r in the frame), and if S is non-null the dense iteration
  // matrix Newton uses, S = -dr/d(correction) with R <- exp(correction) R. Rows and columns of
  // constrained DOFs are not meaningful.
  Eigen::VectorXd step_residual(const BeamState& s, double dt, Eigen::MatrixXd* S = nullptr);

  // Checkpoint of the full accepted state as a flat vector; restore continues bit for bit.
  std::vector<double> save() const;
  void restore(const std::vector<double>& data);

 private:
  bool constrained(int dof) const { return constrained_[dof] != 0; }
  void prescribe(BeamState& s, double t) const;
  void rigid_predictor(const BeamState& s0, BeamState& s) const;
  // Rates of s from eqs. (30)-(31) for the step of length h from the accepted state; the
  // total increments into dq_.
  void update_rates(BeamState& s, double h) const;
  // The root frame at time t (floating frame, eq. 34): x_abs = c + Q (x_rel - pivot), the
  // frame's velocity c', acceleration c'', spatial angular velocity w and its rate wd.
  struct Frame {
    Vec3 c, cd, cdd, w, wd;
    Mat3 Q;
  };
  Frame frame(double t) const;
  BeamState to_absolute(const BeamState& s, const Frame& F) const;
  // External loads as they enter eq. (35) at time t: global, or rotated into the frame.
  Eigen::VectorXd loads_at(const Eigen::VectorXd& f, double t) const;
  // Inertia force f_k entering eq. (35) at s (rates updated); with matrices its derivative
  // (1 / (beta h^2), gamma / (beta h) the Newmark factors) is added into S_.
  Eigen::VectorXd inertia_force(const BeamState& s, double h, bool matrices);
  // Residual r of eq. (35) at s (rates updated), |r| / scale in relative; the iteration matrix
  // into S_ if `matrices`. Returns whether the convergence test passes.
  bool evaluate(BeamState& s, double h, bool matrices, Eigen::VectorXd& r, double& relative);
  double free_norm(const Eigen::VectorXd& r) const;
  bool damped() const { return opt_.rayleigh_mass != 0.0 || opt_.rayleigh_stiffness != 0.0; }
  // Rayleigh damping: C_ of the accepted state (once per accepted state) and f_d,n.
  void prepare_damping();
  // Velocity of s relative to the root frame (see HhtOptions::rayleigh_mass).
  Eigen::VectorXd relative_velocity(const BeamState& s) const;
  // f_d = C_ v_rel(s); with matrices adds (1 + alpha) C_ d v_rel / d(correction) into S_.
  Eigen::VectorXd damping_force(const BeamState& s, double h, bool matrices);

  const Structure& st_;
  HhtOptions opt_;
  double gamma_ = 0.5, beta_ = 0.25;
  RootMotion motion_;
  std::vector<int> driven_;
  std::vector<char> constrained_, driven_dof_;
  BeamState state_, trial_;
  // f_ext_n_: the loads of t_n as they enter eq. (35) (in the frame with floating_frame).
  Eigen::VectorXd f_ext_n_, f_int_n_, f_ext_, f_int_trial_;
  BandMatrix S_;
  std::vector<Mat3> rate_jacobian_;
  std::vector<Mat7> frame_ta_, frame_tv_, frame_tq_;  // floating frame: chain-rule blocks
  mutable Eigen::VectorXd dq_;  // total increment of the step (rotation vectors)
  Eigen::VectorXd fk_;
  double floor_ = 0.0;  // round-off floor of the last evaluation with matrices
  std::function<void(double, BeamState&)> prescribed_;
  BandMatrix C_;  // Rayleigh damping matrix of the accepted state
  bool damping_ready_ = false;
  Eigen::VectorXd f_d_n_;  // damping force of the accepted state
};

}  // namespace flapwing::beam

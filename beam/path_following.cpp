// Load paths: load control with step cutting and Crisfield's cylindrical arc-length method
// (statics.hpp).
#include <algorithm>
#include <cmath>

#include "beam/statics.hpp"
#include "mesh/error.hpp"

namespace flapwing::beam {

namespace {

// Dot product over the free translational DOFs (the arc-length metric).
double translation_dot(const Structure& st, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double s = 0.0;
  for (int i = 0; i < st.dofs(); ++i)
    if (!st.fixed(i) && i % kNodeDofs < 3) s += a[i] * b[i];
  return s;
}

// Assembles and factorises the tangent at s (constrained rows by identity); f_int, the
// round-off floor. False for a singular tangent.
bool factor(const Structure& st, const BeamState& s, BandMatrix& K, Eigen::VectorXd& f_int,
            double& floor) {
  K.set_zero();
  st.internal(s, &f_int, &K);
  floor = roundoff_floor(K, s);
  for (int i = 0; i < st.dofs(); ++i)
    if (st.fixed(i)) K.constrain(i);
  return K.factorize();
}

bool finite(const Eigen::VectorXd& v) {
  return v.allFinite();
}

// Newton at the fixed load f; false when it fails (max iterations, a non-finite or diverging
// residual, a singular tangent).
bool newton(const Structure& st, BeamState& s, const Eigen::VectorXd& f, const NewtonOptions& opt,
            BandMatrix& K, int& iterations) {
  Eigen::VectorXd f_int(st.dofs());
  double first = 0.0;
  for (int it = 0; it <= opt.max_iterations; ++it) {
    double floor = 0.0;
    const bool regular = factor(st, s, K, f_int, floor);
    Eigen::VectorXd r = f - f_int;
    zero_fixed(st, r);
    const double scale = std::max({free_norm(st, f), free_norm(st, f_int), 1e-30});
    const double res = free_norm(st, r);
    if (!std::isfinite(res)) return false;
    if (res <= std::max(opt.tolerance * scale, floor)) return true;
    if (it == 0) first = res / scale;
    if (it == opt.max_iterations || !regular) return false;
    if (it > 3 && res / scale > 1e6 * std::max(first, 1.0)) return false;  // diverging
    K.solve(r);
    if (!finite(r)) return false;
    s.increment(r);
    iterations = it + 1;
  }
  return false;
}
}  // namespace

PathResult solve_load_path(const Structure& st, BeamState& s, const Eigen::VectorXd& f_ext,
                           const LoadPathOptions& opt, const PathCallback& on_step) {
  FLAPWING_ASSERT(f_ext.size() == st.dofs() && opt.increment > 0.0);
  PathResult result;
  BandMatrix K = st.make_band();
  double lambda = 0.0, dl = opt.increment;
  int cuts = 0;
  // Equal steps of `increment` unless cut: count them to land exactly on lambda = 1.
  while (lambda < 1.0 - 1e-12) {
    const double step = std::min(dl, 1.0 - lambda);
    const double target = (1.0 - lambda - step < 1e-12) ? 1.0 : lambda + step;
    const BeamState saved = s;
    if (opt.prescribe) opt.prescribe(target, s);
    int iterations = 0;
    if (!newton(st, s, target * f_ext, opt.newton, K, iterations)) {
      s = saved;
      dl = 0.5 * step;
      ++cuts;
      if (dl < opt.min_increment) {
        result.message = "load step from " + std::to_string(lambda) + " failed with increment " +
                         std::to_string(step) + " (smallest allowed " +
                         std::to_string(opt.min_increment) + ")";
        return result;
      }
      continue;
    }
    lambda = target;
    const PathPoint p{lambda, iterations, cuts};
    result.points.push_back(p);
    if (on_step) on_step(p, s);
    // Below the largest increment (after a cut) the next one adapts to the iteration count
    // (Crisfield's sqrt(I_d / I) rule, within [1/2, 2]) and grows back to `increment`.
    if (step < opt.increment * (1.0 - 1e-12))
      dl = std::min(opt.increment, step * std::clamp(std::sqrt(double(opt.target_iterations) /
                                                               std::max(iterations, 1)),
                                                     0.5, 2.0));
    cuts = 0;
  }
  result.completed = true;
  return result;
}

namespace {
// One arc-length step of length dl from the converged (s, lambda); prev: the previous step's
// increment (empty at the first step). On success s, lambda, the increment dq and the
// iteration count are updated; on failure the caller restores s and lambda.
bool arc_step(const Structure& st, BeamState& s, double& lambda, const Eigen::VectorXd& f,
              double dl, const Eigen::VectorXd& prev, const NewtonOptions& opt, BandMatrix& K,
              Eigen::VectorXd& dq, int& iterations) {
  const int n = st.dofs();
  Eigen::VectorXd f_int(n), fr = f;
  zero_fixed(st, fr);
  double floor = 0.0;
  if (!factor(st, s, K, f_int, floor)) return false;
  Eigen::VectorXd dqt = fr;
  K.solve(dqt);
  const double ut = std::sqrt(translation_dot(st, dqt, dqt));
  if (!(ut > 0.0) || !std::isfinite(ut)) return false;
  // Predictor along the tangent, oriented like the previous increment (Crisfield 1991, 9.3.3).
  const double sign = (prev.size() == n && translation_dot(st, dqt, prev) < 0.0) ? -1.0 : 1.0;
  const double dlam0 = sign * dl / ut;
  dq = dlam0 * dqt;
  s.increment(dq);
  lambda += dlam0;
  for (int it = 1; it <= opt.max_iterations + 1; ++it) {
    const bool regular = factor(st, s, K, f_int, floor);
    Eigen::VectorXd r = lambda * f - f_int;
    zero_fixed(st, r);
    const double scale = std::max({free_norm(st, lambda * f), free_norm(st, f_int), 1e-30});
    const double res = free_norm(st, r);
    if (!std::isfinite(res)) return false;
    if (res <= std::max(opt.tolerance * scale, floor)) {
      iterations = it - 1;
      return true;
    }
    if (it > opt.max_iterations || !regular) return false;
    Eigen::VectorXd dqr = r;
    K.solve(dqr);
    dqt = fr;
    K.solve(dqt);
    // |dq + dqr + mu dqt|^2 = dl^2 on the translations: a1 mu^2 + a2 mu + a3 = 0.
    const Eigen::VectorXd base = dq + dqr;
    const double a1 = translation_dot(st, dqt, dqt), a2 = 2.0 * translation_dot(st, dqt, base),
                 a3 = translation_dot(st, base, base) - dl * dl;
    const double disc = a2 * a2 - 4.0 * a1 * a3;
    if (!(disc >= 0.0) || !(a1 > 0.0)) return false;  // complex roots: cut the step
    const double q = -0.5 * (a2 + std::copysign(std::sqrt(disc), a2));
    double mu[2] = {q / a1, q != 0.0 ? a3 / q : q / a1};
    // The root whose increment makes the smallest angle with the current one.
    double best = mu[0], best_cos = -1e300;
    for (double m : mu) {
      const double c = translation_dot(st, base + m * dqt, dq);
      if (c > best_cos) {
        best_cos = c;
        best = m;
      }
    }
    const Eigen::VectorXd d = dqr + best * dqt;
    if (!finite(d)) return false;
    s.increment(d);
    dq += d;
    lambda += best;
  }
  return false;
}
}  // namespace

PathResult solve_arc_length(const Structure& st, BeamState& s, const Eigen::VectorXd& f_ext,
                            const ArcLengthOptions& opt, const PathCallback& on_step) {
  FLAPWING_ASSERT(f_ext.size() == st.dofs() && opt.arc_length > 0.0);
  const double dl_min = opt.min_arc_length > 0.0 ? opt.min_arc_length : 1e-6 * opt.arc_length;
  const double dl_max = opt.max_arc_length > 0.0 ? opt.max_arc_length : 10.0 * opt.arc_length;
  PathResult result;
  BandMatrix K = st.make_band();
  double lambda = 0.0, dl = opt.arc_length;
  Eigen::VectorXd prev, dq;
  int cuts = 0;
  while (static_cast<int>(result.points.size()) < opt.max_steps) {
    const BeamState saved = s;
    const double lambda0 = lambda;
    int iterations = 0;
    if (!arc_step(st, s, lambda, f_ext, dl, prev, opt.newton, K, dq, iterations)) {
      s = saved;
      lambda = lambda0;
      dl *= 0.5;
      ++cuts;
      if (dl < dl_min) {
        result.message = "arc-length step " + std::to_string(result.points.size() + 1) +
                         " failed down to the arc length " + std::to_string(dl_min);
        return result;
      }
      continue;
    }
    const PathPoint p{lambda, iterations, cuts};
    result.points.push_back(p);
    if (on_step) on_step(p, s);
    cuts = 0;
    prev = dq;
    dl = std::min(
        dl_max, dl * std::clamp(std::sqrt(double(opt.target_iterations) / std::max(iterations, 1)),
                                0.5, 2.0));
    if (std::abs(lambda) > opt.max_load_factor) break;
    if (opt.stop_dof >= 0) {
      const int node = opt.stop_dof / kNodeDofs, d = opt.stop_dof % kNodeDofs;
      const double u = d < 3   ? s.x[node][d] - st.initial_position(node)[d]
                       : d < 6 ? log_so3(s.R[node])[d - 3]
                               : s.alpha[node];
      if (std::abs(u) > opt.stop_displacement) break;
    }
  }
  result.completed = true;
  return result;
}

}  // namespace flapwing::beam

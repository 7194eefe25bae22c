#include "beam/statics.hpp"

#include <cmath>

#include "mesh/error.hpp"

namespace flapwing::beam {

double roundoff_floor(const BandMatrix& K, const BeamState& s) {
  double kmax = 0.0, xmax = 1e-300;
  for (int i = 0; i < K.size(); ++i) kmax = std::max(kmax, std::abs(K(i, i)));
  for (const Vec3& x : s.x) xmax = std::max(xmax, x.cwiseAbs().maxCoeff());
  return 8.0 * 2.2e-16 * kmax * xmax;
}

namespace {
// Tangent with constrained rows/columns replaced by identity, factorised; returns the
// round-off floor of the residual.
double factor_tangent(const Structure& st, const BeamState& s, BandMatrix& K,
                      Eigen::VectorXd& f_int) {
  K.set_zero();
  st.internal(s, &f_int, &K);
  const double floor = roundoff_floor(K, s);
  for (int i = 0; i < st.dofs(); ++i)
    if (st.fixed(i)) K.constrain(i);
  if (!K.factorize()) throw RunError("beam statics: singular tangent stiffness");
  return floor;
}
}  // namespace

StaticResult solve_static(const Structure& st, BeamState& s, const Eigen::VectorXd& f_ext,
                          int steps, const NewtonOptions& opt) {
  FLAPWING_ASSERT(steps > 0 && f_ext.size() == st.dofs());
  StaticResult result;
  BandMatrix K = st.make_band();
  Eigen::VectorXd f_int(st.dofs());
  for (int k = 1; k <= steps; ++k) {
    StaticStep step;
    step.lambda = double(k) / steps;
    const Eigen::VectorXd f = step.lambda * f_ext;
    bool ok = false;
    for (int it = 0; it <= opt.max_iterations; ++it) {
      const double floor = factor_tangent(st, s, K, f_int);
      Eigen::VectorXd r = f - f_int;
      zero_fixed(st, r);
      const double scale = std::max({free_norm(st, f), free_norm(st, f_int), 1e-30});
      const double res = free_norm(st, r) / scale;
      step.residuals.push_back(res);
      if (free_norm(st, r) <= std::max(opt.tolerance * scale, floor)) {
        ok = true;
        break;
      }
      K.solve(r);
      s.increment(r);
      step.iterations = it + 1;
    }
    result.steps.push_back(step);
    if (!ok) {
      result.converged = false;
      return result;
    }
  }
  return result;
}

StaticResult solve_displacement_control(
    const Structure& st, BeamState& s, const Eigen::VectorXd& f_ext, int dof, double target,
    int steps, const NewtonOptions& opt,
    const std::function<void(const PathPoint&, const BeamState&)>& on_step) {
  FLAPWING_ASSERT(steps > 0 && !st.fixed(dof));
  StaticResult result;
  BandMatrix K = st.make_band();
  Eigen::VectorXd f_int(st.dofs()), qref = f_ext;
  zero_fixed(st, qref);
  double lambda = 0.0;
  for (int k = 1; k <= steps; ++k) {
    StaticStep step;
    double remaining = target / steps;  // displacement still to apply in this step
    bool ok = false;
    for (int it = 0; it <= opt.max_iterations; ++it) {
      const double floor = factor_tangent(st, s, K, f_int);
      Eigen::VectorXd r = lambda * f_ext - f_int;
      zero_fixed(st, r);
      const double scale = std::max({free_norm(st, lambda * f_ext), free_norm(st, f_int), 1e-30});
      const double res = free_norm(st, r) / scale;
      step.residuals.push_back(res);
      if (it > 0 && free_norm(st, r) <= std::max(opt.tolerance * scale, floor) &&
          std::abs(remaining) < 1e-14 * std::abs(target)) {
        ok = true;
        break;
      }
      // Bordered solve: d = dr + dlambda dq, with d[dof] = remaining.
      Eigen::VectorXd dq = qref;
      K.solve(dq);
      K.solve(r);
      const double dlambda = (remaining - r[dof]) / dq[dof];
      const Eigen::VectorXd d = r + dlambda * dq;
      lambda += dlambda;
      remaining -= d[dof];
      s.increment(d);
      step.iterations = it + 1;
    }
    step.lambda = lambda;
    result.steps.push_back(step);
    if (!ok) {
      result.converged = false;
      return result;
    }
    if (on_step) on_step(PathPoint{lambda, step.iterations, 0}, s);
  }
  return result;
}

}  // namespace flapwing::beam

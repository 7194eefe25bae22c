#pragma once
// Static equilibrium f_int(q) = lambda f_ext by load stepping with full Newton-Raphson on the
// consistent tangent of eq. (20), load control with step cutting and adaptive increments,
// displacement control (Batoz & Dhatt 1979) and Crisfield's (1981) cylindrical arc-length
// method for paths with limit points and snap-backs.
#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "beam/structure.hpp"

namespace flapwing::beam {

struct NewtonOptions {
  int max_iterations = 40;
  double tolerance = 1e-10;  // on |residual| / max(|lambda f_ext|, |f_int|, 1e-30)
};

struct StaticStep {
  double lambda = 0.0;
  int iterations = 0;
  std::vector<double> residuals;  // relative residual before each correction
};

struct StaticResult {
  bool converged = true;
  std::vector<StaticStep> steps;
};

// Newton stops when |r| <= max(tolerance * scale, floor): floor is the round-off level of the
// residual, 8 eps max|K_ii| max|x| (positions are stored absolutely, so the stiffest DOF
// |r| over the free (unconstrained) DOFs of st, and r with its constrained DOFs set to zero.
inline double free_norm(const Structure& st, const Eigen::VectorXd& r) {
  double s = 0.0;
  for (int i = 0; i < st.dofs(); ++i)
    if (!st.fixed(i)) s += r[i] * r[i];
  return std::sqrt(s);
}
inline void zero_fixed(const Structure& st, Eigen::VectorXd& r) {
  for (int i = 0; i < st.dofs(); ++i)
    if (st.fixed(i)) r[i] = 0.0;
}

// turns their round-off into force noise).
double roundoff_floor(const BandMatrix& K, const BeamState& s);

// Applies lambda = k / steps, k = 1..steps, of the dead nodal load f_ext (7 per node). Fixed
// DOFs keep the value they have in s.
StaticResult solve_static(const Structure& st, BeamState& s, const Eigen::VectorXd& f_ext,
                          int steps, const NewtonOptions& opt = {});

// Displacement control: the increment of DOF `dof` is prescribed in `steps` equal parts of
// `target`, the load factor lambda on f_ext is the extra unknown (bordered Newton solve).
struct PathPoint;
StaticResult solve_displacement_control(
    const Structure& st, BeamState& s, const Eigen::VectorXd& f_ext, int dof, double target,
    int steps, const NewtonOptions& opt = {},
    const std::function<void(const PathPoint&, const BeamState&)>& on_step = {});

// A converged point of a load path: the load factor, Newton iterations and the number of
// times the step was cut before it converged.
struct PathPoint {
  double lambda = 0.0;
  int iterations = 0;
  int cuts = 0;
};
// Called after each converged step with the state at that point.
using PathCallback = std::function<void(const PathPoint&, const BeamState&)>;

struct LoadPathOptions {
  double increment = 0.1;       // first and largest load-factor increment
  double min_increment = 1e-6;  // smallest increment before the run is given up
  int target_iterations = 8;    // after a cut, increments change by sqrt(target / iterations)
  NewtonOptions newton;
  // Sets DOFs held by the load pattern (prescribed displacements) at load factor lambda; it
  // is called before each Newton solve (may be empty).
  std::function<void(double lambda, BeamState& s)> prescribe;
};

struct PathResult {
  bool completed = false;  // reached the end (lambda = 1, or the arc-length stop criteria)
  std::string message;     // why it stopped early
  std::vector<PathPoint> points;
};

// Load control from lambda = 0 to 1 on f_ext with step cutting: a step whose Newton solve
// fails (no convergence in max_iterations, divergence or a singular tangent) is restored and
// retried with half the increment; after a cut the increment grows again (Crisfield 1991,
// Non-linear Finite Element Analysis of Solids and Structures, vol. 1, sec. 9.5.1, the
// sqrt(I_d / I) rule) up to `increment`. Without cuts the steps are equal, as solve_static.
PathResult solve_load_path(const Structure& st, BeamState& s, const Eigen::VectorXd& f_ext,
                           const LoadPathOptions& opt, const PathCallback& on_step = {});

struct ArcLengthOptions {
  double arc_length = 1.0;      // first (and, times max_growth, largest) arc length
  double min_arc_length = 0.0;  // default arc_length * 1e-6
  double max_arc_length = 0.0;  // default 10 * arc_length
  int target_iterations = 5;    // Delta l_new = Delta l sqrt(target / iterations), in [1/2, 2]
  int max_steps = 100;
  double max_load_factor = 1e300;  // stop when |lambda| exceeds it
  // Stop when |displacement| of DOF stop_dof exceeds stop_displacement (stop_dof < 0: unused).
  int stop_dof = -1;
  double stop_displacement = 1e300;
  NewtonOptions newton;
};

// Crisfield's (1981) cylindrical arc-length method (Crisfield, "A fast incremental/iterative
// solution procedure that handles snap-through", Computers & Structures 13, 55-62; Crisfield
// 1991, sec. 9.3): each step satisfies |Delta u| = Delta l on the translational DOFs of the
// step increment, the load factor an unknown; the predictor follows the tangent with the sign
// of the previous increment, the corrector takes the root of the quadratic constraint closest
// to the previous increment. Failed steps (no convergence, complex roots, singular tangent)
// are cut in half and retried; the arc length adapts to the iteration count.
PathResult solve_arc_length(const Structure& st, BeamState& s, const Eigen::VectorXd& f_ext,
                            const ArcLengthOptions& opt, const PathCallback& on_step = {});

}  // namespace flapwing::beam

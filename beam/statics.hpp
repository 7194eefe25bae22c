#pragma once
// Static equilibrium f_int(q) = lambda f_ext by load stepping with full Newton-Raphson on the
// consistent tangent of eq. (20), and displacement control (Batoz & Dhatt 1979) for paths with
// load limit points.
#include <Eigen/Dense>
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
// turns their round-off into force noise).
double roundoff_floor(const BandMatrix& K, const BeamState& s);

// Applies lambda = k / steps, k = 1..steps, of the dead nodal load f_ext (7 per node). Fixed
// DOFs keep the value they have in s.
StaticResult solve_static(const Structure& st, BeamState& s, const Eigen::VectorXd& f_ext,
                          int steps, const NewtonOptions& opt = {});

// Displacement control: the increment of DOF `dof` is prescribed in `steps` equal parts of
// `target`, the load factor lambda on f_ext is the extra unknown (bordered Newton solve).
StaticResult solve_displacement_control(const Structure& st, BeamState& s,
                                        const Eigen::VectorXd& f_ext, int dof, double target,
                                        int steps, const NewtonOptions& opt = {});

}  // namespace flapwing::beam

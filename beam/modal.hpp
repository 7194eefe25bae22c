#pragma once
// Natural modes about the undeformed or a deformed equilibrium state (generalised symmetric
// eigenproblem K phi = omega^2 M phi on the free DOFs, Eigen's GeneralizedSelfAdjointEigenSolver)
// and linearised buckling (K_0 + lambda K_sigma) phi = 0, K_sigma the initial-stress matrix of
// the linear response to the reference load (prebuckling deflections are not included).
#include <Eigen/Dense>
#include <vector>

#include "beam/structure.hpp"

namespace flapwing::beam {

struct Modes {
  // Ascending. An unstable state (above a critical load) has eigenvalues omega^2 < 0: their
  // frequency is given as -sqrt(-omega^2) / (2 pi) (an imaginary frequency, the growth rate).
  std::vector<double> frequency_hz;
  std::vector<double> eigenvalues;  // omega^2, 1/s^2
  Eigen::MatrixXd shapes;           // one column per mode, all DOFs (zero on fixed ones)
  int unstable() const;             // number of modes with omega^2 < 0
};

// A mode or buckling shape scaled for display: translations so that the largest nodal
// translation is `length`, rotations (and warping) separately so that the largest nodal
// rotation is `angle` (rad) and the largest warping amplitude `angle / length`; zero kinds
// stay zero. Translations and rotations differ in units, so a single factor shows a torsion
// mode as near-zero translations scaled to huge rotations.
Eigen::VectorXd scale_shape(const Eigen::VectorXd& phi, double length, double angle);

// `count` lowest modes about state s (the symmetric part of the tangent is used).
Modes natural_modes(const Structure& st, const BeamState& s, int count);

struct Buckling {
  std::vector<double> load_factors;  // ascending positive critical multipliers of f_ref
  Eigen::MatrixXd shapes;
};

// Critical multipliers of the dead load f_ref. The element forces of the response to
// probe * f_ref (small, hence linear) give the initial-stress matrix K_sigma per unit factor.
Buckling linear_buckling(const Structure& st, const Eigen::VectorXd& f_ref, int count,
                         double probe = 1e-4);

}  // namespace flapwing::beam

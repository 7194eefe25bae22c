#pragma once
// Shared helpers for the solver unit tests: reproducible random states and comparisons.
#include <cmath>
#include <random>

#include "solver/gas_model.hpp"

namespace flapwing::solver::test {

// A random physically valid primitive state around the free stream: speed up to `max_speed`
// (in units of U_inf), temperature in [0.7, 1.4], pressure within +-30 % of p_inf.
inline Vec5 random_state(std::mt19937& rng, const GasModel& gas, double max_speed = 2.0) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Vec3 u(d(rng), d(rng), d(rng));
  u *= max_speed / std::sqrt(3.0);
  const double T = 1.05 + 0.35 * d(rng);
  const double p = gas.free_stream_pressure() * (1.0 + 0.3 * d(rng));
  return primitive(p, u, T);
}

inline Vec3 random_vector(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  return scale * Vec3(d(rng), d(rng), d(rng));
}

// max_i |a_i - b_i| / max(|b|_inf, floor)
template <class A, class B>
double rel_err(const A& a, const B& b, double floor = 1e-300) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), floor);
}

// Gas models exercised by the tests: low Mach (preconditioning matters) and transonic.
inline GasModel gas_at(double mach) {
  GasModel g;
  g.mach = mach;
  g.reynolds = 3.0e4;
  return g;
}

}  // namespace flapwing::solver::test

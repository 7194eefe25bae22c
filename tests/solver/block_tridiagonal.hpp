#pragma once
// Block Thomas algorithm for the 1D implicit verification tests:
//   lower[i] x[i-1] + diag[i] x[i] + upper[i] x[i+1] = rhs[i]   (lower[0], upper[n-1] unused).
#include <Eigen/Dense>
#include <vector>

#include "solver/types.hpp"

namespace flapwing::solver::test {

inline std::vector<Vec5> block_tridiagonal_solve(const std::vector<Mat5>& lower,
                                                 std::vector<Mat5> diag,
                                                 const std::vector<Mat5>& upper,
                                                 std::vector<Vec5> rhs) {
  const int n = static_cast<int>(diag.size());
  for (int i = 1; i < n; ++i) {
    const Mat5 m = lower[i] * diag[i - 1].partialPivLu().inverse();
    diag[i] -= m * upper[i - 1];
    rhs[i] -= m * rhs[i - 1];
  }
  std::vector<Vec5> x(n);
  x[n - 1] = diag[n - 1].partialPivLu().solve(rhs[n - 1]);
  for (int i = n - 2; i >= 0; --i)
    x[i] = diag[i].partialPivLu().solve(rhs[i] - upper[i] * x[i + 1]);
  return x;
}

}  // namespace flapwing::solver::test

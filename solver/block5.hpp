#pragma once
// Fixed-size 5x5 kernels of the block-tridiagonal (Thomas) solve of the AF-ADI factors, on raw
// column-major arrays (the layout of Mat5, so Eigen::Map<Mat5> views them): a(i, j) = a[i + 5 j].
// Unrolled by the compiler (constant trip counts), no temporaries, no pivoting in the common
// path. The block Thomas algorithm itself (Pulliam & Chaussee 1981; any text on block
// tridiagonal systems) is in solver/af_adi.cpp.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "solver/types.hpp"

namespace flapwing::solver::block5 {

// c += a b (5x5 times 5xm, m = 5 or 1; all column-major with leading dimension 5).
template <int M>
inline void mul_add(double* __restrict c, const double* __restrict a, const double* __restrict b) {
  for (int j = 0; j < M; ++j)
    for (int k = 0; k < 5; ++k) {
      const double bkj = b[k + 5 * j];
      for (int i = 0; i < 5; ++i) c[i + 5 * j] += a[i + 5 * k] * bkj;
    }
}

// c -= a b (5x5 times 5xm).
template <int M>
inline void mul_sub(double* __restrict c, const double* __restrict a, const double* __restrict b) {
  for (int j = 0; j < M; ++j)
    for (int k = 0; k < 5; ++k) {
      const double bkj = b[k + 5 * j];
      for (int i = 0; i < 5; ++i) c[i + 5 * j] -= a[i + 5 * k] * bkj;
    }
}

// Solves d x = b in place for b = [u r] (u: 5x5, may be null; r: 5x1), d overwritten by its
// unpivoted LU factors (unit lower triangle, reciprocal pivots on the diagonal). Returns false,
// with u and r untouched, when a pivot is not above 1e-12 max|d| (then d is spoilt and the
// caller solves with partial pivoting from a copy).
inline bool lu_solve_in_place(double* __restrict d, double* __restrict u, double* __restrict r) {
  double scale = 0.0;
  for (int e = 0; e < 25; ++e) scale = std::max(scale, std::abs(d[e]));
  const double tiny = 1e-12 * scale;
  for (int k = 0; k < 5; ++k) {
    if (!(std::abs(d[k + 5 * k]) > tiny)) return false;
    const double inv = 1.0 / d[k + 5 * k];
    d[k + 5 * k] = inv;
    for (int i = k + 1; i < 5; ++i) d[i + 5 * k] *= inv;
    for (int j = k + 1; j < 5; ++j) {
      const double dkj = d[k + 5 * j];
      for (int i = k + 1; i < 5; ++i) d[i + 5 * j] -= d[i + 5 * k] * dkj;
    }
  }
  // Forward (unit L) and backward (U) substitution, column by column of b.
  auto substitute = [d](double* __restrict b) {
    for (int k = 0; k < 4; ++k)
      for (int i = k + 1; i < 5; ++i) b[i] -= d[i + 5 * k] * b[k];
    for (int i = 4; i >= 0; --i) {
      double s = b[i];
      for (int k = i + 1; k < 5; ++k) s -= d[i + 5 * k] * b[k];
      b[i] = s * d[i + 5 * i];
    }
  };
  if (u)
    for (int j = 0; j < 5; ++j) substitute(u + 5 * j);
  substitute(r);
  return true;
}

// The same with partial pivoting (Eigen), for blocks whose unpivoted pivots are too small.
inline void pivoted_solve(const double* d, double* u, double* r) {
  const Eigen::PartialPivLU<Mat5> lu(Eigen::Map<const Mat5>{d});
  if (u) {
    Eigen::Map<Mat5> um(u);
    um = lu.solve(Mat5(um));
  }
  Eigen::Map<Vec5> rm(r);
  rm = lu.solve(Vec5(rm));
}

}  // namespace flapwing::solver::block5

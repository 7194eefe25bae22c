#pragma once
// Fixed-size 5x5 kernels of the block-tridiagonal (Thomas) solve of the AF-ADI factors, on
// fixed-size row-major arrays: unrolled and vectorised by the compiler (constant trip counts,
// six-wide rows), no temporaries, no pivoting in the common path. The block Thomas algorithm itself
// (Pulliam & Chaussee 1981; any text on block tridiagonal systems) is in solver/af_adi.cpp.
// The kernels are templates on the scalar type T: double, or float for the single-precision
// factorisation of the implicit operator (solver/af_adi.cpp; the right-hand side, the residual,
// stays double, so the converged solution does not depend on it).
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "solver/types.hpp"

namespace flapwing::solver::block5 {

// A pivot is too small below pivot_tolerance<T> max|D| (then partial pivoting is used).
template <class T>
inline constexpr T pivot_tolerance = T(1e-12);
// float: about 100 ulp of max|D| (a pivot smaller than that has lost all its digits).
template <>
inline constexpr float pivot_tolerance<float> = 1e-5f;

// One block row of the forward sweep, row-major and augmented: row i holds
// [D(i, 0..4) | r(i) | U(i, 0..4) | pad], so that [D | r] (columns 0..5) takes the Schur
// update from the previous row's eliminated [U' | r'] in one 6-wide product and the right-hand
// sides [r | U] (columns 5..10) are eliminated together. Six-wide rows are whole SIMD packets.
template <class T>
struct alignas(16) AugmentedRowT {
  T a[5][12];
};
using AugmentedRow = AugmentedRowT<double>;

// The eliminated previous block row [U' | r'] = D^-1 [U | r], row-major 5x6.
template <class T>
struct alignas(16) EliminatedT {
  T e[5][6];
};
using Eliminated = EliminatedT<double>;

// [D | r] += L [U' | r'] (L = jl row-major 5x5): the Schur update of the block Thomas
// algorithm (the lower block is -L).
template <class T>
inline void schur_update(AugmentedRowT<T>& row, const T* __restrict jl,
                         const EliminatedT<T>& prev) {
  for (int i = 0; i < 5; ++i) {
    T* __restrict ai = row.a[i];
    for (int k = 0; k < 5; ++k) {
      const T l = jl[5 * i + k];
      const T* __restrict ek = prev.e[k];
      for (int j = 0; j < 6; ++j) ai[j] += l * ek[j];
    }
  }
}

// Gaussian elimination without pivoting of D X = [r | U]: D is factored first (D = L U_D,
// unit lower L, on a local copy), then L^-1 and U_D^-1 are applied to the six right-hand sides
// [r | U] (back substitution); the result is written to out as [U' | r']. Every entry sees the
// same operations in the same order as elimination on the whole augmented row, without the
// updates of the already eliminated columns. Returns false, leaving out untouched, when a pivot
// is not above pivot_tolerance<T> max|D| (the caller then solves the row with partial pivoting).
template <class T>
inline bool eliminate_row(const AugmentedRowT<T>& row, EliminatedT<T>& out) {
  T d[5][5];
  T col_max[5] = {0, 0, 0, 0, 0};  // five independent chains (max is exact)
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      d[i][j] = row.a[i][j];
      col_max[j] = std::max(col_max[j], std::abs(d[i][j]));
    }
  const T tiny =
      pivot_tolerance<T> * std::max({col_max[0], col_max[1], col_max[2], col_max[3], col_max[4]});
  T inv[5], l[5][5];
  for (int k = 0; k < 5; ++k) {
    if (!(std::abs(d[k][k]) > tiny)) return false;
    inv[k] = T(1) / d[k][k];
    for (int i = k + 1; i < 5; ++i) {
      l[i][k] = d[i][k] * inv[k];
      for (int j = k + 1; j < 5; ++j) d[i][j] -= l[i][k] * d[k][j];
    }
  }
  T x[5][6];  // [r | U], then L^-1 [r | U], then the solution
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 6; ++j) x[i][j] = row.a[i][5 + j];
  for (int k = 0; k < 4; ++k)
    for (int i = k + 1; i < 5; ++i)
      for (int j = 0; j < 6; ++j) x[i][j] -= l[i][k] * x[k][j];
  for (int i = 4; i >= 0; --i) {
    for (int k = i + 1; k < 5; ++k) {
      const T u = d[i][k];
      for (int j = 0; j < 6; ++j) x[i][j] -= u * x[k][j];
    }
    for (int j = 0; j < 6; ++j) x[i][j] *= inv[i];
  }
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) out.e[i][j] = x[i][1 + j];
    out.e[i][5] = x[i][0];
  }
  return true;
}

// The same with partial pivoting (Eigen), for blocks whose unpivoted pivots are too small.
template <class T>
inline void pivoted_eliminate_row(const AugmentedRowT<T>& row, EliminatedT<T>& out) {
  Eigen::Matrix<T, 5, 5> d;
  Eigen::Matrix<T, 5, 6> b;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      d(i, j) = row.a[i][j];
      b(i, j) = row.a[i][6 + j];
    }
    b(i, 5) = row.a[i][5];
  }
  const Eigen::Matrix<T, 5, 6> x = Eigen::PartialPivLU<Eigen::Matrix<T, 5, 5>>(d).solve(b);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 6; ++j) out.e[i][j] = x(i, j);
}

// x -= E.U' x_next and returns: the back substitution x_t = r'_t - U'_t x_{t+1}, in place on
// the r' column of E.
template <class T>
inline void back_substitute(EliminatedT<T>& cur, const EliminatedT<T>& next) {
  for (int i = 0; i < 5; ++i) {
    T s = cur.e[i][5];
    for (int k = 0; k < 5; ++k) s -= cur.e[i][k] * next.e[k][5];
    cur.e[i][5] = s;
  }
}

}  // namespace flapwing::solver::block5

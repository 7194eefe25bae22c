#pragma once
// The kernels of solver/block5.hpp for lanes_of<T> independent block-tridiagonal systems at
// once (neighbouring grid lines of one direction, same length), each entry stored as one
// 16-byte SIMD packet of lanes (2 doubles or 4 floats): every operation of the single-system
// kernels becomes one whole packet over the lanes (the compiler vectorises the innermost lane
// loops) instead of partial packets along six-wide rows with shuffles and spills. Each lane
// sees exactly the operations of the single-system kernels in the same order, so the results
// are bitwise those of block5::schur_update / eliminate_row / back_substitute of the same T
// (tested in tests/solver/test_block5_lanes.cpp); a lane whose pivots are too small is solved
// by block5::pivoted_eliminate_row on its own.
#include "solver/block5.hpp"

namespace flapwing::solver::block5 {

template <class T>
inline constexpr int lanes_of = int(16 / sizeof(T));
inline constexpr int kLanes = lanes_of<double>;

// [D | r | U] of one block row per lane (columns 0..4, 5, 6..10).
template <class T>
struct alignas(16) LaneRowT {
  T a[5][11][lanes_of<T>];
};
// The lower block J_L (row-major 5x5) per lane; the Schur update adds J_L [U' | r'].
template <class T>
struct alignas(16) LaneBlockT {
  T a[5][5][lanes_of<T>];
};
// The eliminated block row [U' | r'] per lane.
template <class T>
struct alignas(16) LaneEliminatedT {
  T e[5][6][lanes_of<T>];
};
using LaneRow = LaneRowT<double>;
using LaneBlock = LaneBlockT<double>;
using LaneEliminated = LaneEliminatedT<double>;

// [D | r] += L [U' | r'] per lane (schur_update).
template <class T>
inline void schur_update(LaneRowT<T>& row, const LaneBlockT<T>& jl, const LaneEliminatedT<T>& prev) {
  constexpr int L = lanes_of<T>;
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 6; ++j)
        for (int w = 0; w < L; ++w) row.a[i][j][w] += jl.a[i][k][w] * prev.e[k][j][w];
}

// eliminate_row per lane; ok[w] = false where a pivot of lane w is not above
// pivot_tolerance<T> max|D| (then out's lane w is not meaningful).
template <class T>
inline void eliminate_row(const LaneRowT<T>& row, LaneEliminatedT<T>& out,
                          bool (&ok)[lanes_of<T>]) {
  constexpr int L = lanes_of<T>;
  T d[5][5][L];
  T col_max[5][L] = {};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int w = 0; w < L; ++w) {
        d[i][j][w] = row.a[i][j][w];
        col_max[j][w] = std::max(col_max[j][w], std::abs(d[i][j][w]));
      }
  T tiny[L];
  for (int w = 0; w < L; ++w) {
    tiny[w] = pivot_tolerance<T> *
              std::max({col_max[0][w], col_max[1][w], col_max[2][w], col_max[3][w], col_max[4][w]});
    ok[w] = true;
  }
  T inv[5][L], l[5][5][L];
  for (int k = 0; k < 5; ++k) {
    for (int w = 0; w < L; ++w) {
      ok[w] = ok[w] && std::abs(d[k][k][w]) > tiny[w];
      inv[k][w] = T(1) / d[k][k][w];
    }
    for (int i = k + 1; i < 5; ++i) {
      for (int w = 0; w < L; ++w) l[i][k][w] = d[i][k][w] * inv[k][w];
      for (int j = k + 1; j < 5; ++j)
        for (int w = 0; w < L; ++w) d[i][j][w] -= l[i][k][w] * d[k][j][w];
    }
  }
  T x[5][6][L];  // [r | U], then L^-1 [r | U], then the solution
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 6; ++j)
      for (int w = 0; w < L; ++w) x[i][j][w] = row.a[i][5 + j][w];
  for (int k = 0; k < 4; ++k)
    for (int i = k + 1; i < 5; ++i)
      for (int j = 0; j < 6; ++j)
        for (int w = 0; w < L; ++w) x[i][j][w] -= l[i][k][w] * x[k][j][w];
  for (int i = 4; i >= 0; --i) {
    for (int k = i + 1; k < 5; ++k)
      for (int j = 0; j < 6; ++j)
        for (int w = 0; w < L; ++w) x[i][j][w] -= d[i][k][w] * x[k][j][w];
    for (int j = 0; j < 6; ++j)
      for (int w = 0; w < L; ++w) x[i][j][w] *= inv[i][w];
  }
  for (int i = 0; i < 5; ++i)
    for (int w = 0; w < L; ++w) {
      for (int j = 0; j < 5; ++j) out.e[i][j][w] = x[i][1 + j][w];
      out.e[i][5][w] = x[i][0][w];
    }
}

// eliminate_row for all lanes, lanes with too small pivots by pivoted_eliminate_row.
template <class T>
inline void eliminate_row_or_pivot(const LaneRowT<T>& row, LaneEliminatedT<T>& out) {
  constexpr int L = lanes_of<T>;
  bool ok[L];
  eliminate_row(row, out, ok);
  for (int w = 0; w < L; ++w) {
    if (ok[w]) continue;
    AugmentedRowT<T> one;
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 11; ++j) one.a[i][j] = row.a[i][j][w];
      one.a[i][11] = T(0);
    }
    EliminatedT<T> e;
    pivoted_eliminate_row(one, e);
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 6; ++j) out.e[i][j][w] = e.e[i][j];
  }
}

// back_substitute per lane: x_t = r'_t - U'_t x_{t+1} in the r' column.
template <class T>
inline void back_substitute(LaneEliminatedT<T>& cur, const LaneEliminatedT<T>& next) {
  constexpr int L = lanes_of<T>;
  for (int i = 0; i < 5; ++i)
    for (int w = 0; w < L; ++w) {
      T s = cur.e[i][5][w];
      for (int k = 0; k < 5; ++k) s -= cur.e[i][k][w] * next.e[k][5][w];
      cur.e[i][5][w] = s;
    }
}

}  // namespace flapwing::solver::block5

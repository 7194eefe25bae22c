#pragma once
// The kernels of solver/block5.hpp for lanes_of<T> independent block-tridiagonal systems at
// once (neighbouring grid lines of one direction, same length), each entry stored as one
// 16-byte SIMD packet of lanes (2 doubles or 4 floats): every operation of the single-system
// kernels becomes one operation on a whole packet over the lanes (GCC/Clang vector types)
// instead of partial packets along six-wide rows with shuffles and spills. Each lane
// sees exactly the operations of the single-system kernels in the same order, so the results
// are bitwise those of block5::schur_update / eliminate_row / back_substitute of the same T
// (tested in tests/solver/test_block5_lanes.cpp); a lane whose pivots are too small is solved
// by block5::pivoted_eliminate_row on its own.
#include <cstring>

#include "solver/block5.hpp"
#include "solver/lanes.hpp"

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

// One entry of all lanes is a packet (solver/lanes.hpp: packet_t<T>, 16 bytes), loaded from and
// stored to the lane arrays; the kernels below are written on these packets so that each
// operation is one SIMD instruction whatever the compiler's loop vectoriser does.
using kernels::packet_t;
using kernels::pload;
using kernels::pstore;
// |x| and std::max per lane (the pivot tests only compare magnitudes).
template <class P>
inline P pabs(P x) {
  return kernels::lane_abs(x);
}
template <class P>
inline P pmax(P a, P b) {
  return kernels::lane_max(a, b);
}

// [D | r] += L [U' | r'] per lane (schur_update).
template <class T>
inline void schur_update(LaneRowT<T>& row, const LaneBlockT<T>& jl,
                         const LaneEliminatedT<T>& prev) {
  using P = packet_t<T>;
  P e[5][6];
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 6; ++j) e[k][j] = pload(prev.e[k][j]);
  for (int i = 0; i < 5; ++i) {
    P a[6];
    for (int j = 0; j < 6; ++j) a[j] = pload(row.a[i][j]);
    for (int k = 0; k < 5; ++k) {
      const P l = pload(jl.a[i][k]);
      for (int j = 0; j < 6; ++j) a[j] += l * e[k][j];
    }
    for (int j = 0; j < 6; ++j) pstore(row.a[i][j], a[j]);
  }
}

// eliminate_row per lane; ok[w] = false where a pivot of lane w is not above
// pivot_tolerance<T> max|D| (then out's lane w is not meaningful).
template <class T>
inline void eliminate_row(const LaneRowT<T>& row, LaneEliminatedT<T>& out,
                          bool (&ok)[lanes_of<T>]) {
  using P = packet_t<T>;
  P d[5][5];
  P col_max[5] = {};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      d[i][j] = pload(row.a[i][j]);
      col_max[j] = pmax(col_max[j], pabs(d[i][j]));
    }
  const P tiny = pivot_tolerance<T> *
                 pmax(pmax(pmax(pmax(col_max[0], col_max[1]), col_max[2]), col_max[3]), col_max[4]);
  auto okm = pabs(d[0][0]) > tiny;
  P inv[5], l[5][5];
  for (int k = 0; k < 5; ++k) {
    if (k > 0) okm &= pabs(d[k][k]) > tiny;
    inv[k] = T(1) / d[k][k];
    for (int i = k + 1; i < 5; ++i) {
      l[i][k] = d[i][k] * inv[k];
      for (int j = k + 1; j < 5; ++j) d[i][j] -= l[i][k] * d[k][j];
    }
  }
  for (int w = 0; w < lanes_of<T>; ++w) ok[w] = okm[w] != 0;
  P x[5][6];  // [r | U], then L^-1 [r | U], then the solution
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 6; ++j) x[i][j] = pload(row.a[i][5 + j]);
  for (int k = 0; k < 4; ++k)
    for (int i = k + 1; i < 5; ++i)
      for (int j = 0; j < 6; ++j) x[i][j] -= l[i][k] * x[k][j];
  for (int i = 4; i >= 0; --i) {
    for (int k = i + 1; k < 5; ++k)
      for (int j = 0; j < 6; ++j) x[i][j] -= d[i][k] * x[k][j];
    for (int j = 0; j < 6; ++j) x[i][j] *= inv[i];
  }
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) pstore(out.e[i][j], x[i][1 + j]);
    pstore(out.e[i][5], x[i][0]);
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
  using P = packet_t<T>;
  P xn[5];
  for (int k = 0; k < 5; ++k) xn[k] = pload(next.e[k][5]);
  for (int i = 0; i < 5; ++i) {
    P s = pload(cur.e[i][5]);
    for (int k = 0; k < 5; ++k) s -= pload(cur.e[i][k]) * xn[k];
    pstore(cur.e[i][5], s);
  }
}

}  // namespace flapwing::solver::block5

// The lane kernels of the block Thomas solve (solver/block5_lanes.hpp) give bitwise the results
// of the single-system kernels (solver/block5.hpp) of the same scalar type in every lane
// (2 double lanes, 4 float lanes), including a lane whose pivots are too small (partial
// pivoting) next to one that is not; the float kernels agree with the double ones to float
// round-off.
#include <catch2/catch.hpp>
#include <limits>
#include <random>
#include <type_traits>

#include "solver/block5_lanes.hpp"

using namespace flapwing::solver::block5;

namespace {

AugmentedRow random_row(std::mt19937& rng, bool singular_pivot) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  AugmentedRow r;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 12; ++j) r.a[i][j] = u(rng);
    r.a[i][i] += 4.0;
  }
  if (singular_pivot) r.a[0][0] = 0.0;  // needs a row exchange
  r.a[0][11] = 0.0;
  return r;
}

// Schur update, elimination (pivoted where needed) and back substitution of one row.
template <class T>
EliminatedT<T> single_row(AugmentedRowT<T> row, const T* jl, const EliminatedT<T>& prev,
                          const EliminatedT<T>& next, bool& pivoted) {
  schur_update(row, jl, prev);
  EliminatedT<T> e;
  pivoted = !eliminate_row(row, e);
  if (pivoted) pivoted_eliminate_row(row, e);
  back_substitute(e, next);
  return e;
}

template <class T>
void check_lanes() {
  constexpr int L = lanes_of<T>;
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int pivots = 0;
  double max_float_error = 0.0;
  for (int n = 0; n < 200; ++n) {
    AugmentedRowT<T> one[L];
    AugmentedRow one_d[L];
    T jl[L][25];
    double jl_d[L][25];
    EliminatedT<T> prev[L], next[L];
    Eliminated prev_d[L], next_d[L];
    LaneRowT<T> row;
    LaneBlockT<T> lower;
    LaneEliminatedT<T> lprev, lnext;
    for (int w = 0; w < L; ++w) {
      const bool singular = n % 4 == 1 && w == (n / 4) % L;
      one_d[w] = random_row(rng, singular);
      for (int k = 0; k < 25; ++k) jl_d[w][k] = singular && k < 5 ? 0.0 : 0.2 * u(rng);
      for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 6; ++j) {
          prev_d[w].e[i][j] = 0.3 * u(rng);
          next_d[w].e[i][j] = u(rng);
        }
      // The T inputs: the double ones rounded, and the double reference from the rounded ones.
      for (int i = 0; i < 5; ++i) {
        for (int j = 0; j < 12; ++j) one_d[w].a[i][j] = one[w].a[i][j] = T(one_d[w].a[i][j]);
        for (int j = 0; j < 6; ++j) {
          prev_d[w].e[i][j] = prev[w].e[i][j] = T(prev_d[w].e[i][j]);
          next_d[w].e[i][j] = next[w].e[i][j] = T(next_d[w].e[i][j]);
        }
      }
      for (int k = 0; k < 25; ++k) jl_d[w][k] = jl[w][k] = T(jl_d[w][k]);
      for (int i = 0; i < 5; ++i) {
        for (int j = 0; j < 11; ++j) row.a[i][j][w] = one[w].a[i][j];
        for (int j = 0; j < 5; ++j) lower.a[i][j][w] = jl[w][5 * i + j];
        for (int j = 0; j < 6; ++j) {
          lprev.e[i][j][w] = prev[w].e[i][j];
          lnext.e[i][j][w] = next[w].e[i][j];
        }
      }
    }
    LaneEliminatedT<T> out;
    schur_update(row, lower, lprev);
    eliminate_row_or_pivot(row, out);
    back_substitute(out, lnext);
    for (int w = 0; w < L; ++w) {
      bool pivoted = false, pivoted_d = false;
      const EliminatedT<T> e = single_row(one[w], jl[w], prev[w], next[w], pivoted);
      const Eliminated ed = single_row(one_d[w], jl_d[w], prev_d[w], next_d[w], pivoted_d);
      CHECK(pivoted == pivoted_d);
      if (n % 4 == 1) pivots += pivoted;
      for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 6; ++j) {
          CHECK(out.e[i][j][w] == e.e[i][j]);
          max_float_error = std::max(max_float_error, std::abs(double(e.e[i][j]) - ed.e[i][j]) /
                                                          (1.0 + std::abs(ed.e[i][j])));
        }
    }
  }
  CHECK(pivots == 50);  // the rows with a zero pivot took the pivoted path
  // Against double: round-off of T (|entries| <= 5; rows with a zero pivot are the worst
  // conditioned, 1.1e-5 for float).
  INFO("max error against double " << max_float_error);
  CHECK(max_float_error <= 256 * std::numeric_limits<T>::epsilon());
  if (std::is_same_v<T, float>) CHECK(max_float_error > 0.0);
}

}  // namespace

TEST_CASE("block5 lanes: Schur update, elimination and back substitution per lane (double)",
          "[solver][kernels]") {
  check_lanes<double>();
}

TEST_CASE("block5 lanes: the same in float, 4 lanes, against float and double",
          "[solver][kernels]") {
  check_lanes<float>();
}

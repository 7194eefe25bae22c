#pragma once
// Anderson acceleration of the pseudo-time iteration (layer 4). The AF-ADI iteration is a
// fixed-point map G(q) = q + f(q), f the AF-ADI update dq; Anderson (1965) mixing, in the
// "type II" form of Walker & Ni (SIAM J. Numer. Anal. 49(4), 2011, eq. 1.1 with beta = 1),
// replaces the update f_k by
//   q_{k+1} = q_k + f_k - sum_i gamma_i (dX_i + dF_i),
//   gamma = argmin || f_k - sum_i gamma_i dF_i ||_W,
// over the last m differences dX_i = q_{i+1} - q_i (the steps applied) and dF_i = f_{i+1} - f_i.
// On a linear iteration this is GMRES (Walker & Ni, section 4): it removes the few slowly
// decaying modes of the AF-ADI iteration (the pressure-velocity coupling at the benchmark
// plate's leading edge) for a few dot products per iteration. The converged
// solution is that of the plain iteration (f = 0 there).
//
// The norm W: cells count alike (as in the residual norm, an RMS over cells); p over the dynamic
// pressure rho U^2 = 1, velocities over U = 1, T over (gamma - 1) M^2 (the temperature change
// of a dynamic pressure at constant entropy), so that every equation takes part at low Mach.
// Dot products are summed per piece in piece order (mesh::Comm::sum_by_piece): the same result
// on any rank count. The history is m slots of two single-precision vectors, G_i = dX_i + dF_i
// and dF_i (40 m bytes per cell): it only chooses gamma and the correction's direction. After a
// mixed step the oldest slot (no longer needed) keeps s = step - f_k in G and f_k in dF, and the
// next iteration turns them in place into the newest column: G = s + f_{k+1} = dX + dF,
// dF = f_{k+1} - f_k. The Gram matrix <dF_i, dF_j> is kept per piece, updated by the newest
// column only; <dF_i, f_k> is formed in the same pass (one pass over each column per iteration).
#include <algorithm>
#include <array>
#include <vector>

#include "mesh/comm.hpp"
#include "solver/block_data.hpp"

namespace flapwing::solver {

using Store = float;  // history precision (solver/anderson.hpp header)
class AndersonMixer {
 public:
  // depth m = 0: off (the plain AF-ADI update). weights: of p, u, v, w, T in the norm.
  void configure(int depth, const std::array<double, 5>& weights);
  int depth() const { return depth_; }
  // Forgets the history (a new state or a new fixed-point map).
  void reset();
  // Replaces the AF-ADI updates blocks[l].dq (interior cells, pieces ids[l]) by the mixed update.
  // residual: the global residual norm of the state q_k (the same on every rank). Collective.
  // Returns the number of history columns used (0: the update is unchanged).
  int mix(std::vector<BlockFlow>& blocks, const std::vector<int>& ids, double residual,
          const mesh::Comm& comm);
  // The mixed step was rejected (a non-physical state): dq becomes the plain update f_k (rounded
  // to single precision) and the history restarts from it.
  void fall_back(std::vector<BlockFlow>& blocks);

 private:
  int take_spare();  // a free slot, or the oldest column's (dropped)
  void complete_column(const std::vector<BlockFlow>& blocks);
  // dq := f_k - sum_a gamma_a G_a (plain if gamma is empty); the spare slot keeps s and f_k.
  void step_and_stash(std::vector<BlockFlow>& blocks, const std::vector<double>& gamma);
  std::vector<double> least_squares(std::size_t pieces, const std::vector<int>& ids,
                                    const mesh::Comm& comm) const;

  int depth_ = 0;
  std::array<double, 5> w2_{1, 1, 1, 1, 1};  // squared weights of p, u, v, w, T
  std::vector<std::vector<Store>> g_, df_;   // history slots: G = dX + dF and dF
  std::vector<int> age_;                     // slots in use as columns, oldest first
  int spare_ = -1;                           // slot holding s and f_{k-1} (have_prev_)
  std::size_t size_ = 0;                     // values per vector (5 per local cell)
  std::vector<std::vector<double>> gram_;    // per local piece: <dF_a, dF_b> over slots (m x m)
  std::vector<std::vector<double>> rhs_;     // per local piece: <dF_a, f_k> over slots
  bool have_prev_ = false;
  // Safeguard against stagnation (the mixed steps can circle in directions that leave the
  // residual unchanged, e.g. the Re 100 cavity of slab depth 0.1 at 4.8 decades): when the
  // residual has not fallen below its lowest value for stall_limit() iterations, the history is
  // dropped and the next depth + 1 updates are plain (their differences rebuild it).
  int stall_limit() const { return std::max(20, 4 * depth_); }
  double best_ = 0.0;
  int stalled_ = 0, plain_left_ = 0;
};

}  // namespace flapwing::solver

#pragma once
// Layer 4 of the flow solver: pseudo-time iterations over all local pieces with the halo
// exchange between them and global (ordered, reproducible) residual norms. One iteration:
//   ghosts (boundary states, halo) -> gradients (+ halo) -> residual -> norms -> AF-ADI -> update.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "mesh/comm.hpp"
#include "mesh/halo.hpp"
#include "mesh/metrics.hpp"
#include "mesh/partition.hpp"
#include "solver/af_adi.hpp"
#include "solver/anderson.hpp"
#include "solver/block_data.hpp"
#include "solver/boundary.hpp"
#include "solver/flow_config.hpp"

namespace flapwing::mesh {
class MovingGrid;
}

namespace flapwing::solver {

// Global residual norms: RMS over all cells of R_e / V for the five equations.
struct ResidualNorms {
  std::array<double, 5> rms{0, 0, 0, 0, 0};
  // Weights of total(): 1 (ResidualNorm::Plain), or the free-stream flux scales' inverses
  // (ResidualNorm::Scaled: 1, 1, 1, 1, 1/H).
  std::array<double, 5> weight{1, 1, 1, 1, 1};
  double total() const;  // sqrt of the sum of the squares of weight * rms
};

struct PseudoReport {
  int iterations = 0;
  ResidualNorms first, last;
  double drop_decades() const;  // log10(first.total() / last.total())
};

class FlowSolver {
 public:
  FlowSolver(const mesh::Partition& part, const mesh::HaloExchange& halo, const mesh::Comm& comm,
             const FlowConfig& cfg);

  const FlowConfig& config() const { return cfg_; }
  FlowConfig& config() { return cfg_; }
  // The grid of the local pieces (mesh/moving_grid.hpp), read at its current (new) time level:
  // metrics and grid motion. It must outlive the solver's use of it; set once, it follows every
  // stage of a moving grid.
  void set_geometry(const mesh::MovingGrid& grid);
  // The same from bare arrays (tests: hand-made metrics or an altered grid motion); the vectors
  // must outlive the solver's use of them. motion may be null (grid at rest).
  void set_geometry(const std::vector<mesh::BlockMetrics>* metrics,
                    const std::vector<GridMotion>* motion);
  const std::vector<mesh::BlockMetrics>& metrics() const { return *metrics_; }
  void set_uniform_state(const Vec5& q);
  std::vector<BlockFlow>& blocks() { return blocks_; }
  const std::vector<BlockFlow>& blocks() const { return blocks_; }

  // Physical time: stores V W of the current solution (with the current geometry) as level n
  // (and the previous level n as n-1), then the next residuals contain the BDF term.
  void start_time_step();
  TimeLevels time_levels() const { return levels_; }
  void set_time_levels(TimeLevels l) { levels_ = l; }

  // Fills the boundary ghost states and exchanges the halos of the current state (collective),
  // for outputs that read ghosts; the solution is not changed.
  void refresh_ghosts() { fill_ghosts(); }
  // Residual of the current state (ghosts filled, halos exchanged), without updating.
  ResidualNorms residual();
  // One pseudo-time iteration; returns the norms of the residual it started from.
  ResidualNorms iterate();
  // Iterates until the residual dropped by `drop` decades, or is at most `target` (the norm
  // of ResidualNorms::total(); coupling sub-iterations aim at a level set by the first residual
  // of the physical step), or `max_iter` iterations.
  PseudoReport solve(int max_iter, double drop, double target = 0.0);

  // Verification hooks: after the boundary ghosts are filled (e.g. exact Dirichlet ghosts of a
  // manufactured solution) and after the residual is assembled (e.g. minus its source term).
  std::function<void(int slot, const mesh::CellView& q)> ghost_hook;
  std::function<void(int slot, const mesh::CellView& res)> residual_hook;

  // Pseudo-iterations done so far in the run (drives the CFL ramp; part of a checkpoint).
  long iterations_done() const { return iterations_done_; }
  void set_iterations_done(long n) { iterations_done_ = n; }
  double current_cfl() const;

  // Zone names for messages (bad cells are reported in zone indices).
  std::vector<std::string> zone_names;

 private:
  void fill_ghosts();
  void assemble_residual();
  ResidualNorms norms() const;
  void configure_mixer();
  void accelerate(double residual);  // Anderson mixing of dq (FlowConfig::anderson_depth > 0)
  void update();                     // q += dq, then the check of check_state (one pass)
  void check_state() const;          // RunError naming the first non-physical cell
  std::string bad_state_message(std::size_t l, int i, int j, int k) const;
  void raise_if_bad(const std::string& bad) const;  // collective: the first rank's message

  const mesh::Partition& part_;
  const mesh::HaloExchange& halo_;
  mesh::Comm comm_;
  FlowConfig cfg_;
  std::vector<BlockFlow> blocks_;
  std::vector<BoundaryMap> bmaps_;
  std::vector<AfAdi> adi_;
  AndersonMixer mixer_;
  const std::vector<mesh::BlockMetrics>* metrics_ = nullptr;
  const std::vector<GridMotion>* motion_ = nullptr;
  std::vector<GridMotion> at_rest_;
  TimeLevels levels_ = TimeLevels::Steady;
  long iterations_done_ = 0;
};

}  // namespace flapwing::solver

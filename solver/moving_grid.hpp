#pragma once
// Moving and deforming grids for the dual-time solver (ALE): given the node coordinates of the
// local pieces at the new time level, updates the pieces, their metrics (with ghost geometry)
// and the grid motion the residual sees — face grid fluxes from swept volumes (BDF1 on the
// first step, BDF2 after: mesh/deform_gcl.hpp), so that the discrete geometric conservation
// law holds to round-off, and face grid velocities for moving walls.
// Call order per physical step:  flow.start_time_step();  grid.stage(x_new, dt);  solve;
// (stage again with a corrected x_new and solve, as often as needed;)  grid.accept().
#include <vector>

#include "mesh/deform_gcl.hpp"
#include "mesh/halo.hpp"
#include "mesh/metrics.hpp"
#include "mesh/partition.hpp"
#include "solver/block_data.hpp"

namespace flapwing::solver {

class MovingGrid {
 public:
  MovingGrid(mesh::Partition& part, std::vector<mesh::BlockMetrics>& metrics,
             const mesh::HaloExchange& halo);

  // x_new[l]: node coordinates (Block::xyz layout) of local piece l at t^{n+1}; dt = t^{n+1} - t^n.
  // stage() puts the pieces at x_new with the metrics and grid motion of the step n -> n+1; it may
  // be called again for the same step (implicit coupling sub-iterations move the wall) until
  // accept() makes x_new level n+1. advance() = stage() + accept().
  void stage(const std::vector<std::vector<double>>& x_new, double dt);
  void accept();
  void advance(const std::vector<std::vector<double>>& x_new, double dt);
  const std::vector<GridMotion>& motion() const { return motion_; }
  int steps() const { return steps_; }

  // Checkpoints: the accepted levels x^n (the pieces' coordinates), x^{n-1} and x^{n-2} per
  // piece, and the accepted steps. restore() rebuilds the swept volumes of the last step and the
  // metrics from them, exactly as the uninterrupted run had them.
  const std::vector<std::vector<double>>& level_n() const { return x_n_; }
  const std::vector<std::vector<double>>& level_nm1() const { return x_nm1_; }
  const std::vector<std::vector<double>>& level_nm2() const { return x_nm2_; }
  // dt: the time step of the last accepted step (its grid motion is rebuilt for the residual).
  void restore(std::vector<std::vector<double>> x_n, std::vector<std::vector<double>> x_nm1,
               std::vector<std::vector<double>> x_nm2, int steps, double dt);

 private:
  void update_metrics();
  void set_motion(std::size_t l, const std::vector<double>& x_new, const std::vector<double>& x_old,
                  const std::vector<double>& x_older, const mesh::FaceField& dv_new,
                  const mesh::FaceField* dv_old, double dt);

  mesh::Partition& part_;
  std::vector<mesh::BlockMetrics>& metrics_;
  const mesh::HaloExchange& halo_;
  std::vector<std::vector<double>> x_n_, x_nm1_, x_nm2_;  // accepted levels per local piece
  std::vector<mesh::FaceField> dv_n_;      // swept volumes of the last accepted step (n-1 -> n)
  std::vector<mesh::FaceField> dv_stage_;  // swept volumes of the staged step (n -> n+1)
  std::vector<GridMotion> motion_;
  int steps_ = 0;
  bool staged_ = false;
};

}  // namespace flapwing::solver

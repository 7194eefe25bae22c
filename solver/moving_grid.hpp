#pragma once
// Moving and deforming grids for the dual-time solver (ALE): given the node coordinates of the
// local pieces at the new time level, updates the pieces, their metrics (with ghost geometry)
// and the grid motion the residual sees — face grid fluxes from swept volumes (BDF1 on the
// first step, BDF2 after: mesh/deform_gcl.hpp), so that the discrete geometric conservation
// law holds to round-off, and face grid velocities for moving walls.
// Call order per physical step:  flow.start_time_step();  grid.advance(x_new, dt);  solve.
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
  void advance(const std::vector<std::vector<double>>& x_new, double dt);
  const std::vector<GridMotion>& motion() const { return motion_; }
  int steps() const { return steps_; }

  // Everything needed to continue bit for bit: x^{n-1} and the last swept volumes per piece.
  std::vector<std::vector<double>>& previous_coordinates() { return x_old_; }
  std::vector<mesh::FaceField>& previous_swept_volumes() { return dv_old_; }
  void set_steps(int s) { steps_ = s; }

 private:
  mesh::Partition& part_;
  std::vector<mesh::BlockMetrics>& metrics_;
  const mesh::HaloExchange& halo_;
  std::vector<std::vector<double>> x_old_;  // x^{n-1} per local piece
  std::vector<mesh::FaceField> dv_old_;     // swept volumes of the previous step
  std::vector<GridMotion> motion_;
  int steps_ = 0;
};

}  // namespace flapwing::solver

#pragma once
// A flow-solver set-up on an in-memory multiblock grid: partition over the ranks of the test,
// halo exchange, metrics and a FlowSolver.
#include <cmath>
#include <memory>

#include "mesh/comm.hpp"
#include "mesh/halo.hpp"
#include "mesh/metrics.hpp"
#include "mesh/partition.hpp"
#include "solver/flow_solver.hpp"
#include "tests/solver/recorded_config.hpp"

namespace flapwing::test {

struct FlowFixture {
  mesh::Comm comm = mesh::Comm::world();
  mesh::Partition part;
  std::unique_ptr<mesh::HaloExchange> halo;
  std::vector<mesh::BlockMetrics> metrics;
  std::unique_ptr<solver::FlowSolver> flow;

  FlowFixture(const mesh::MultiBlock& zones, const solver::FlowConfig& cfg, int min_pieces = 0) {
    mesh::PartitionOptions opt;
    opt.ranks = comm.size();
    opt.min_pieces = min_pieces;
    opt.min_cells = 2;
    part = mesh::partition(zones, opt, comm.rank());
    halo = std::make_unique<mesh::HaloExchange>(part, comm);
    for (int p : part.local) metrics.push_back(mesh::compute_metrics(part.pieces.blocks[p]));
    mesh::exchange_ghost_geometry(metrics, *halo);
    flow = std::make_unique<solver::FlowSolver>(part, *halo, comm, cfg);
    flow->set_geometry(&metrics, nullptr);
    flow->set_uniform_state(cfg.q_inf);
  }
  const mesh::Block& piece(int slot) const { return part.pieces.blocks[part.local[slot]]; }
};

inline solver::FlowConfig basic_config(double mach, double reynolds, bool viscous) {
  solver::FlowConfig c = recorded_config();
  c.gas.mach = mach;
  c.gas.reynolds = reynolds;
  c.viscous = viscous;
  c.ur_epsilon = 1e-3;  // the verification cases' figures were measured with eps = 1e-3
  c.q_inf = solver::free_stream(c.gas, solver::Vec3(1, 0, 0));
  c.outlet_pressure = c.gas.free_stream_pressure();
  return c;
}

// Smooth interior perturbation of the nodes of a box grid (boundaries of the box stay put).
inline void wiggle(mesh::MultiBlock& mb, const std::array<double, 3>& lo,
                   const std::array<double, 3>& hi, double amp) {
  for (auto& b : mb.blocks)
    for (long n = 0; n < b.num_nodes(); ++n) {
      double* x = &b.xyz[3 * n];
      double s[3];
      for (int d = 0; d < 3; ++d) s[d] = (x[d] - lo[d]) / (hi[d] - lo[d]);
      const double bump = std::sin(M_PI * s[0]) * std::sin(M_PI * s[1]) * std::sin(M_PI * s[2]);
      x[0] += amp * (hi[0] - lo[0]) * bump * std::sin(2 * M_PI * s[1]);
      x[1] += amp * (hi[1] - lo[1]) * bump * std::sin(2 * M_PI * s[2]);
      x[2] += amp * (hi[2] - lo[2]) * bump * std::sin(2 * M_PI * s[0]);
    }
}

}  // namespace flapwing::test

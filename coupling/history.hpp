#pragma once
// The per-step history file (CSV with a header naming the units), written by rank 0 and flushed
// after every row so that a stopped run keeps its history.
#include <fstream>
#include <string>

#include "mesh/comm.hpp"
#include "solver/types.hpp"

namespace flapwing::coupling {

struct HistoryRow {
  long step;
  double time;          // s
  double t_over_T;      // t f (0 without a prescribed motion)
  double lift, thrust;  // C_L (normal to the free stream, in its x-z plane), C_T = -C_F . e_U
  solver::Vec3 force;   // force coefficients F / (1/2 rho U^2 A_ref)
  solver::Vec3 moment;  // moment coefficients M / (1/2 rho U^2 A_ref L)
  double tip_ratio;     // z_tip / z0 (z_tip / length units without plunge)
  double tip_twist;     // elastic tip twist, degrees
  int subiterations;
  int pseudo_iterations;  // of all sub-iterations
  double interface_residual;
  double fluid_drop;                     // decades below the first residual of the step
  bool converged;                        // sub-iterations (and fluid) converged
  double residual_first, residual_last;  // RMS residual norms
  double wall_time;                      // s since the start of the run
};

class History {
 public:
  // restart_step >= 0: continue an existing file (restart from that step), dropping its rows of
  // later steps; < 0: start a new file. Collective (errors on the root stop every rank).
  History(const std::string& path, long restart_step, const mesh::Comm& comm);
  void append(const HistoryRow& row);  // collective

 private:
  void open(const std::string& path, long restart_step);  // root
  void write_row(const HistoryRow& row);                  // root

  mesh::Comm comm_;
  std::string path_;
  std::ofstream out_;
};

}  // namespace flapwing::coupling

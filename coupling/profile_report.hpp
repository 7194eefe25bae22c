#pragma once
// The time-per-phase report of a run (mesh/profile.hpp): a table at the end of the run and,
// with output.profile = true, one line per step.
#include <array>
#include <ostream>

#include "mesh/comm.hpp"
#include "mesh/profile.hpp"

namespace flapwing::coupling {

class ProfileReport {
 public:
  explicit ProfileReport(const mesh::Comm& comm);
  // One line with the seconds of each phase spent since the last call (rank 0's figures).
  void print_step(std::ostream& log);
  // Collective. The table: per phase the slowest rank's seconds, its share of the time loop
  // (loop_seconds, wall clock) and the same as us per cell and pseudo-iteration x ranks; then
  // the peak memory per cell of all ranks together. Only rank 0 prints.
  void print_summary(std::ostream& log, double loop_seconds, long cell_iterations,
                     long cells) const;

 private:
  mesh::Comm comm_;
  std::array<double, mesh::kPhases> last_{};
  double cpu0_ = 0.0;  // process CPU seconds at the start of the time loop
};

// Peak resident memory of this process, bytes, and its CPU time, s (getrusage).
double peak_rss_bytes();
double cpu_seconds();

}  // namespace flapwing::coupling

#pragma once
// Stopping a run early and cleanly: on SIGTERM, SIGINT or SIGHUP (what batch systems and Ctrl-C
// send) the run finishes the step it is in, writes a checkpoint and exits with 128 + the signal;
// a second signal ends the process at once. With run.wall_time the run stops the same way (exit
// code 2) before the next step would pass the limit. The decision is agreed by all ranks at the
// end of every step, so they stop together, at the same step, when any of them got the signal.
#include <chrono>
#include <string>

#include "mesh/comm.hpp"

namespace flapwing::coupling {

class StopControl {
 public:
  // Installs the signal handlers (the previous ones come back in the destructor). wall_time:
  // limit in s since `start` (0: none).
  StopControl(double wall_time, std::chrono::steady_clock::time_point start);
  ~StopControl();
  StopControl(const StopControl&) = delete;
  StopControl& operator=(const StopControl&) = delete;

  // Collective, at the end of a step that took `step_seconds`: true on every rank if any rank
  // got a signal or the next step would end after the wall-time limit.
  bool should_stop(double step_seconds, const mesh::Comm& comm);
  int exit_code() const { return code_; }  // 128 + signal, 2 for the wall time, 0
  const std::string& reason() const { return reason_; }

 private:
  double wall_time_;
  std::chrono::steady_clock::time_point start_;
  double slowest_ = 0.0;  // s, the slowest step so far
  int code_ = 0;
  std::string reason_;
};

}  // namespace flapwing::coupling

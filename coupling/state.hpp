#pragma once
// Where a run stands: the step, the physical time and the flow solver holding the state of the
// local pieces (non-dimensional; see solver/README.md).
#include <array>

#include "solver/flow_solver.hpp"

namespace flapwing::coupling {

class WingCoupling;
class PeriodicMonitor;

struct State {
  long step = 0;
  double time = 0.0;  // physical time, s
  solver::FlowSolver* flow = nullptr;
  WingCoupling* wing = nullptr;  // grid motion, beam and accelerator (checkpointed with the flow)
  PeriodicMonitor* periodic = nullptr;  // period summaries of a prescribed motion (checkpointed)
};

}  // namespace flapwing::coupling

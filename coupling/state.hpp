#pragma once
// The time-level state of a run that outputs and checkpoints carry: step, time and the flow
// primitive variables (p, u, v, w, T) of every local piece, non-dimensional by the free stream
// (rho_inf = 1, |U_inf| = 1, T_inf = 1, p_inf = 1 / (gamma M^2); see solver/README.md).
#include <array>
#include <vector>

#include "coupling/setup.hpp"
#include "mesh/field.hpp"

namespace flapwing::coupling {

inline constexpr int kNumPrimitive = 5;

struct State {
  long step = 0;
  double time = 0.0;
  std::vector<mesh::CellField> q;  // per local piece, kNumPrimitive components, with ghosts
};

// Free-stream primitive state from the flow settings: flow direction from the angle of attack
// (x-z plane) and sideslip (x-y plane).
std::array<double, kNumPrimitive> free_stream(const io::Settings& s);

State initial_state(const CaseSetup& setup);

}  // namespace flapwing::coupling

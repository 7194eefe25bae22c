#pragma once
// Output steps chosen by phase of the prescribed motion (output.phases): the step nearest each
// fraction t/T of the period, in every period of the run or in the last one.
#include <string>
#include <vector>

namespace flapwing::coupling {

struct PhaseOutput {
  double target = 0.0;    // t/T asked for (period + phase)
  long step = 0;          // the step nearest it
  double t_over_T = 0.0;  // t/T of that step
  bool exact() const;     // the step falls on the target (to 1e-6 of a period)
};

// Steps in (first, last] nearest (p + phase) T for every phase and period p (last_only: the
// period ending at the last step, t/T in (t_last/T - 1, t_last/T]), ascending, one per step.
// f: motion frequency (Hz, > 0), dt: time step (s, > 0).
std::vector<PhaseOutput> phase_outputs(const std::vector<double>& phases, bool last_only, double f,
                                       double dt, long first, long last);

// One line for the log: "t/T 0.25: step 10, ..." with the step's own t/T where it differs.
std::string describe(const std::vector<PhaseOutput>& outputs);

}  // namespace flapwing::coupling

#pragma once
// One flapwing run: set up, (restart,) exchange, write outputs and checkpoints, summarise.
#include <ostream>

#include "coupling/setup.hpp"

namespace flapwing::coupling {

// Returns the process exit code. User errors (InputError, RunError) are printed once, by the
// lowest rank that saw them, and give exit code 1 on every rank; nothing hangs.
int run(const RunOptions& opt, const mesh::Comm& comm, std::ostream& log);

}  // namespace flapwing::coupling

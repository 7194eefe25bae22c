#pragma once
// Error conventions (after preCICE): bad *user input* is reported with InputError, whose text
// names the file, node, key or value at fault; broken *programmer invariants* trip
// FLAPWING_ASSERT, which aborts with the file and line.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace flapwing {

// A problem with what the user gave us (case file, grid, setting). Always carries a message a
// user can act on; the program prints it and exits non-zero.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// A failure of the physics at run time (negative density, folded cell, diverged Newton).
class RunError : public std::runtime_error {
 public:
  explicit RunError(const std::string& what) : std::runtime_error(what) {}
};

// Marks an error that every rank has agreed on and throws at the same point (mesh::together):
// it needs no further agreement before the program stops.
struct AgreedError {};
class AgreedInputError : public InputError, public AgreedError {
 public:
  using InputError::InputError;
};
class AgreedRunError : public RunError, public AgreedError {
 public:
  using RunError::RunError;
};

[[noreturn]] inline void assert_fail(const char* expr, const char* file, int line) {
  std::fprintf(stderr, "flapwing: internal error: assertion '%s' failed at %s:%d\n", expr, file,
               line);
  std::abort();
}

}  // namespace flapwing

#define FLAPWING_ASSERT(expr) \
  ((expr) ? static_cast<void>(0) : ::flapwing::assert_fail(#expr, __FILE__, __LINE__))

#include "coupling/stop.hpp"

#include <unistd.h>

#include <csignal>
#include <cstring>
#include <sstream>

namespace flapwing::coupling {

namespace {

volatile std::sig_atomic_t g_signal = 0;  // the first signal received (0: none)
constexpr int kSignals[] = {SIGTERM, SIGINT, SIGHUP};
struct sigaction g_previous[3];

void say(const char* text) {
  const ssize_t n = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)n;
}

const char* signal_name(int sig) {
  return sig == SIGTERM  ? "SIGTERM"
         : sig == SIGINT ? "SIGINT"
         : sig == SIGHUP ? "SIGHUP"
                         : "signal";
}

// Async-signal-safe: only write(2) and _exit(2).
extern "C" void on_signal(int sig) {
  if (g_signal != 0) {
    say("flapwing: second signal: stopping at once, without a checkpoint\n");
    ::_exit(128 + sig);
  }
  g_signal = sig;
  say("flapwing: ");
  say(signal_name(sig));
  say(" received: stopping after this step with a checkpoint (send it again to stop at once)\n");
}

}  // namespace

StopControl::StopControl(double wall_time, std::chrono::steady_clock::time_point start)
    : wall_time_(wall_time), start_(start) {
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // file and MPI calls go on after the handler
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &sa, &g_previous[i]);
}

StopControl::~StopControl() {
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &g_previous[i], nullptr);
}

bool StopControl::should_stop(double step_seconds, const mesh::Comm& comm) {
  slowest_ = std::max(slowest_, step_seconds);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // Rank 0's clock decides the wall time; any rank's signal counts (the lowest signal number
  // if several differ).
  const bool late = comm.is_root() && wall_time_ > 0.0 && elapsed + 1.2 * slowest_ > wall_time_;
  const int sig = int(g_signal);
  const int first = -comm.max(sig > 0 ? -sig : -1000);  // lowest positive signal, or 1000
  const bool wall = comm.any(late);
  if (first != 1000) {
    code_ = 128 + first;
    reason_ = std::string(signal_name(first)) + " received";
    return true;
  }
  if (wall) {
    std::ostringstream o;
    o << "run.wall_time = " << wall_time_ << " s reached (" << elapsed << " s used, the slowest "
      << "step took " << slowest_ << " s)";
    code_ = 2;
    reason_ = o.str();
    return true;
  }
  return false;
}

}  // namespace flapwing::coupling

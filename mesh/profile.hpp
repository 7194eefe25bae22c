#pragma once
// Wall-clock time per phase of a run, the summary CFD users expect at the end of a run (as SU2
// and OpenFOAM print). Phases are exclusive: a phase entered inside another one pauses it, so the
// phases add up to the time spent inside any of them and nothing is counted twice (the halo
// exchange inside the residual evaluation is counted as halo exchange only).
//
// Usage: `ProfileScope scope(Phase::Residual);` for the lifetime of the work. One process-wide
// profile per rank; no communication here (the program reduces the figures through mesh::Comm).
#include <array>
#include <chrono>
#include <string>
#include <vector>

namespace flapwing::mesh {

enum class Phase {
  GridMotion,   // rigid placement of the grid at the new time
  Deformation,  // RBF (or TFI) deformation of the volume grid from the wall displacements
  Metrics,      // swept volumes (GCL), face velocities and metrics of the staged grid
  Ghosts,       // boundary ghost states
  Halo,         // halo exchange between pieces and ranks
  Residual,     // gradients, fluxes and the physical time term
  Norms,        // residual norms (with their global reduction)
  Implicit,     // local time steps and the AF-ADI factors and line solves
  Anderson,     // Anderson acceleration of the pseudo-time update
  Update,       // state update and its check
  Loads,        // wall loads and their integration
  Beam,         // load gather, beam HHT-alpha step, accelerator, broadcast
  Output,       // volume and surface series, beam files, checkpoints, history
  Count
};
constexpr int kPhases = int(Phase::Count);
const char* phase_name(Phase p);

class Profile {
 public:
  using Clock = std::chrono::steady_clock;
  static Profile& instance();

  void enter(Phase p);
  void leave();
  // Seconds per phase since the start (or the last reset), and their sum.
  std::array<double, kPhases> seconds() const;
  double total() const;
  void reset();

 private:
  void charge(Clock::time_point now);
  std::array<double, kPhases> seconds_{};
  std::vector<Phase> stack_;
  Clock::time_point since_{};
};

class ProfileScope {
 public:
  explicit ProfileScope(Phase p) { Profile::instance().enter(p); }
  ~ProfileScope() { Profile::instance().leave(); }
  ProfileScope(const ProfileScope&) = delete;
  ProfileScope& operator=(const ProfileScope&) = delete;
};

}  // namespace flapwing::mesh

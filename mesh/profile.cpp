#include "mesh/profile.hpp"

#include "mesh/error.hpp"

namespace flapwing::mesh {

const char* phase_name(Phase p) {
  static const char* names[kPhases] = {
      "grid motion",   "deformation", "metrics + GCL", "ghosts",
      "halo exchange", "residual",    "norms",         "implicit (AF-ADI)",
      "Anderson",      "update",      "loads",         "beam + coupling",
      "output"};
  return names[int(p)];
}

Profile& Profile::instance() {
  static Profile profile;
  return profile;
}

void Profile::charge(Clock::time_point now) {
  if (!stack_.empty())
    seconds_[int(stack_.back())] += std::chrono::duration<double>(now - since_).count();
  since_ = now;
}

void Profile::enter(Phase p) {
  charge(Clock::now());
  stack_.push_back(p);
}

void Profile::leave() {
  FLAPWING_ASSERT(!stack_.empty());
  charge(Clock::now());
  stack_.pop_back();
}

std::array<double, kPhases> Profile::seconds() const {
  return seconds_;
}

double Profile::total() const {
  double s = 0.0;
  for (double v : seconds_) s += v;
  return s;
}

void Profile::reset() {
  seconds_.fill(0.0);
  since_ = Clock::now();
}

}  // namespace flapwing::mesh

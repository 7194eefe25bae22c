#include "coupling/output_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "mesh/error.hpp"

namespace flapwing::coupling {

bool PhaseOutput::exact() const {
  return std::abs(t_over_T - target) < 1e-6;
}

std::vector<PhaseOutput> phase_outputs(const std::vector<double>& phases, bool last_only, double f,
                                       double dt, long first, long last) {
  FLAPWING_ASSERT(f > 0.0 && dt > 0.0);
  const double steps_per_period = 1.0 / (f * dt);
  const double t0 = double(first) / steps_per_period, t1 = double(last) / steps_per_period;
  const double eps = 0.5 / steps_per_period;  // half a step, in periods
  std::vector<PhaseOutput> out;
  auto add = [&](double target) {
    const long step = std::lround(target * steps_per_period);
    if (step <= first || step > last) return;
    for (const auto& o : out)
      if (o.step == step) return;
    out.push_back({target, step, double(step) / steps_per_period});
  };
  for (const double phase : phases) {
    if (last_only) {
      // The latest p + phase not after the last step (to half a step).
      const double p = std::floor(t1 + eps - phase);
      if (p + phase > t0 - eps) add(p + phase);
      continue;
    }
    for (double p = std::max(0.0, std::floor(t0 - phase)); p + phase <= t1 + eps; p += 1.0)
      add(p + phase);
  }
  std::sort(out.begin(), out.end(),
            [](const PhaseOutput& a, const PhaseOutput& b) { return a.step < b.step; });
  return out;
}

std::string describe(const std::vector<PhaseOutput>& outputs) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(4);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& o = outputs[i];
    s << (i ? ", " : "") << "t/T " << o.target << ": step " << o.step;
    if (!o.exact()) s << " (nearest, t/T " << o.t_over_T << ")";
  }
  return s.str();
}

}  // namespace flapwing::coupling

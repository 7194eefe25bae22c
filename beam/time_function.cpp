#include "beam/time_function.hpp"

#include <algorithm>
#include <cmath>

#include "mesh/error.hpp"

namespace flapwing::beam {

double TimeFunction::operator()(double t) const {
  switch (kind) {
    case Kind::constant:
      return 1.0;
    case Kind::ramp:
      if (t <= start) return 0.0;
      return std::min((t - start) / duration, 1.0);
    case Kind::pulse:
      return (t >= start && t < start + duration) ? 1.0 : 0.0;
    case Kind::sine:
      return t < start ? 0.0 : std::sin(2.0 * M_PI * frequency * (t - start) + phase);
    case Kind::table:
    default: {
      if (t <= times.front()) return values.front();
      if (t >= times.back()) return values.back();
      const size_t k = std::upper_bound(times.begin(), times.end(), t) - times.begin();
      const double w = (t - times[k - 1]) / (times[k] - times[k - 1]);
      return (1.0 - w) * values[k - 1] + w * values[k];
    }
  }
}

void TimeFunction::validate(const std::string& key) const {
  auto fail = [&](const std::string& m) { throw InputError("'" + key + "." + m); };
  if (!std::isfinite(start)) fail("start' must be a finite number");
  if ((kind == Kind::ramp || kind == Kind::pulse) && !(duration > 0.0))
    fail("duration' = " + std::to_string(duration) + " must be positive");
  if (kind == Kind::sine && !(frequency > 0.0))
    fail("frequency' = " + std::to_string(frequency) + " must be positive");
  if (kind == Kind::table) {
    if (times.size() < 2 || times.size() != values.size())
      fail("times' and '" + key + ".values' must be arrays of the same length (at least 2)");
    for (size_t i = 1; i < times.size(); ++i)
      if (!(times[i] > times[i - 1]))
        fail("times' must increase strictly (entry " + std::to_string(i) + ")");
  }
}

}  // namespace flapwing::beam

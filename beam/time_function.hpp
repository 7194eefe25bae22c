#pragma once
// Time functions of loads and prescribed motions (flapwing-beam [[loads]] / [[prescribed]]
// `time_function`): f(t) multiplies the given amplitude.
#include <string>
#include <vector>

namespace flapwing::beam {

struct TimeFunction {
  enum class Kind { constant, ramp, pulse, sine, table };
  Kind kind = Kind::constant;
  double start = 0.0;     // ramp, pulse: start time
  double duration = 0.0;  // ramp: rise time (f = 1 after it); pulse: length of the pulse
  double frequency = 0.0, phase = 0.0;  // sine: f = sin(2 pi frequency (t - start) + phase)
  std::vector<double> times, values;    // table: piecewise linear, constant outside

  // constant: 1; ramp: 0 before start, (t - start) / duration, then 1; pulse: 1 on
  // [start, start + duration), else 0 (rectangular); sine: 0 before start.
  double operator()(double t) const;
  // Checks the parameters; InputError naming `key` (e.g. "loads[0].time_function").
  void validate(const std::string& key) const;
};

}  // namespace flapwing::beam

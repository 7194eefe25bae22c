#include "coupling/periodic.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>

#include "mesh/error.hpp"

namespace flapwing::coupling {

namespace {
constexpr double kPhaseTol = 1e-9;  // t/T is accumulated in floating point
constexpr int kFields = 8;          // per summary in the checkpoint
}  // namespace

double period_change(const PeriodSummary& a, const PeriodSummary& b) {
  const double ct = std::abs(b.mean_thrust - a.mean_thrust) /
                    std::max({std::abs(b.mean_thrust), std::abs(a.mean_thrust), 0.01});
  const double amp = std::abs(b.tip_amplitude() - a.tip_amplitude()) /
                     std::max({b.tip_amplitude(), a.tip_amplitude(), 1e-3});
  return std::max(ct, amp);
}

PeriodSummary PeriodicMonitor::complete() {
  PeriodSummary s = open_;
  s.mean_thrust = sum_thrust_ / double(s.samples);
  s.mean_lift = sum_lift_ / double(s.samples);
  s.change =
      done_.empty() ? std::numeric_limits<double>::infinity() : period_change(done_.back(), s);
  done_.push_back(s);
  open_ = PeriodSummary{};
  sum_thrust_ = sum_lift_ = 0.0;
  return s;
}

std::optional<PeriodSummary> PeriodicMonitor::add(double phase, double thrust, double lift,
                                                  double tip_ratio) {
  const long p = long(std::ceil(phase - kPhaseTol));
  std::optional<PeriodSummary> out;
  if (open_.samples > 0 && p > open_.period) out = complete();  // stepped over the period's end
  if (open_.samples == 0) {
    open_.period = p;
    open_.tip_min = open_.tip_max = tip_ratio;
  }
  ++open_.samples;
  sum_thrust_ += thrust;
  sum_lift_ += lift;
  open_.tip_min = std::min(open_.tip_min, tip_ratio);
  open_.tip_max = std::max(open_.tip_max, tip_ratio);
  if (phase >= double(p) - kPhaseTol && !out) out = complete();  // landed on the period's end
  return out;
}

std::vector<double> PeriodicMonitor::save() const {
  std::vector<double> v = {double(open_.period), double(open_.samples), sum_thrust_, sum_lift_,
                           open_.tip_min,        open_.tip_max,         0.0,         0.0};
  for (const PeriodSummary& s : done_)
    v.insert(v.end(), {double(s.period), double(s.samples), s.mean_thrust, s.mean_lift, s.tip_min,
                       s.tip_max, s.change, 0.0});
  return v;
}

void PeriodicMonitor::restore(const std::vector<double>& v) {
  if (v.size() % kFields != 0 || v.empty())
    throw InputError("checkpoint: 'periods' has " + std::to_string(v.size()) +
                     " values, not a multiple of " + std::to_string(kFields));
  open_ = PeriodSummary{long(v[0]), long(v[1]), 0.0, 0.0, v[4], v[5], 0.0};
  sum_thrust_ = v[2];
  sum_lift_ = v[3];
  done_.clear();
  for (std::size_t o = kFields; o < v.size(); o += kFields)
    done_.push_back({long(v[o]), long(v[o + 1]), v[o + 2], v[o + 3], v[o + 4], v[o + 5], v[o + 6]});
}

void write_periods_csv(const std::string& path, const std::vector<PeriodSummary>& periods,
                       double tolerance) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f)
      throw RunError(path + ": cannot write the period summaries (" + std::strerror(errno) + ")");
    f << "period,steps,mean_CT,mean_CL,tip_amplitude_ratio,tip_peak_to_peak_ratio,tip_min_ratio,"
         "tip_max_ratio,relative_change,periodic\n"
      << std::setprecision(10);
    for (const PeriodSummary& s : periods)
      f << s.period << "," << s.samples << "," << s.mean_thrust << "," << s.mean_lift << ","
        << s.tip_amplitude() << "," << s.tip_peak_to_peak() << "," << s.tip_min << "," << s.tip_max
        << "," << (std::isfinite(s.change) ? s.change : -1.0) << ","
        << (tolerance > 0.0 && s.change <= tolerance ? 1 : 0) << "\n";
    if (!f.flush()) throw RunError(path + ": write failed (" + std::strerror(errno) + ")");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw RunError(path + ": cannot rename " + tmp + " (" + std::strerror(errno) + ")");
}

}  // namespace flapwing::coupling

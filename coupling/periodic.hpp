#pragma once
// Periods of the prescribed motion and the test for a periodic state. After each completed
// period n (t/T from n - 1 to n) its mean C_T, mean C_L and tip amplitude (half the
// peak-to-peak excursion of z_tip / z0) are compared with those of period n - 1; the run can
// stop once they change by less than time.periodic_tolerance (relative). The summaries go to
// <prefix>.periods.csv, one row per completed period.
#include <optional>
#include <string>
#include <vector>

namespace flapwing::coupling {

struct PeriodSummary {
  long period = 0;   // n: t/T in (n - 1, n]
  long samples = 0;  // steps in the period
  double mean_thrust = 0.0, mean_lift = 0.0;
  double tip_min = 0.0, tip_max = 0.0;  // of z_tip / z0
  double change = 0.0;  // relative change against period n - 1 (infinity for the first)
  double tip_amplitude() const { return 0.5 * (tip_max - tip_min); }
  double tip_peak_to_peak() const { return tip_max - tip_min; }
};

class PeriodicMonitor {
 public:
  // The step that ends at t/T = phase, with its C_T, C_L and z_tip / z0. Returns the summary of
  // the period it completes: the step lands on the end of the period (t/T = n), or it is the
  // first step beyond it (steps that do not divide the period).
  std::optional<PeriodSummary> add(double phase, double thrust, double lift, double tip_ratio);
  // Every completed period, oldest first.
  const std::vector<PeriodSummary>& periods() const { return done_; }
  // Checkpoint state (a flat vector of doubles) and its inverse.
  std::vector<double> save() const;
  void restore(const std::vector<double>& v);

 private:
  PeriodSummary complete();
  PeriodSummary open_;  // the period in progress (period 0: none)
  double sum_thrust_ = 0.0, sum_lift_ = 0.0;
  std::vector<PeriodSummary> done_;
};

// Relative change of period b against period a: the larger of |dC_T| / max(|C_T|, 0.01) and
// |d amplitude| / max(amplitude, 1e-3).
double period_change(const PeriodSummary& a, const PeriodSummary& b);

// Writes the summaries as CSV (to a temporary file, then renamed). RunError if it cannot.
void write_periods_csv(const std::string& path, const std::vector<PeriodSummary>& periods,
                       double tolerance);

}  // namespace flapwing::coupling

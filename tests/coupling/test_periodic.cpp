// coupling::PeriodicMonitor: period summaries of a sampled history and the periodic-state test.
#include <catch2/catch.hpp>
#include <cmath>

#include "coupling/periodic.hpp"

using namespace flapwing::coupling;

namespace {
// C_T = a + 0.3 cos(2 pi t/T), tip = b cos(2 pi t/T - 0.5): the mean of C_T over N equally spaced
// samples of a period is a exactly, and the tip's extremes are those of the samples.
struct Signal {
  double a, b;
  double thrust(double ph) const { return a + 0.3 * std::cos(2 * M_PI * ph); }
  double tip(double ph) const { return b * std::cos(2 * M_PI * ph - 0.5); }
};
}  // namespace

TEST_CASE("periods completed by steps that land on their ends", "[periodic]") {
  PeriodicMonitor m;
  const int n = 8;
  const Signal s1{0.10, 1.5}, s2{0.12, 1.6};
  int completed = 0;
  for (int step = 1; step <= 2 * n; ++step) {
    const double ph = double(step) / n;
    const Signal& s = step <= n ? s1 : s2;
    const auto p = m.add(ph, s.thrust(ph), 0.0, s.tip(ph));
    if (step % n != 0) {
      CHECK_FALSE(p);
      continue;
    }
    REQUIRE(p);
    ++completed;
    CHECK(p->period == completed);
    CHECK(p->samples == n);
    CHECK(p->mean_thrust == Approx(s.a).margin(1e-14));
    double lo = 1e9, hi = -1e9;
    for (int q = 1; q <= n; ++q) {
      lo = std::min(lo, s.tip(double(q) / n));
      hi = std::max(hi, s.tip(double(q) / n));
    }
    CHECK(p->tip_peak_to_peak() == Approx(hi - lo));
    CHECK(p->tip_amplitude() == Approx(0.5 * (hi - lo)));
  }
  REQUIRE(m.periods().size() == 2);
  CHECK(std::isinf(m.periods()[0].change));
  // |0.12 - 0.10| / 0.12 = 0.1667 against the amplitude's change 0.1 / 1.6 x (sampled extremes).
  CHECK(m.periods()[1].change == Approx(0.02 / 0.12));
  CHECK(period_change(m.periods()[0], m.periods()[0]) == 0.0);
}

TEST_CASE("steps that do not divide the period: the first step past its end completes it",
          "[periodic]") {
  PeriodicMonitor m;
  const double dt = 1.0 / 7.3;  // t/T per step
  std::vector<long> completed_at;
  for (int step = 1; step <= 22; ++step)
    if (const auto p = m.add(step * dt, 0.2, 0.0, 1.0)) completed_at.push_back(step);
  // Period 1 holds t/T in (0, 1]: steps 1-7 (7 dt = 0.959); step 8 (1.096) completes it.
  REQUIRE(completed_at.size() == 3);
  CHECK(completed_at[0] == 8);
  CHECK(completed_at[1] == 15);  // steps 8-14 are period 2 (14 dt = 1.918)
  CHECK(completed_at[2] == 22);  // steps 15-21 are period 3; step 22 is at t/T = 3.014
  for (const auto& p : m.periods()) CHECK(p.samples == 7);
}

TEST_CASE("the monitor's checkpoint state continues the same periods", "[periodic]") {
  PeriodicMonitor a, b;
  const Signal s{0.15, 1.2};
  const int n = 6;
  for (int step = 1; step <= 9; ++step) a.add(double(step) / n, s.thrust(step / 6.0), 0.1, 0.5);
  b.restore(a.save());
  for (int step = 10; step <= 12; ++step) {
    const double ph = double(step) / n;
    const auto pa = a.add(ph, s.thrust(ph), 0.1, s.tip(ph));
    const auto pb = b.add(ph, s.thrust(ph), 0.1, s.tip(ph));
    REQUIRE(bool(pa) == bool(pb));
    if (pa) {
      CHECK(pb->mean_thrust == pa->mean_thrust);
      CHECK(pb->tip_max == pa->tip_max);
      CHECK(pb->change == pa->change);
    }
  }
  CHECK(b.periods().size() == 2);
  CHECK_THROWS(b.restore({1.0, 2.0, 3.0}));
}

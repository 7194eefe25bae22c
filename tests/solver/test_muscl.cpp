// MUSCL reconstruction and limiters.
#include <catch2/catch.hpp>
#include <random>

#include "solver/muscl.hpp"

using namespace flapwing::solver;

TEST_CASE("MUSCL is exact for linear data", "[solver][muscl]") {
  for (Limiter lim : {Limiter::None, Limiter::Minmod, Limiter::VanAlbada}) {
    for (double kappa : {-1.0, 0.0, 1.0 / 3.0, 1.0}) {
      MusclSettings s{lim, kappa};
      const double a = 3.0, b = -0.7;  // q_j = a + b j, face at j = 1/2
      const auto [l, r] = muscl(a - b, a, a + b, a + 2 * b, s);
      CHECK(l == Approx(a + 0.5 * b).epsilon(1e-15));
      CHECK(r == Approx(a + 0.5 * b).epsilon(1e-15));
    }
  }
  // vector form, component by component
  Vec5 q0, dq;
  q0 << 71.4, 1.0, -0.2, 0.3, 1.0;
  dq << 0.01, 0.1, 0.02, -0.05, 0.003;
  const auto [l, r] = muscl(Vec5(q0 - dq), q0, Vec5(q0 + dq), Vec5(q0 + 2 * dq), MusclSettings{});
  CHECK((l - (q0 + 0.5 * dq)).norm() < 1e-13);
  CHECK((r - (q0 + 0.5 * dq)).norm() < 1e-13);
}

TEST_CASE("unlimited kappa = 1/3 scheme is exact for quadratic cell averages", "[solver][muscl]") {
  // cell averages of x^2 over unit cells centred at j: j^2 + 1/12; the face x = 1/2 has 1/4
  MusclSettings s{Limiter::None, 1.0 / 3.0};
  auto avg = [](double j) { return j * j + 1.0 / 12.0; };
  const auto [l, r] = muscl(avg(-1), avg(0), avg(1), avg(2), s);
  CHECK(l == Approx(0.25).epsilon(1e-14));
  CHECK(r == Approx(0.25).epsilon(1e-14));
  // Fromm (kappa = 0) is not
  const auto [l0, r0] = muscl(avg(-1), avg(0), avg(1), avg(2), MusclSettings{Limiter::None, 0.0});
  CHECK(std::abs(l0 - 0.25) > 1e-3);
  (void)r0;
}

TEST_CASE("limited MUSCL is monotone: no new extrema", "[solver][muscl]") {
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  int limited_cases = 0;
  for (Limiter lim : {Limiter::Minmod, Limiter::VanAlbada}) {
    MusclSettings s{lim, 0.0};
    for (int k = 0; k < 2000; ++k) {
      const double qm = d(rng), q0 = d(rng), q1 = d(rng), q2 = d(rng);
      const auto [l, r] = muscl(qm, q0, q1, q2, s);
      const double lo = std::min(q0, q1), hi = std::max(q0, q1);
      CHECK(l >= lo - 1e-15);
      CHECK(l <= hi + 1e-15);
      CHECK(r >= lo - 1e-15);
      CHECK(r <= hi + 1e-15);
      // local extremum in cell i -> first order
      if ((q0 - qm) * (q1 - q0) <= 0) {
        CHECK(l == q0);
        ++limited_cases;
      }
      if ((q2 - q1) * (q1 - q0) <= 0) CHECK(r == q1);
    }
  }
  CHECK(limited_cases > 100);
  // the unlimited scheme overshoots at an extremum (the test above can fail)
  const auto [l, r] = muscl(0.0, 1.0, 1.1, 1.2, MusclSettings{Limiter::None, 1.0 / 3.0});
  CHECK(l > 1.1);
  (void)r;
}

TEST_CASE("van Albada and minmod slopes", "[solver][muscl]") {
  CHECK(van_albada_slope(1.0, 1.0) == 1.0);
  CHECK(van_albada_slope(1.0, 2.0) == Approx(2.0 * 3.0 / 5.0));
  CHECK(van_albada_slope(-1.0, 2.0) == 0.0);
  CHECK(minmod_slope(1.0, 2.0) == 1.0);
  CHECK(minmod_slope(-3.0, -2.0) == -2.0);
  CHECK(minmod_slope(0.0, 2.0) == 0.0);
  // classical form: e^2 >> a^2, b^2 gives the central average, e^2 -> 0 the TVD form for a b > 0
  CHECK(van_albada_slope(-1e-4, 3e-4, 1.0) == Approx(1e-4).epsilon(1e-6));
  CHECK(van_albada_slope(1.0, 2.0, 1e-30) == Approx(van_albada_slope(1.0, 2.0)).epsilon(1e-14));
  MusclSettings s{Limiter::VanAlbada, 0.0, 1e-6};
  const auto [l, r] = muscl(0.0, 1e-4, 0.5e-4, 0.0, s);  // small extremum: not clipped
  CHECK(l > 1e-4);
  (void)r;
}

TEST_CASE("vector MUSCL is the scalar MUSCL per component, bitwise (van Albada in packets)",
          "[solver][muscl]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Limiter lim : {Limiter::None, Limiter::Minmod, Limiter::VanAlbada})
    for (double eps2 : {0.0, 1e-6})
      for (int n = 0; n < 500; ++n) {
        MusclSettings s{lim, 1.0 / 3.0, eps2};
        Vec5 q[4];
        for (auto& v : q)
          for (int k = 0; k < 5; ++k) v[k] = u(rng);
        if (n % 5 == 0) q[2] = q[1];  // flat: zero slopes
        if (n % 7 == 0) q[0] = q[1];
        const auto [l, r] = muscl(q[0], q[1], q[2], q[3], s);
        for (int k = 0; k < 5; ++k) {
          const auto [lk, rk] = muscl(q[0][k], q[1][k], q[2][k], q[3][k], s);
          CHECK(l[k] == lk);
          CHECK(r[k] == rk);
        }
      }
}

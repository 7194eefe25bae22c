#pragma once
// MUSCL reconstruction (van Leer 1979) of primitive variables at the face i+1/2 from the four
// cell values q_{i-1}, q_i, q_{i+1}, q_{i+2}:
//   qL = q_i     + 1/2 L(d_{i-1/2}, d_{i+1/2}),   d_{j+1/2} = q_{j+1} - q_j
//   qR = q_{i+1} - 1/2 L(d_{i+3/2}, d_{i+1/2})
// with the limited slope L(a, b) (a: the outer difference, b: the difference across the face)
//   VanAlbada (default): a b (a + b) / (a^2 + b^2) if a b > 0 else 0   (van Albada et al. 1982);
//                        with van_albada_eps2 = e^2 > 0 the classical smooth form
//                        (a (b^2 + e^2) + b (a^2 + e^2)) / (a^2 + b^2 + 2 e^2), which does not
//                        clip smooth extrema whose differences are below e (not TVD there;
//                        e^2 ~ (K dx)^3 in the usual choice)
//   Minmod:              sign(a) min(|a|, |b|) if a b > 0 else 0
//   None:                the unlimited kappa scheme 1/2 [(1 - kappa) a + (1 + kappa) b]
//                        (kappa = 1/3: third-order upwind-biased, kappa = 0: Fromm, -1: upwind)
// All three are exact for linear data; VanAlbada and Minmod are TVD (qL and qR lie between
// q_i and q_{i+1}, and the reconstruction creates no new extrema).
#include <algorithm>
#include <cmath>
#include <utility>

#include "solver/types.hpp"

namespace flapwing::solver {

enum class Limiter { None, Minmod, VanAlbada };

struct MusclSettings {
  Limiter limiter = Limiter::VanAlbada;
  double kappa = 1.0 / 3.0;      // only for Limiter::None
  double van_albada_eps2 = 0.0;  // only for Limiter::VanAlbada; 0: strict TVD form
};

inline double minmod_slope(double a, double b) {
  if (a * b <= 0.0) return 0.0;
  return a > 0.0 ? std::min(a, b) : std::max(a, b);
}

inline double van_albada_slope(double a, double b) {
  const double ab = a * b;
  // the select keeps the division unconditional (no 0/0: a^2 + b^2 > 0 whenever a b > 0)
  const double den = ab > 0.0 ? a * a + b * b : 1.0;
  return ab > 0.0 ? ab * (a + b) / den : 0.0;
}

// Classical van Albada average with e^2 > 0 (smooth, also for a b <= 0).
inline double van_albada_slope(double a, double b, double eps2) {
  return (a * (b * b + eps2) + b * (a * a + eps2)) / (a * a + b * b + 2.0 * eps2);
}

// Limited slope L(a, b): a = outer difference, b = difference across the face.
inline double limited_slope(double a, double b, const MusclSettings& s) {
  switch (s.limiter) {
    case Limiter::Minmod:
      return minmod_slope(a, b);
    case Limiter::VanAlbada:
      return s.van_albada_eps2 > 0.0 ? van_albada_slope(a, b, s.van_albada_eps2)
                                     : van_albada_slope(a, b);
    case Limiter::None:
    default:
      return 0.5 * ((1.0 - s.kappa) * a + (1.0 + s.kappa) * b);
  }
}

// Scalar reconstruction: returns (qL, qR) at the face between q0 and q1.
inline std::pair<double, double> muscl(double qm1, double q0, double q1, double q2,
                                       const MusclSettings& s) {
  const double dm = q0 - qm1, dc = q1 - q0, dp = q2 - q1;
  return {q0 + 0.5 * limited_slope(dm, dc, s), q1 - 0.5 * limited_slope(dp, dc, s)};
}

namespace detail {
template <class Slope>
inline std::pair<Vec5, Vec5> muscl5(const Vec5& qm1, const Vec5& q0, const Vec5& q1, const Vec5& q2,
                                    Slope&& slope) {
  std::pair<Vec5, Vec5> lr;
  for (int k = 0; k < 5; ++k) {
    const double dm = q0[k] - qm1[k], dc = q1[k] - q0[k], dp = q2[k] - q1[k];
    lr.first[k] = q0[k] + 0.5 * slope(dm, dc);
    lr.second[k] = q1[k] - 0.5 * slope(dp, dc);
  }
  return lr;
}
// The strict van Albada reconstruction of both sides, van_albada_slope(dm, dc) for the left
// state and van_albada_slope(dp, dc) for the right one in the two lanes of an SSE2 packet (the
// same operations per lane: bitwise muscl5 with van_albada_slope, half the divisions).
inline std::pair<Vec5, Vec5> muscl5_van_albada(const Vec5& qm1, const Vec5& q0, const Vec5& q1,
                                               const Vec5& q2) {
  using v2d = double __attribute__((vector_size(16)));
  std::pair<Vec5, Vec5> lr;
  for (int k = 0; k < 5; ++k) {
    const double dc = q1[k] - q0[k];
    const v2d a = {q0[k] - qm1[k], q2[k] - q1[k]}, b = {dc, dc};
    const v2d ab = a * b;
    const auto pos = ab > 0.0;
    const v2d den = pos ? a * a + b * b : v2d{1.0, 1.0};
    const v2d slope = pos ? ab * (a + b) / den : v2d{0.0, 0.0};
    lr.first[k] = q0[k] + 0.5 * slope[0];
    lr.second[k] = q1[k] - 0.5 * slope[1];
  }
  return lr;
}
}  // namespace detail

// Component-wise reconstruction of primitive states (p,u,v,w,T); the limiter is chosen once.
inline std::pair<Vec5, Vec5> muscl(const Vec5& qm1, const Vec5& q0, const Vec5& q1, const Vec5& q2,
                                   const MusclSettings& s) {
  switch (s.limiter) {
    case Limiter::Minmod:
      return detail::muscl5(qm1, q0, q1, q2, [](double a, double b) { return minmod_slope(a, b); });
    case Limiter::VanAlbada:
      if (s.van_albada_eps2 > 0.0) {
        const double e2 = s.van_albada_eps2;
        return detail::muscl5(qm1, q0, q1, q2,
                              [e2](double a, double b) { return van_albada_slope(a, b, e2); });
      }
      return detail::muscl5_van_albada(qm1, q0, q1, q2);
    case Limiter::None:
    default: {
      const double wm = 0.5 * (1.0 - s.kappa), wc = 0.5 * (1.0 + s.kappa);
      return detail::muscl5(qm1, q0, q1, q2,
                            [wm, wc](double a, double b) { return wm * a + wc * b; });
    }
  }
}

}  // namespace flapwing::solver

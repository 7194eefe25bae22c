#pragma once
// The lane types of the flow solver's kernels and the per-lane operations they need, so that one
// kernel template serves a single value (double or float) and a 16-byte SIMD packet of values
// (GCC/Clang vector extensions: v2d = 2 doubles, v4f = 4 floats), one independent face or grid
// line per lane. Every operation is applied to each lane as it is to a single value, so a kernel
// instantiated on a packet gives in each lane bitwise the result of its single-value
// instantiation (tests/solver/test_residual_kernels.cpp, test_jacobian_kernels.cpp,
// test_block5_lanes.cpp). Used by roe.hpp (kernels::roe_flux), residual_kernels.hpp
// (kernels::viscous_flux), jacobian_kernels.hpp (kernels::face_dissipation) and block5_lanes.hpp.
#include <cmath>
#include <cstring>

namespace flapwing::solver::kernels {

// One 16-byte packet of the scalar type T.
template <class T>
struct Packet;
template <>
struct Packet<double> {
  using type = double __attribute__((vector_size(16)));
};
template <>
struct Packet<float> {
  using type = float __attribute__((vector_size(16)));
};
template <class T>
using packet_t = typename Packet<T>::type;
using v2d = packet_t<double>;
using v4f = packet_t<float>;

// The scalar type of a lane type: V itself for double and float, the element type of a packet.
template <class V>
struct LaneScalar {
  using type = V;
};
template <>
struct LaneScalar<v2d> {
  using type = double;
};
template <>
struct LaneScalar<v4f> {
  using type = float;
};
template <class V>
using lane_scalar_t = typename LaneScalar<V>::type;

// A packet from / to memory (memcpy: any alignment, no aliasing questions).
template <class T>
inline packet_t<T> pload(const T* p) {
  packet_t<T> v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class T>
inline void pstore(T* p, packet_t<T> v) {
  std::memcpy(p, &v, sizeof v);
}

// Every lane set to x.
template <class V>
inline V splat(lane_scalar_t<V> x) {
  if constexpr (sizeof(V) == sizeof(lane_scalar_t<V>)) {
    return x;
  } else {
    V v;
    for (unsigned l = 0; l < sizeof(V) / sizeof(x); ++l) v[l] = x;
    return v;
  }
}

// std::min(a, b) = (b < a ? b : a) and std::max(a, b) = (a < b ? b : a), per lane.
template <class V>
inline V lane_min(V a, V b) {
  return b < a ? b : a;
}
template <class V>
inline V lane_max(V a, V b) {
  return a < b ? b : a;
}

// |x|. double and v2d: the sign bit cleared (std::abs); v4f: by comparison, -x where x < 0 (as
// the single-precision factorisation has always computed it; the two differ only in the sign
// of a zero).
inline double lane_abs(double x) {
  return std::abs(x);
}
inline v2d lane_abs(v2d x) {
  using v2l = long long __attribute__((vector_size(16)));
  return (v2d)((v2l)x & ~(v2l)v2d{-0.0, -0.0});
}
inline v4f lane_abs(v4f x) {
  return x < 0.0f ? -x : x;
}

// Correctly rounded square root per lane (SSE sqrtpd / sqrtps on packets).
inline double lane_sqrt(double x) {
  return std::sqrt(x);
}
template <class V>
inline V lane_sqrt(V x) {
#if defined(__SSE2__)
  if constexpr (sizeof(lane_scalar_t<V>) == sizeof(double))
    return __builtin_ia32_sqrtpd(x);
  else
    return __builtin_ia32_sqrtps(x);
#else
  for (unsigned l = 0; l < sizeof(V) / sizeof(lane_scalar_t<V>); ++l) x[l] = std::sqrt(x[l]);
  return x;
#endif
}

// Harten's entropy fix: |lambda| -> (lambda^2 + delta^2)/(2 delta) for |lambda| < delta
// (Harten, J. Comput. Phys. 49:357-393, 1983).
template <class V>
inline V lane_harten_abs(V lambda, V delta) {
  using S = lane_scalar_t<V>;
  const V a = lane_abs(lambda);
  return a < delta ? S(0.5) * (lambda * lambda + delta * delta) / delta : a;
}

}  // namespace flapwing::solver::kernels

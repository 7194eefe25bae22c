#pragma once
// Forward-mode automatic differentiation by nesting: Fwd<T, N> carries a value and N
// directional derivatives, each of type T (double, or a Fwd itself for higher derivatives).
// Used by the consistent inertia (consistent_inertia.cpp) for the exact linearisation of the
// inertia force; small fixed-size 3-vectors and 3x3 matrices of any such scalar below.
#include <array>
#include <cmath>
#include <type_traits>
#include <utility>

namespace flapwing::beam::ad {

template <class T, int N>
struct Fwd {
  T v;
  std::array<T, N> d;

  Fwd() = default;  // uninitialised (every use assigns all parts); Fwd(0.0) is zero
  // A constant (zero derivatives), from a double or from any scalar T converts from.
  template <class U, class = std::enable_if_t<std::is_convertible_v<U, T>>>
  Fwd(const U& c) : v(T(c)) {  // NOLINT: implicit by design (constants in expressions)
    d.fill(T(0.0));
  }

  Fwd& operator+=(const Fwd& b) {
    v += b.v;
    for (int k = 0; k < N; ++k) d[k] += b.d[k];
    return *this;
  }
  Fwd& operator-=(const Fwd& b) {
    v -= b.v;
    for (int k = 0; k < N; ++k) d[k] -= b.d[k];
    return *this;
  }
  friend Fwd operator+(Fwd a, const Fwd& b) { return a += b; }
  friend Fwd operator-(Fwd a, const Fwd& b) { return a -= b; }
  friend Fwd operator-(Fwd a) {
    a.v = -a.v;
    for (int k = 0; k < N; ++k) a.d[k] = -a.d[k];
    return a;
  }
  friend Fwd operator*(const Fwd& a, const Fwd& b) {
    Fwd r;
    r.v = a.v * b.v;
    for (int k = 0; k < N; ++k) r.d[k] = a.v * b.d[k] + a.d[k] * b.v;
    return r;
  }
  friend Fwd operator*(Fwd a, double s) {
    a.v = a.v * s;
    for (int k = 0; k < N; ++k) a.d[k] = a.d[k] * s;
    return a;
  }
  friend Fwd operator*(double s, const Fwd& a) { return a * s; }
  friend Fwd operator+(Fwd a, double s) {
    a.v = a.v + s;
    return a;
  }
  friend Fwd operator+(double s, Fwd a) { return a + s; }
  friend Fwd operator-(Fwd a, double s) { return a + (-s); }
  friend Fwd operator-(double s, const Fwd& a) { return -a + s; }
  friend Fwd operator/(const Fwd& a, double s) { return a * (1.0 / s); }
  friend Fwd inverse(const Fwd& b) {
    Fwd r;
    r.v = 1.0 / b.v;
    const T m = -(r.v * r.v);
    for (int k = 0; k < N; ++k) r.d[k] = b.d[k] * m;
    return r;
  }
  friend Fwd operator/(const Fwd& a, const Fwd& b) { return a * inverse(b); }
  friend Fwd operator/(double s, const Fwd& b) { return inverse(b) * s; }
};

inline double value(double x) {
  return x;
}
template <class T, int N>
double value(const Fwd<T, N>& x) {
  return value(x.v);
}
inline double inverse(double x) {
  return 1.0 / x;
}

// f(a) with f(a.v) = fv and f'(a.v) = dfv (chain rule).
template <class T, int N>
Fwd<T, N> chain(const Fwd<T, N>& a, const T& fv, const T& dfv) {
  Fwd<T, N> r;
  r.v = fv;
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * dfv;
  return r;
}

using std::atan2;
using std::cos;
using std::sin;
using std::sqrt;

template <class T, int N>
Fwd<T, N> sqrt(const Fwd<T, N>& a) {
  const T s = sqrt(a.v);
  return chain(a, s, 0.5 * inverse(s));
}
template <class T, int N>
Fwd<T, N> sin(const Fwd<T, N>& a) {
  return chain(a, sin(a.v), cos(a.v));
}
template <class T, int N>
Fwd<T, N> cos(const Fwd<T, N>& a) {
  return chain(a, cos(a.v), -sin(a.v));
}
// atan2(y, x), derivative (x dy - y dx) / (x^2 + y^2).
template <class T, int N>
Fwd<T, N> atan2(const Fwd<T, N>& y, const Fwd<T, N>& x) {
  Fwd<T, N> r;
  r.v = atan2(y.v, x.v);
  const T q = inverse(x.v * x.v + y.v * y.v);
  for (int k = 0; k < N; ++k) r.d[k] = (x.v * y.d[k] - y.v * x.d[k]) * q;
  return r;
}

// 3-vectors and 3x3 matrices (row-major) of any scalar.
template <class S>
using V3 = std::array<S, 3>;
template <class S>
using M3 = std::array<V3<S>, 3>;

template <class S>
V3<S> operator+(const V3<S>& a, const V3<S>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <class S>
V3<S> operator-(const V3<S>& a, const V3<S>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class S, class F>
V3<S> scaled(const V3<S>& a, const F& s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
template <class S>
S dot(const V3<S>& a, const V3<S>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class S>
V3<S> cross(const V3<S>& a, const V3<S>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class F, class S>
auto mul(const M3<F>& A, const V3<S>& x) {  // A x
  V3<decltype(A[0][0] * x[0])> r;
  for (int i = 0; i < 3; ++i) r[i] = A[i][0] * x[0] + A[i][1] * x[1] + A[i][2] * x[2];
  return r;
}
template <class S, class F>
auto mul(const M3<S>& A, const M3<F>& B) {  // A B
  M3<decltype(A[0][0] * B[0][0])> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
  return r;
}
template <class S>
M3<S> mul_transposed(const M3<S>& A, const M3<S>& B) {  // A^T B
  M3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = A[0][i] * B[0][j] + A[1][i] * B[1][j] + A[2][i] * B[2][j];
  return r;
}
// Axial vector of the skew-symmetric part of A: (A - A^T)/2 = skew(vee(A)).
template <class S>
V3<S> vee(const M3<S>& A) {
  return {0.5 * (A[2][1] - A[1][2]), 0.5 * (A[0][2] - A[2][0]), 0.5 * (A[1][0] - A[0][1])};
}

}  // namespace flapwing::beam::ad

#pragma once
// Method of manufactured solutions for the steady compressible Navier-Stokes equations in
// flapwing's non-dimensional form (solver/README.md): a smooth analytic primitive state
// Q(x) = (p, u, v, w, T) and its source S(x) = div F(Q) - div F_v(Q, grad Q) (so that Q solves
// div F - div F_v = S exactly), computed exactly by forward-mode automatic differentiation with
// nested dual numbers (second derivatives for the viscous fluxes). Reference for the method:
// Roache, "Code verification by the method of manufactured solutions", J. Fluids Eng. 124 (2002);
// Salari & Knupp, SAND2000-1444. The flux formulas are those of solver/inviscid_flux.hpp and
// solver/viscous_flux.hpp written out independently here (Stokes hypothesis, Fourier heat flux,
// constant viscosity, k = mu c_p / Pr).
#include <cmath>

#include "solver/gas_model.hpp"
#include "solver/types.hpp"

namespace flapwing::test::mms {

// Dual number with three derivative directions over a scalar type T.
template <class T>
struct Dual {
  T v{};
  T d[3]{};
  Dual() = default;
  Dual(double c) : v(c) {}  // NOLINT: constants
  Dual(const T& val, const T& d0, const T& d1, const T& d2) : v(val), d{d0, d1, d2} {}
};
template <class T>
Dual<T> operator+(const Dual<T>& a, const Dual<T>& b) {
  return {a.v + b.v, a.d[0] + b.d[0], a.d[1] + b.d[1], a.d[2] + b.d[2]};
}
template <class T>
Dual<T> operator-(const Dual<T>& a, const Dual<T>& b) {
  return {a.v - b.v, a.d[0] - b.d[0], a.d[1] - b.d[1], a.d[2] - b.d[2]};
}
template <class T>
Dual<T> operator-(const Dual<T>& a) {
  return {-a.v, -a.d[0], -a.d[1], -a.d[2]};
}
template <class T>
Dual<T> operator*(const Dual<T>& a, const Dual<T>& b) {
  return {a.v * b.v, a.d[0] * b.v + a.v * b.d[0], a.d[1] * b.v + a.v * b.d[1],
          a.d[2] * b.v + a.v * b.d[2]};
}
template <class T>
Dual<T> operator/(const Dual<T>& a, const Dual<T>& b) {
  const T inv = T(1.0) / b.v;
  const T q = a.v * inv;
  return {q, (a.d[0] - q * b.d[0]) * inv, (a.d[1] - q * b.d[1]) * inv,
          (a.d[2] - q * b.d[2]) * inv};
}
template <class T>
Dual<T> operator*(double c, const Dual<T>& a) {
  return Dual<T>(c) * a;
}
template <class T>
Dual<T> operator+(double c, const Dual<T>& a) {
  return Dual<T>(c) + a;
}
template <class T>
Dual<T> operator*(const Dual<T>& a, double c) {
  return Dual<T>(c) * a;
}
template <class T>
Dual<T> operator+(const Dual<T>& a, double c) {
  return a + Dual<T>(c);
}
template <class T>
Dual<T> operator-(const Dual<T>& a, double c) {
  return a - Dual<T>(c);
}
template <class T>
Dual<T> sin(const Dual<T>& a) {
  using std::cos, std::sin;
  const T c = cos(a.v);
  return {sin(a.v), c * a.d[0], c * a.d[1], c * a.d[2]};
}
template <class T>
Dual<T> cos(const Dual<T>& a) {
  using std::cos, std::sin;
  const T s = -sin(a.v);
  return {cos(a.v), s * a.d[0], s * a.d[1], s * a.d[2]};
}

using D1 = Dual<double>;
using D2 = Dual<D1>;

// The manufactured state (smooth, all terms and all directions active, O(1) variations in
// velocity and temperature, pressure variation O(rho u^2)).
struct Solution {
  double p_inf = 1.0;
  template <class S>
  void eval(const S& x, const S& y, const S& z, S q[5]) const {
    using std::cos, std::sin;
    q[0] = p_inf + 0.3 * sin(0.6 * x + 0.4 * y + 0.4) * cos(0.8 * y - 0.5 * z);
    q[1] = 1.0 + 0.2 * sin(1.1 * x + 0.3) * cos(0.9 * y + 0.4 * z);
    q[2] = 0.3 * cos(0.7 * x + 0.5 * z) * sin(1.3 * y + 0.2) + 0.1 * sin(z);
    q[3] = 0.2 * sin(0.8 * z + x) * cos(0.6 * y);
    q[4] = 1.0 + 0.1 * cos(0.9 * x + 0.7 * y) * sin(1.2 * z + 0.5);
  }
  solver::Vec5 value(const double* x) const {
    double q[5];
    eval(x[0], x[1], x[2], q);
    return solver::Vec5(q[0], q[1], q[2], q[3], q[4]);
  }
};

// Source S = div F - div F_v at x (viscous: include the viscous fluxes).
inline solver::Vec5 source(const solver::GasModel& gas, const Solution& sol, const double* x,
                           bool viscous) {
  // Seed x in both levels: f.v.v = f, f.v.d[b] = df/dx_b, f.d[a].v = df/dx_a,
  // f.d[a].d[b] = d2f/dx_a dx_b.
  D2 X[3];
  for (int a = 0; a < 3; ++a) {
    X[a].v = D1(x[a]);
    X[a].v.d[a] = 1.0;
    X[a].d[a] = D1(1.0);
  }
  D2 q2[5];
  sol.eval(X[0], X[1], X[2], q2);
  // First-level duals (derivatives along x): values and gradients of the primitives.
  D1 q[5], g[5][3];
  for (int c = 0; c < 5; ++c) {
    q[c] = D1(q2[c].v.v, q2[c].d[0].v, q2[c].d[1].v, q2[c].d[2].v);
    for (int b = 0; b < 3; ++b)
      g[c][b] = D1(q2[c].v.d[b], q2[c].d[0].d[b], q2[c].d[1].d[b], q2[c].d[2].d[b]);
  }
  const double R = gas.gas_constant(), cp = gas.cp();
  const D1 rho = q[0] / (R * q[4]);
  const D1 ke = 0.5 * (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const D1 H = cp * q[4] + ke;
  const double mu = solver::viscosity(gas, 1.0);  // constant law
  const double k = mu * cp / gas.prandtl;
  D1 div_u = g[1][0] + g[2][1] + g[3][2];
  solver::Vec5 out = solver::Vec5::Zero();
  for (int d = 0; d < 3; ++d) {
    const D1& ud = q[1 + d];
    D1 F[5];
    F[0] = rho * ud;
    for (int i = 0; i < 3; ++i) F[1 + i] = rho * q[1 + i] * ud + (i == d ? q[0] : D1(0.0));
    F[4] = rho * H * ud;
    if (viscous) {
      // tau_{i d} = mu (du_i/dx_d + du_d/dx_i) - 2/3 mu div u delta_id
      D1 tau[3];
      for (int i = 0; i < 3; ++i) {
        tau[i] = mu * (g[1 + i][d] + g[1 + d][i]);
        if (i == d) tau[i] = tau[i] - (2.0 / 3.0 * mu) * div_u;
      }
      for (int i = 0; i < 3; ++i) F[1 + i] = F[1 + i] - tau[i];
      F[4] = F[4] - (q[1] * tau[0] + q[2] * tau[1] + q[3] * tau[2]) - k * g[4][d];
    }
    for (int c = 0; c < 5; ++c) out[c] += F[c].d[d];
  }
  return out;
}

}  // namespace flapwing::test::mms

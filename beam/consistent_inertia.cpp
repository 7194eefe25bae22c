#include "beam/consistent_inertia.hpp"

#include "beam/forward_ad.hpp"
#include "mesh/error.hpp"

namespace flapwing::beam {

namespace {
using namespace ad;
using F14 = Fwd<double, 14>;  // derivatives along the configuration increment z (for Kq)
// The chart y = tau v + s about the configuration: 14 derivatives along s, each and the value
// carrying a tau-derivative (direction v); so a quantity X(y) gives X, X_s = J, X_v = J v and
// X_vs = H[v, .] (the Hessian along v, whose contraction with v is the convective term).
template <class Z>
using Kin = Fwd<Fwd<Z, 1>, 14>;

// 4-point Gauss-Legendre on [0, 1]: exact to degree 7.
constexpr double kGaussX[4] = {0.06943184420297371, 0.33000947820757187, 0.66999052179242813,
                               0.93056815579702629};
constexpr double kGaussW[4] = {0.17392742256872693, 0.32607257743127307, 0.32607257743127307,
                               0.17392742256872693};

template <class S>
M3<S> identity_plus(const S& c, const S& a, const S& b, const V3<S>& t) {
  // c I + a skew(t) + b t t^T
  M3<S> R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R[i][j] = b * t[i] * t[j];
  for (int i = 0; i < 3; ++i) R[i][i] = R[i][i] + c;
  R[0][1] = R[0][1] - a * t[2];
  R[1][0] = R[1][0] + a * t[2];
  R[0][2] = R[0][2] + a * t[1];
  R[2][0] = R[2][0] - a * t[1];
  R[1][2] = R[1][2] - a * t[0];
  R[2][1] = R[2][1] + a * t[0];
  return R;
}

// Rodrigues' formula (eq. 3), R = I + a skew(t) + b skew(t)^2 = (1 - b t^2) I + a skew(t)
// + b t t^T, a = sin t / t, b = (1 - cos t) / t^2 = 2 sin^2(t/2) / t^2 (no cancellation). For
// t < 0.1 the series (to t^10, truncation < 1e-22): the closed forms lose ~eps / t^(k+1) in
// their k-th derivatives, which the nested derivatives (up to 3) would see.
template <class S>
M3<S> exp_rotation(const V3<S>& t) {
  const S t2 = dot(t, t);
  S a, b;
  if (value(t2) < 1e-2) {
    a = 1.0 - t2 * (1.0 / 6 -
                    t2 * (1.0 / 120 - t2 * (1.0 / 5040 - t2 * (1.0 / 362880 - t2 / 39916800.0))));
    b = 0.5 - t2 * (1.0 / 24 - t2 * (1.0 / 720 -
                                     t2 * (1.0 / 40320 - t2 * (1.0 / 3628800 - t2 / 479001600.0))));
  } else {
    const S n = sqrt(t2);
    const S h = sin(0.5 * n) * inverse(n);
    a = sin(n) * inverse(n);
    b = 2.0 * h * h;
  }
  return identity_plus(1.0 - b * t2, a, b, t);
}

// Rotation vector of R (|theta| < pi / 2 branch near 0): theta = (theta / sin theta) vee(R),
// theta = atan2(sin, cos); for sin theta < 0.1 the ratio asin(s)/s as its series in s^2 (to
// s^12, truncation < 1e-16), for the same reason as in exp_rotation.
template <class S>
V3<S> log_rotation(const M3<S>& R) {
  const V3<S> sv = vee(R);
  const S s2 = dot(sv, sv);
  const S c = 0.5 * (R[0][0] + R[1][1] + R[2][2] - 1.0);
  S f;
  if (value(s2) < 1e-2 && value(c) > 0.0) {
    f = 1.0 +
        s2 * (1.0 / 6 +
              s2 * (3.0 / 40 + s2 * (5.0 / 112 + s2 * (35.0 / 1152 +
                                                       s2 * (63.0 / 2816 + s2 * 231.0 / 13312)))));
  } else {
    const S s = sqrt(s2);
    f = atan2(s, c) / s;
  }
  return scaled(sv, f);
}

template <class S>
struct NodeConfig {
  V3<S> x1, x2;
  M3<S> R1, R2;
  S a1, a2;
};

// Co-rotated frame (eqs. 7-11) and local nodal rotations (eq. 13) of a configuration.
template <class S>
struct LocalKinematics {
  V3<S> x1;
  M3<S> Rr;
  S ln;
  V3<S> th1, th2;
  S a1, a2;
};

template <class S>
LocalKinematics<S> local_kinematics(const NodeConfig<S>& c, const M3<double>& R0) {
  LocalKinematics<S> k;
  const V3<S> d = c.x2 - c.x1;
  k.ln = sqrt(dot(d, d));  // eq. (9)
  if (!(value(k.ln) > 0.0)) throw RunError("beam: element collapsed to zero length");
  const V3<S> e1 = scaled(d, inverse(k.ln));  // eq. (8)
  const V3<double> y0 = {R0[0][1], R0[1][1], R0[2][1]};
  const V3<S> b = scaled(mul(c.R1, y0) + mul(c.R2, y0), 0.5);  // eq. (11)
  V3<S> e3 = cross(e1, b);
  const S n3 = sqrt(dot(e3, e3));
  if (!(value(n3) > 1e-12)) throw RunError("beam: element frame degenerate (b parallel to chord)");
  e3 = scaled(e3, inverse(n3));  // eq. (10)
  const V3<S> e2 = cross(e3, e1);
  for (int i = 0; i < 3; ++i) {
    k.Rr[i][0] = e1[i];
    k.Rr[i][1] = e2[i];
    k.Rr[i][2] = e3[i];
  }
  k.th1 = log_rotation(mul(mul_transposed(k.Rr, c.R1), R0));  // eq. (13)
  k.th2 = log_rotation(mul(mul_transposed(k.Rr, c.R2), R0));
  k.x1 = c.x1;
  k.a1 = c.a1;
  k.a2 = c.a2;
  return k;
}

// Centroid position P and section triad L at xi (the interpolation of the header).
template <class S>
void section_at(const LocalKinematics<S>& k, double xi, double l0, const double off[3], V3<S>& P,
                M3<S>& L) {
  const double n1 = xi * (1 - xi) * (1 - xi), n2 = xi * xi * (xi - 1);
  const double dn1 = (1 - xi) * (1 - 3 * xi), dn2 = 3 * xi * xi - 2 * xi;
  const double h1 = 1 - 3 * xi * xi + 2 * xi * xi * xi, h3 = 1 - h1;
  const V3<S> theta = {h1 * k.th1[0] + h3 * k.th2[0] + (l0 * n1) * k.a1 + (l0 * n2) * k.a2,
                       dn1 * k.th1[1] + dn2 * k.th2[1], dn1 * k.th1[2] + dn2 * k.th2[2]};
  const M3<S> Lbar = exp_rotation(theta);
  const V3<S> xbar = {xi * k.ln, l0 * (n1 * k.th1[2] + n2 * k.th2[2]),
                      -l0 * (n1 * k.th1[1] + n2 * k.th2[1])};
  V3<S> xc = xbar;
  for (int i = 0; i < 3; ++i) xc[i] = xc[i] + Lbar[i][1] * off[1] + Lbar[i][2] * off[2];
  P = k.x1 + mul(k.Rr, xc);
  L = mul(k.Rr, Lbar);
}

template <class Z>
NodeConfig<Z> base_config(const ElementConfig& c) {
  NodeConfig<Z> n;
  for (int i = 0; i < 3; ++i) {
    n.x1[i] = c.x1[i];
    n.x2[i] = c.x2[i];
    for (int j = 0; j < 3; ++j) {
      n.R1[i][j] = c.R1(i, j);
      n.R2[i][j] = c.R2(i, j);
    }
  }
  n.a1 = c.a1;
  n.a2 = c.a2;
  return n;
}

// The configuration q (+) z with z the 14 independent variables of F14 (for Kq).
NodeConfig<F14> seeded_config(const ElementConfig& c) {
  NodeConfig<F14> n = base_config<F14>(c);
  auto var = [](int k) {
    F14 x(0.0);
    x.d[k] = 1.0;
    return x;
  };
  for (int i = 0; i < 3; ++i) {
    n.x1[i].d[i] = 1.0;
    n.x2[i].d[7 + i] = 1.0;
  }
  n.R1 = mul(exp_rotation(V3<F14>{var(3), var(4), var(5)}), n.R1);
  n.R2 = mul(exp_rotation(V3<F14>{var(10), var(11), var(12)}), n.R2);
  n.a1.d[6] = 1.0;
  n.a2.d[13] = 1.0;
  return n;
}

// The chart y = tau v + s about the configuration c (translations and warping added, rotations
// exp(y_w) R).
template <class Z>
NodeConfig<Kin<Z>> chart(const NodeConfig<Z>& c, const Vec14& v) {
  std::array<Kin<Z>, 14> y;
  for (int k = 0; k < 14; ++k) {
    y[k] = Kin<Z>(0.0);
    y[k].v.d[0] = Z(v[k]);
    y[k].d[k].v = Z(1.0);
  }
  NodeConfig<Kin<Z>> n;
  for (int i = 0; i < 3; ++i) {
    n.x1[i] = Kin<Z>(c.x1[i]) + y[i];
    n.x2[i] = Kin<Z>(c.x2[i]) + y[7 + i];
    for (int j = 0; j < 3; ++j) {
      n.R1[i][j] = Kin<Z>(c.R1[i][j]);
      n.R2[i][j] = Kin<Z>(c.R2[i][j]);
    }
  }
  n.R1 = mul(exp_rotation(V3<Kin<Z>>{y[3], y[4], y[5]}), n.R1);
  n.R2 = mul(exp_rotation(V3<Kin<Z>>{y[10], y[11], y[12]}), n.R2);
  n.a1 = Kin<Z>(c.a1) + y[6];
  n.a2 = Kin<Z>(c.a2) + y[13];
  return n;
}

struct Properties {
  double l0, rhoA, I[3], off[3];
  M3<double> R0;
};

template <class Z>
V3<double> values(const V3<Z>& x) {
  return {value(x[0]), value(x[1]), value(x[2])};
}

// Adds the Gauss-point contribution (weight w) of a section with centroid P and triad L (chart
// functions, see Kin) to f_k (eq. 25), and to M (26) and C (27) if non-null:
//   x_c'' = J_c a + H_c[v, v],  Omega = J_psi v,  Omega' = J_psi a + A v,
// J_psi the columns vee(L^T L_s), A those of vee(L^T L_vs) (the material spin and its rate).
template <class Z>
void add_section(const V3<Kin<Z>>& P, const M3<Kin<Z>>& L, const Properties& p, const Vec14& v,
                 const Vec14& a, double w, std::array<Z, 14>& f, Mat14* M, Mat14* C) {
  std::array<V3<Z>, 14> Jc, Hv, Jp, A;
  M3<Z> L0, Ls, Lvs;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) L0[i][j] = L[i][j].v.v;
  V3<Z> acc{Z(0.0), Z(0.0), Z(0.0)}, om = acc, al = acc;
  for (int k = 0; k < 14; ++k) {
    for (int i = 0; i < 3; ++i) {
      Jc[k][i] = P[i].d[k].v;
      Hv[k][i] = P[i].d[k].d[0];
      for (int j = 0; j < 3; ++j) {
        Ls[i][j] = L[i][j].d[k].v;
        Lvs[i][j] = L[i][j].d[k].d[0];
      }
    }
    Jp[k] = vee(mul_transposed(L0, Ls));
    A[k] = vee(mul_transposed(L0, Lvs));
    acc = acc + scaled(Jc[k], a[k]) + scaled(Hv[k], v[k]);
    om = om + scaled(Jp[k], v[k]);
    al = al + scaled(Jp[k], a[k]) + scaled(A[k], v[k]);
  }
  const V3<Z> Iom{om[0] * p.I[0], om[1] * p.I[1], om[2] * p.I[2]};
  const V3<Z> mom = V3<Z>{al[0] * p.I[0], al[1] * p.I[1], al[2] * p.I[2]} + cross(om, Iom);
  for (int k = 0; k < 14; ++k) f[k] = f[k] + w * (p.rhoA * dot(Jc[k], acc) + dot(Jp[k], mom));
  if (!M && !C) return;
  std::array<V3<double>, 14> jc, hv, jp, ad;
  for (int k = 0; k < 14; ++k) {
    jc[k] = values(Jc[k]);
    hv[k] = values(Hv[k]);
    jp[k] = values(Jp[k]);
    ad[k] = values(A[k]);
  }
  const V3<double> omd = values(om), Iomd = values(Iom);
  for (int l = 0; l < 14; ++l) {
    const V3<double> Ij{p.I[0] * jp[l][0], p.I[1] * jp[l][1], p.I[2] * jp[l][2]};
    // d(Omega' rot. part)/dv_l: I 2 A_l + Omega x I J_l - (I Omega) x J_l.
    const V3<double> dm =
        V3<double>{2 * p.I[0] * ad[l][0], 2 * p.I[1] * ad[l][1], 2 * p.I[2] * ad[l][2]} +
        cross(omd, Ij) - cross(Iomd, jp[l]);
    for (int k = 0; k < 14; ++k) {
      if (M) (*M)(k, l) += w * (p.rhoA * dot(jc[k], jc[l]) + dot(jp[k], Ij));
      if (C) (*C)(k, l) += w * (2.0 * p.rhoA * dot(jc[k], hv[l]) + dot(jp[k], dm));
    }
  }
}

template <class Z>
std::array<Z, 14> inertia_force(const NodeConfig<Z>& c, const Properties& p, const Vec14& v,
                                const Vec14& a, Mat14* M, Mat14* C) {
  const LocalKinematics<Kin<Z>> k = local_kinematics(chart(c, v), p.R0);
  std::array<Z, 14> f;
  f.fill(Z(0.0));
  for (int g = 0; g < 4; ++g) {
    V3<Kin<Z>> P;
    M3<Kin<Z>> L;
    section_at(k, kGaussX[g], p.l0, p.off, P, L);
    add_section(P, L, p, v, a, kGaussW[g] * p.l0, f, M, C);
  }
  return f;
}
}  // namespace

ConsistentInertia::ConsistentInertia(const Section& s, double l0, const Mat3& R0) : l0_(l0) {
  rhoA_ = s.mass_per_length();
  inertia_[0] = s.rotary_x();
  inertia_[1] = s.rotary_y();
  inertia_[2] = s.rotary_z();
  offset_[1] = s.yc;
  offset_[2] = s.zc;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R0_[i][j] = R0(i, j);
}

Vec14 ConsistentInertia::evaluate(const ElementConfig& c, const Vec14& v, const Vec14& a, Mat14* M,
                                  Mat14* C, Mat14* Kq) const {
  Properties p;
  p.l0 = l0_;
  p.rhoA = rhoA_;
  for (int i = 0; i < 3; ++i) {
    p.I[i] = inertia_[i];
    p.off[i] = offset_[i];
    for (int j = 0; j < 3; ++j) p.R0[i][j] = R0_[i][j];
  }
  if (M) M->setZero();
  if (C) C->setZero();
  Vec14 f;
  if (Kq) {  // f_k as a function of the configuration increment z: Kq = d f_k / dz
    const std::array<F14, 14> fz = inertia_force(seeded_config(c), p, v, a, M, C);
    for (int k = 0; k < 14; ++k) {
      f[k] = fz[k].v;
      for (int j = 0; j < 14; ++j) (*Kq)(k, j) = fz[k].d[j];
    }
  } else {
    const std::array<double, 14> fd = inertia_force(base_config<double>(c), p, v, a, M, C);
    for (int k = 0; k < 14; ++k) f[k] = fd[k];
  }
  return f;
}

Mat14 ConsistentInertia::mass(const ElementConfig& c) const {
  Mat14 M;
  evaluate(c, Vec14::Zero(), Vec14::Zero(), &M, nullptr, nullptr);
  return M;
}

double ConsistentInertia::kinetic_energy(const ElementConfig& c, const Vec14& v) const {
  return 0.5 * v.dot(mass(c) * v);
}

}  // namespace flapwing::beam

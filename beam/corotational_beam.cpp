#include "beam/corotational_beam.hpp"

#include "mesh/error.hpp"

namespace flapwing::beam {

namespace {
using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat3x12 = Eigen::Matrix<double, 3, 12>;
using Mat3x14 = Eigen::Matrix<double, 3, 14>;

// Internal index k (Battini order {u1 w1 u2 w2} then {alpha1 alpha2}) -> element DOF index.
constexpr int kPerm[14] = {0, 1, 2, 3, 4, 5, 7, 8, 9, 10, 11, 12, 6, 13};

Vec14 to_element(const Vec14& v) {
  Vec14 out;
  for (int k = 0; k < 14; ++k) out[kPerm[k]] = v[k];
  return out;
}
Vec14 to_internal(const Vec14& v) {
  Vec14 out;
  for (int k = 0; k < 14; ++k) out[k] = v[kPerm[k]];
  return out;
}
Mat14 to_element(const Mat14& m) {
  Mat14 out;
  for (int i = 0; i < 14; ++i)
    for (int j = 0; j < 14; ++j) out(kPerm[i], kPerm[j]) = m(i, j);
  return out;
}

// Rigid frame of eqs. (7)-(11) with the auxiliary quantities of Battini & Pacoste (2002).
struct RigidFrame {
  Mat3 Rr;
  double ln;
  Mat3x12 Gt;  // G^T: local spin of R_r per local DOF variation, delta w_r = G^T E^T delta q
  double eta, e11, e12, e21, e22;
  Vec3 ql, q1l, q2l;  // b-vectors of eq. (11) in the rigid frame
};

RigidFrame rigid_frame(const ElementConfig& c, const Mat3& R0) {
  RigidFrame fr;
  const Vec3 d = c.x2 - c.x1;
  fr.ln = d.norm();  // eq. (9)
  if (!(fr.ln > 0.0)) throw RunError("beam: element collapsed to zero length");
  const Vec3 e1 = d / fr.ln;  // eq. (8)
  const Vec3 q1 = c.R1 * R0.col(1), q2 = c.R2 * R0.col(1);
  const Vec3 q = 0.5 * (q1 + q2);  // eq. (11)
  Vec3 e3 = e1.cross(q);
  const double n3 = e3.norm();
  if (!(n3 > 1e-12)) throw RunError("beam: element frame degenerate (b parallel to chord)");
  e3 /= n3;  // eq. (10)
  const Vec3 e2 = e3.cross(e1);
  fr.Rr.col(0) = e1;
  fr.Rr.col(1) = e2;
  fr.Rr.col(2) = e3;
  const Vec3 ql = fr.Rr.transpose() * q, q1l = fr.Rr.transpose() * q1, q2l = fr.Rr.transpose() * q2;
  const double eta = ql[0] / ql[1], e11 = q1l[0] / ql[1], e12 = q1l[1] / ql[1],
               e21 = q2l[0] / ql[1], e22 = q2l[1] / ql[1];
  const double l = fr.ln;
  fr.Gt.setZero();
  fr.Gt(0, 2) = eta / l;
  fr.Gt(0, 3) = e12 / 2;
  fr.Gt(0, 4) = -e11 / 2;
  fr.Gt(0, 8) = -eta / l;
  fr.Gt(0, 9) = e22 / 2;
  fr.Gt(0, 10) = -e21 / 2;
  fr.Gt(1, 2) = 1.0 / l;
  fr.Gt(1, 8) = -1.0 / l;
  fr.Gt(2, 1) = -1.0 / l;
  fr.Gt(2, 7) = 1.0 / l;
  fr.eta = eta;
  fr.e11 = e11;
  fr.e12 = e12;
  fr.e21 = e21;
  fr.e22 = e22;
  fr.ql = ql;
  fr.q1l = q1l;
  fr.q2l = q2l;
  return fr;
}

// X E^T for the block-diagonal E = diag(Rr, Rr, Rr, Rr): each 3-column block times Rr^T.
template <int Rows>
Eigen::Matrix<double, Rows, 12> times_Et(const Eigen::Matrix<double, Rows, 12>& X, const Mat3& Rr) {
  Eigen::Matrix<double, Rows, 12> Y;
  for (int b = 0; b < 4; ++b)
    Y.template middleCols<3>(3 * b) = X.template middleCols<3>(3 * b) * Rr.transpose();
  return Y;
}

// E d(G n)/dq for fixed n = m1 + m2: the variation of eta, eta11, eta12, eta21, eta22 with the
// nodal rotations (Battini & Pacoste keep only the 1/l_n part, in the E G a r^T term; the full
// variation is needed for an exact tangent when the nodal b-vectors leave the e1-e2 plane).
using Row12 = Eigen::Matrix<double, 1, 12>;

// Derivatives of the frame scalars eta, eta11, eta12, eta21, eta22 (the entries of G) with
// respect to the 12 translational/rotational element DOFs (internal order, global components,
// R_i <- exp(w_i) R_i): from d(R_r^T q) = skew(R_r^T q) G^T E^T dq + R_r^T dq.
struct FrameScalarVariations {
  Row12 deta, d11, d12, d21, d22;
};

FrameScalarVariations frame_scalar_variations(const RigidFrame& fr, const Mat3x12& GtEt) {
  const Mat3& Rr = fr.Rr;
  Mat3x12 Dq = skew(fr.ql).lazyProduct(GtEt), Dq1 = skew(fr.q1l).lazyProduct(GtEt),
          Dq2 = skew(fr.q2l).lazyProduct(GtEt);
  Dq.middleCols<3>(3) -= 0.5 * skew(fr.q1l) * Rr.transpose();
  Dq.middleCols<3>(9) -= 0.5 * skew(fr.q2l) * Rr.transpose();
  Dq1.middleCols<3>(3) -= skew(fr.q1l) * Rr.transpose();
  Dq2.middleCols<3>(9) -= skew(fr.q2l) * Rr.transpose();
  const double qy = fr.ql[1];
  FrameScalarVariations d;
  d.deta = (Dq.row(0) - fr.eta * Dq.row(1)) / qy;
  d.d11 = (Dq1.row(0) - fr.e11 * Dq.row(1)) / qy;
  d.d12 = (Dq1.row(1) - fr.e12 * Dq.row(1)) / qy;
  d.d21 = (Dq2.row(0) - fr.e21 * Dq.row(1)) / qy;
  d.d22 = (Dq2.row(1) - fr.e22 * Dq.row(1)) / qy;
  return d;
}

Mat12 eta_variation_term(const RigidFrame& fr, const Vec3& n, const Mat3x12& GtEt) {
  const Mat3& Rr = fr.Rr;
  const FrameScalarVariations v = frame_scalar_variations(fr, GtEt);
  const Row12 &deta = v.deta, &d11 = v.d11, &d12 = v.d12, &d21 = v.d21, &d22 = v.d22;
  Mat12 dGn = Mat12::Zero();  // local components of d(G n)
  const double l = fr.ln;
  dGn.row(2) = n[0] / l * deta;
  dGn.row(8) = -n[0] / l * deta;
  dGn.row(3) = 0.5 * n[0] * d12;
  dGn.row(4) = -0.5 * n[0] * d11;
  dGn.row(9) = 0.5 * n[0] * d22;
  dGn.row(10) = -0.5 * n[0] * d21;
  for (int b = 0; b < 4; ++b) dGn.middleRows<3>(3 * b) = Rr * dGn.middleRows<3>(3 * b).eval();
  return dGn;
}

Mat14 rotate_blocks(const Mat14& M, const Mat3& Rr) {  // E M E^T with E = diag(Rr x4, 1, 1)
  Mat14 out;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b)
      out.block<3, 3>(3 * a, 3 * b).noalias() = Rr * M.block<3, 3>(3 * a, 3 * b) * Rr.transpose();
    out.block<3, 2>(3 * a, 12).noalias() = Rr * M.block<3, 2>(3 * a, 12);
    out.block<2, 3>(12, 3 * a).noalias() = M.block<2, 3>(12, 3 * a) * Rr.transpose();
  }
  out.block<2, 2>(12, 12) = M.block<2, 2>(12, 12);
  return out;
}

// Consistent mass of a straight two-node beam in its local frame (internal order), from
// T = 1/2 int [rho A |d/dt u_c|^2 + rho Ix phi'^2 + rho Iy th_y^2 + rho Iz th_z^2] dx with
// the centroid displacement u_c = (u - yc v' - zc w', v - zc phi, w + yc phi): linear axial,
// cubic Hermite transverse and twist (the warping DOF as twist rate), linear bending rotations
// for the rotary inertia. 5-point Gauss is exact (degree 6 integrands).
Mat14 local_mass(const Section& s, double l) {
  Mat14 M = Mat14::Zero();
  const double m = s.mass_per_length();
  const double gx[5] = {0.04691007703066800, 0.23076534494715845, 0.5, 0.76923465505284155,
                        0.95308992296933200};
  const double gw[5] = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444,
                        0.23931433524968324, 0.11846344252809454};
  for (int g = 0; g < 5; ++g) {
    const double x = gx[g];
    const double h1 = 1 - 3 * x * x + 2 * x * x * x, h3 = 3 * x * x - 2 * x * x * x;
    const double n1 = x * (1 - x) * (1 - x), n2 = x * x * (x - 1);
    const double dh1 = (-6 * x + 6 * x * x) / l, dn1 = (1 - x) * (1 - 3 * x),
                 dn2 = 3 * x * x - 2 * x;
    Vec14 v = Vec14::Zero(), w = Vec14::Zero(), dv = Vec14::Zero(), dw = Vec14::Zero(),
          ph = Vec14::Zero(), ax = Vec14::Zero(), ty = Vec14::Zero(), tz = Vec14::Zero();
    v[1] = h1, v[5] = l * n1, v[7] = h3, v[11] = l * n2;  // v and theta_z = v'
    dv[1] = dh1, dv[5] = dn1, dv[7] = -dh1, dv[11] = dn2;
    w[2] = h1, w[4] = -l * n1, w[8] = h3, w[10] = -l * n2;  // w and theta_y = -w'
    dw[2] = dh1, dw[4] = -dn1, dw[8] = -dh1, dw[10] = -dn2;
    ph[3] = h1, ph[12] = l * n1, ph[9] = h3, ph[13] = l * n2;  // twist
    ax[0] = 1 - x, ax[6] = x;
    ty[4] = 1 - x, ty[10] = x;
    tz[5] = 1 - x, tz[11] = x;
    const Vec14 cx = ax - s.yc * dv - s.zc * dw, cy = v - s.zc * ph, cz = w + s.yc * ph;
    M += gw[g] * l *
         (m * (cx * cx.transpose() + cy * cy.transpose() + cz * cz.transpose()) +
          s.rotary_x() * ph * ph.transpose() + s.rotary_y() * ty * ty.transpose() +
          s.rotary_z() * tz * tz.transpose());
  }
  return M;
}
}  // namespace

CorotationalBeam::CorotationalBeam(const Section& s, const Vec3& X1, const Vec3& X2,
                                   const Vec3& yref) {
  const Vec3 d = X2 - X1;
  l0_ = d.norm();
  X1_ = X1;
  X2_ = X2;
  if (!(l0_ > 0.0)) throw InputError("beam: element of zero length");
  const Vec3 e1 = d / l0_;
  Vec3 e3 = e1.cross(yref);
  if (e3.norm() < 1e-8 * yref.norm() || yref.norm() == 0.0)
    throw InputError("beam: orientation vector is parallel to the element axis");
  e3.normalize();
  R0_.col(0) = e1;
  R0_.col(1) = e3.cross(e1);
  R0_.col(2) = e3;
  local_ = LocalBeam(s, l0_);
  ML_ = local_mass(s, l0_);
  consistent_ = ConsistentInertia(s, l0_, R0_);
}

Vec9 CorotationalBeam::local_displacements(const ElementConfig& c, Mat3* Rr) const {
  const RigidFrame fr = rigid_frame(c, R0_);
  if (Rr) *Rr = fr.Rr;
  Vec9 q;
  q[0] = fr.ln - l0_;                                         // eq. (12)
  q.segment<3>(1) = log_so3(fr.Rr.transpose() * c.R1 * R0_);  // eq. (13)
  q.segment<3>(4) = log_so3(fr.Rr.transpose() * c.R2 * R0_);
  q[7] = c.a1;
  q[8] = c.a2;
  return q;
}

namespace {
// Global force (eq. 19) and tangent (eq. 20) from the local force f_L and local tangent K_L.
void to_global(const RigidFrame& fr, const Vec3& th1, const Vec3& th2, const Vec9& fL,
               const Mat9* KLp, Vec14* f, Mat14* K) {
  const Mat3& Rr = fr.Rr;
  // Rotation-vector to spin transformation (Battini & Pacoste eq. 15): delta theta = Ts^-1 dw.
  const Mat3 T1 = ts_inv(th1), T2 = ts_inv(th2);
  Vec9 fa = fL;
  fa.segment<3>(1) = T1.transpose() * fL.segment<3>(1);
  fa.segment<3>(4) = T2.transpose() * fL.segment<3>(4);

  // B_a = [r^T; P E^T] (eq. 17 without the Ts^-1 factors).
  const Vec3 e1 = Rr.col(0);
  Eigen::Matrix<double, 6, 12> P = Eigen::Matrix<double, 6, 12>::Zero();
  P.block<3, 3>(0, 3).setIdentity();
  P.block<3, 3>(3, 9).setIdentity();
  P.topRows<3>() -= fr.Gt;
  P.bottomRows<3>() -= fr.Gt;
  Eigen::Matrix<double, 7, 12> Ba;
  Ba.row(0).setZero();
  Ba.block<1, 3>(0, 0) = -e1.transpose();
  Ba.block<1, 3>(0, 6) = e1.transpose();
  Ba.bottomRows<6>() = times_Et<6>(P, Rr);

  Vec14 fi = Vec14::Zero();
  fi.head<12>() = Ba.transpose() * fa.head<7>();
  fi[12] = fa[7];
  fi[13] = fa[8];
  if (f) *f = to_element(fi);
  if (!K) return;
  const Mat9& KL = *KLp;

  // K_a = H^T K_L H + K_h, H = diag(1, Ts^-1(th1), Ts^-1(th2), 1, 1).
  Mat9 H = Mat9::Identity();
  H.block<3, 3>(1, 1) = T1;
  H.block<3, 3>(4, 4) = T2;
  Mat9 Ka = H.transpose().lazyProduct(KL).lazyProduct(H);
  Ka.block<3, 3>(1, 1) += d_ts_inv_transpose(th1, fL.segment<3>(1)) * T1;
  Ka.block<3, 3>(4, 4) += d_ts_inv_transpose(th2, fL.segment<3>(4)) * T2;

  // B^T K_a B with B = diag(B_a, I_2), block by block (coefficient-based small products).
  Mat14 Ki;
  const Eigen::Matrix<double, 7, 12> KB = Ka.topLeftCorner<7, 7>().lazyProduct(Ba);
  Ki.topLeftCorner<12, 12>().noalias() = Ba.transpose().lazyProduct(KB);
  Ki.topRightCorner<12, 2>().noalias() = Ba.transpose().lazyProduct(Ka.topRightCorner<7, 2>());
  Ki.bottomLeftCorner<2, 12>().noalias() = Ka.bottomLeftCorner<2, 7>().lazyProduct(Ba);
  Ki.bottomRightCorner<2, 2>() = Ka.bottomRightCorner<2, 2>();

  // Geometric part of eq. (20): D f_u - E Q G^T E^T + E G a r^T (Battini & Pacoste 2002).
  const double l = fr.ln;
  const Mat3 A3 = (Mat3::Identity() - e1 * e1.transpose()) / l;
  Mat12 Kg = Mat12::Zero();
  Kg.block<3, 3>(0, 0) = A3 * fa[0];
  Kg.block<3, 3>(6, 6) = A3 * fa[0];
  Kg.block<3, 3>(0, 6) = -A3 * fa[0];
  Kg.block<3, 3>(6, 0) = -A3 * fa[0];
  const Vec12 F = P.transpose() * fa.segment<6>(1);
  Eigen::Matrix<double, 12, 3> EQ;
  for (int b = 0; b < 4; ++b) EQ.block<3, 3>(3 * b, 0) = Rr * skew(F.segment<3>(3 * b));
  const Eigen::Matrix<double, 3, 12> GtEt = times_Et<3>(fr.Gt, Rr);
  Kg.noalias() -= EQ.lazyProduct(GtEt);
  const Vec3 nab(0.0, (fr.eta * (fa[1] + fa[4]) + fa[2] + fa[5]) / l, (fa[3] + fa[6]) / l);
  Vec12 Eg = GtEt.transpose() * nab;  // E G nab
  Vec12 rv = Ba.row(0).transpose();
  Kg.noalias() += Eg * rv.transpose();
  Kg -= eta_variation_term(fr, fa.segment<3>(1) + fa.segment<3>(4), GtEt);
  Ki.topLeftCorner<12, 12>() += Kg;
  *K = to_element(Ki);
}
}  // namespace

double CorotationalBeam::internal(const ElementConfig& c, Vec14* f, Mat14* K) const {
  const RigidFrame fr = rigid_frame(c, R0_);
  const Mat3& Rr = fr.Rr;
  Vec9 qL;
  const Vec3 th1 = log_so3(Rr.transpose() * c.R1 * R0_);
  const Vec3 th2 = log_so3(Rr.transpose() * c.R2 * R0_);
  qL << fr.ln - l0_, th1, th2, c.a1, c.a2;
  Vec9 fL;
  Mat9 KL;
  const double energy = local_.evaluate(qL, &fL, K ? &KL : nullptr);
  if (!f && !K) return energy;
  to_global(fr, th1, th2, fL, K ? &KL : nullptr, f, K);
  return energy;
}

Vec9 CorotationalBeam::local_force(const ElementConfig& c) const {
  Vec9 fL;
  local_.evaluate(local_displacements(c), &fL, nullptr);
  return fL;
}

Mat14 CorotationalBeam::stress_stiffness(const Vec9& fL) const {
  ElementConfig c;
  c.x1 = X1_;
  c.x2 = X2_;
  c.R1 = c.R2 = Mat3::Identity();
  const RigidFrame fr = rigid_frame(c, R0_);
  const Mat9 KL = local_.stress_stiffness(fL[0]);
  Mat14 K;
  to_global(fr, Vec3::Zero(), Vec3::Zero(), fL, &KL, nullptr, &K);
  return K;
}

Mat14 CorotationalBeam::mass(const ElementConfig& c) const {
  const RigidFrame fr = rigid_frame(c, R0_);
  return to_element(rotate_blocks(ML_, fr.Rr));
}

double CorotationalBeam::kinetic_energy(const ElementConfig& c, const Vec14& v) const {
  return 0.5 * v.dot(mass(c) * v);
}

Vec14 CorotationalBeam::inertia(const ElementConfig& c, const Vec14& ve, const Vec14& ae,
                                Mat14* Mout, Mat14* Cout, Mat14* Kout) const {
  const RigidFrame fr = rigid_frame(c, R0_);
  const Mat3& Rr = fr.Rr;
  const Mat14 M = rotate_blocks(ML_, Rr);
  const Vec14 v = to_internal(ve), a = to_internal(ae);
  // Spin of the co-rotated frame: omega_r = W v, W = Rr G^T E^T (Battini's delta w_r).
  Mat3x14 W = Mat3x14::Zero();
  W.leftCols<12>() = Rr * times_Et<3>(fr.Gt, Rr);
  const Vec3 wr = W * v;
  const Vec14 p = M * v;
  Vec14 cvec = Vec14::Zero(), g = Vec14::Zero();
  Vec3 sum = Vec3::Zero();
  for (int j = 0; j < 4; ++j) {
    const Vec3 vj = v.segment<3>(3 * j), pj = p.segment<3>(3 * j);
    g.segment<3>(3 * j) += wr.cross(pj);  // d/dt of E: omega_r x p_j
    cvec.segment<3>(3 * j) = wr.cross(vj);
    if (j == 1 || j == 3) g.segment<3>(3 * j) += pj.cross(vj);  // pi x omega (Euler-Poincare)
    sum += pj.cross(vj);
  }
  g -= M * cvec;             // E M_L dE^T/dt v
  g -= W.transpose() * sum;  // - dT/dq through the frame rotation
  if (Mout) *Mout = to_element(M);
  Mat14 C;
  if (Cout || Kout) {
    // C = dg/dv term by term; dc_j = d(omega_r x v_j)/dv = -skew(v_j) W + skew(omega_r) S_j.
    C.setZero();
    Mat3x14 dsum = Mat3x14::Zero();
    Eigen::Matrix<double, 14, 3> Y = Eigen::Matrix<double, 14, 3>::Zero();
    const Mat3 Sw = skew(wr);
    for (int j = 0; j < 4; ++j) {
      const Vec3 vj = v.segment<3>(3 * j), pj = p.segment<3>(3 * j);
      const Mat3x14 Mj = M.middleRows<3>(3 * j);
      const Mat3 Sv = skew(vj), Sp = skew(pj);
      C.middleRows<3>(3 * j).noalias() +=
          Sw.lazyProduct(Mj) - Sp.lazyProduct(W);             // d(omega_r x p_j)/dv
      Y.noalias() += M.middleCols<3>(3 * j).lazyProduct(Sv);  // - M dc, the -skew(v_j) W part
      Mat3x14 dpv = -Sv.lazyProduct(Mj);  // d(p_j x v_j)/dv = -skew(v_j) M_j + skew(p_j) S_j
      dpv.middleCols<3>(3 * j) += Sp;
      if (j == 1 || j == 3) C.middleRows<3>(3 * j) += dpv;
      dsum += dpv;
    }
    for (int j = 0; j < 4; ++j)
      C.middleCols<3>(3 * j).noalias() -=
          M.middleCols<3>(3 * j).lazyProduct(Sw);  // - M skew(wr) S_j
    C.noalias() += Y.lazyProduct(W);
    C.noalias() -= W.transpose().lazyProduct(dsum);
    if (Cout) *Cout = to_element(C);
  }
  if (Kout) {
    // d f_k / dq at fixed (v, a) along R_i <- exp(w_i) R_i, f_k = M(q) a + g(q, v): the
    // consistent linearisation of the co-rotated inertia (Le, Battini & Hjiaj 2014, with the
    // frame variation of Battini & Pacoste 2002). M depends on q through R_r only, g through
    // R_r (in M and W = R_r G^T E^T) and the frame scalars l_n, eta, eta_ij (in G).
    // (i) d(E M_L E^T a) = [dw_r x (M a)_j] - E M_L [Rr^T (dw_r x a_j)], dw_r = W dq, i.e.
    // (-[(M a)_j]x + M [a_j]x) dw_r.
    // (ii) Rotation of the frame at fixed frame scalars: every term of g is built from M, W and
    // v by products and cross products, so g(Q M Q^T, Q W Q^T, v) = Q g(M, W, Q^T v) blockwise;
    // hence dg = (-[g_j]x + C [v_j]x) dw_r.
    // (i) + (ii) = A_w W and (iii) = A_s d(omega_r)/dq below are one 14 x 6 x 14 product.
    const Vec14 Ma = M * a;
    Eigen::Matrix<double, 14, 6> A = Eigen::Matrix<double, 14, 6>::Zero();
    Eigen::Matrix<double, 6, 14> B = Eigen::Matrix<double, 6, 14>::Zero();
    for (int j = 0; j < 4; ++j) {
      const Mat3 Sv = skew(v.segment<3>(3 * j)), Sa = skew(a.segment<3>(3 * j));
      A.leftCols<3>().noalias() += C.middleCols<3>(3 * j).lazyProduct(Sv);
      A.leftCols<3>().noalias() += M.middleCols<3>(3 * j).lazyProduct(Sa);
      A.rightCols<3>().noalias() += M.middleCols<3>(3 * j).lazyProduct(Sv);
      A.block<3, 3>(3 * j, 0) -= skew(g.segment<3>(3 * j) + Ma.segment<3>(3 * j));
      A.block<3, 3>(3 * j, 3) -= skew(p.segment<3>(3 * j));
    }
    B.topRows<3>() = W;
    // (iii) Frame scalars at fixed R_r: W = R_r G^T E^T changes by R_r dG^T E^T, which enters
    // g through omega_r = W v, dg = (-[p_j]x + M [v_j]x) d(omega_r) (A_s), and through -W^T sum.
    const Mat3x12 GtEt = times_Et<3>(fr.Gt, Rr);
    const FrameScalarVariations d = frame_scalar_variations(fr, GtEt);
    const double l = fr.ln;
    Row12 dinvl = Row12::Zero();  // d(1/l_n) = -r^T dq / l_n^2
    dinvl.segment<3>(0) = Rr.col(0).transpose() / (l * l);
    dinvl.segment<3>(6) = -Rr.col(0).transpose() / (l * l);
    const Row12 deta_l = d.deta / l + fr.eta * dinvl;  // d(eta / l_n)
    Vec12 vl;                                          // local components of the nodal velocities
    for (int b = 0; b < 4; ++b) vl.segment<3>(3 * b) = Rr.transpose() * v.segment<3>(3 * b);
    Mat3x12 dwl;  // local components of d(omega_r) = d(G^T) E^T v
    dwl.row(0) = (vl[2] - vl[8]) * deta_l + 0.5 * vl[3] * d.d12 - 0.5 * vl[4] * d.d11 +
                 0.5 * vl[9] * d.d22 - 0.5 * vl[10] * d.d21;
    dwl.row(1) = (vl[2] - vl[8]) * dinvl;
    dwl.row(2) = (vl[7] - vl[1]) * dinvl;
    B.bottomLeftCorner<3, 12>().noalias() = Rr * dwl;
    Mat14 K = A.lazyProduct(B);
    const Vec3 sl = Rr.transpose() * sum;
    Mat12 Y = Mat12::Zero();  // d(G) R_r^T sum, local components; enters as -E Y
    Y.row(2) = sl[0] * deta_l + sl[1] * dinvl;
    Y.row(8) = -Y.row(2);
    Y.row(3) = 0.5 * sl[0] * d.d12;
    Y.row(4) = -0.5 * sl[0] * d.d11;
    Y.row(9) = 0.5 * sl[0] * d.d22;
    Y.row(10) = -0.5 * sl[0] * d.d21;
    Y.row(1) = -sl[2] * dinvl;
    Y.row(7) = sl[2] * dinvl;
    for (int b = 0; b < 4; ++b) K.block<3, 12>(3 * b, 0).noalias() -= Rr * Y.middleRows<3>(3 * b);
    *Kout = to_element(K);
  }
  const Vec14 fk = M * a + g;
  return to_element(fk);
}

}  // namespace flapwing::beam

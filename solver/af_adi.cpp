#include "solver/af_adi.hpp"

#include <Eigen/LU>
#include <vector>

#include "solver/flux_jacobian.hpp"
#include "solver/residual.hpp"
#include "solver/viscous_flux.hpp"

namespace flapwing::solver {

using CMap5 = Eigen::Map<const Vec5>;
using Map5 = Eigen::Map<Vec5>;

struct AfAdiWork {
  // One line: lower, diagonal, upper blocks and right-hand side / solution.
  std::vector<Mat5> lower, diag, upper;
  std::vector<Mat5> n;  // N of the line's cells (the diagonal's start, and N x afterwards)
  std::vector<Vec5> rhs;
  void size_line(int len) {
    if (int(diag.size()) >= len) return;
    n.resize(len);
    lower.resize(len);
    diag.resize(len);
    upper.resize(len);
    rhs.resize(len);
  }
};

namespace {

// In-place LU of a 5x5 block without pivoting (the diagonal blocks of the AF-ADI factors are
// dominated by N = Gamma V / dtau + ...); falls back to partial pivoting on a small pivot.
struct Lu5 {
  Mat5 lu;
  bool pivoted = false;
  Eigen::PartialPivLU<Mat5> plu;
  explicit Lu5(const Mat5& a) : lu(a) {
    const double scale = a.cwiseAbs().maxCoeff();
    for (int k = 0; k < 5; ++k) {
      if (!(std::abs(lu(k, k)) > 1e-12 * scale)) {
        pivoted = true;
        plu.compute(a);
        return;
      }
      const double inv = 1.0 / lu(k, k);
      for (int i = k + 1; i < 5; ++i) {
        lu(i, k) *= inv;
        for (int j = k + 1; j < 5; ++j) lu(i, j) -= lu(i, k) * lu(k, j);
      }
    }
  }
  template <class V>
  void solve_in_place(V& b) const {  // b: 5 rows, any number of columns
    for (int i = 1; i < 5; ++i)
      for (int k = 0; k < i; ++k) b.row(i) -= lu(i, k) * b.row(k);
    for (int i = 4; i >= 0; --i) {
      for (int k = i + 1; k < 5; ++k) b.row(i) -= lu(i, k) * b.row(k);
      b.row(i) /= lu(i, i);
    }
  }
  void solve(Vec5& b) const {
    if (pivoted) b = plu.solve(b);
    else solve_in_place(b);
  }
  void solve(Mat5& b) const {
    if (pivoted) b = plu.solve(b);
    else solve_in_place(b);
  }
};

// Block Thomas algorithm; the solution overwrites rhs.
void solve_block_tridiagonal(int n, std::vector<Mat5>& lo, std::vector<Mat5>& di,
                             std::vector<Mat5>& up, std::vector<Vec5>& r) {
  for (int t = 0; t < n; ++t) {
    if (t > 0) {
      di[t].noalias() -= lo[t] * up[t - 1];
      r[t].noalias() -= lo[t] * r[t - 1];
    }
    const Lu5 lu(di[t]);
    if (t + 1 < n) lu.solve(up[t]);
    lu.solve(r[t]);
  }
  for (int t = n - 2; t >= 0; --t) r[t].noalias() -= up[t] * r[t + 1];
}

struct FaceJacobians {
  Mat5 plus_left;    // A+ at the left cell state
  Mat5 minus_right;  // A- at the right cell state
  Mat5 viscous;      // thin-layer N_v at the face
};

// A+ = (A(Q_L) + D)/2 and A- = (A(Q_R) - D)/2 with one dissipation matrix D = |S| Gamma
// |Gamma^-1 A| per face, at the mean state of the two cells (the Roe flux's dissipation
// linearised at the face); thin-layer N_v for the viscous flux.
FaceJacobians face_jacobians(const FlowConfig& cfg, const Vec5& ql, const Vec5& qr,
                             const Vec3& S, double vgn, double vol) {
  FaceJacobians fj;
  const double area = S.norm();
  const Vec5 qf = 0.5 * (ql + qr);
  const double u_rel = velocity(qf).dot(S) / area - vgn / area;
  const double ur = face_reference_velocity(
      cfg.gas, qf, u_rel, dissipation_ur_floor(cfg, qf, area, vol, qr[kP] - ql[kP]),
      cfg.roe.precondition);
  const Mat5 d = preconditioned_dissipation_matrix(cfg.gas, qf, S, vgn, ur, cfg.roe.entropy_fix,
                                                   cfg.roe.entropy_fix_convective);
  fj.plus_left = 0.5 * (inviscid_flux_jacobian(cfg.gas, ql, S, vgn) + d);
  fj.minus_right = 0.5 * (inviscid_flux_jacobian(cfg.gas, qr, S, vgn) - d);
  if (cfg.viscous && cfg.implicit_viscous)
    fj.viscous = viscous_jacobian_thin_layer(cfg.gas, qf, S, vol);
  else
    fj.viscous.setZero();
  return fj;
}

}  // namespace

AfAdi::AfAdi() : work_(new AfAdiWork) {}
AfAdi::~AfAdi() { delete work_; }
AfAdi::AfAdi(AfAdi&& o) noexcept : work_(o.work_) { o.work_ = nullptr; }
AfAdi& AfAdi::operator=(AfAdi&& o) noexcept {
  std::swap(work_, o.work_);
  return *this;
}

void AfAdi::solve(const FlowConfig& cfg, TimeLevels levels, const mesh::BlockMetrics& m,
                  const GridMotion& gm, const BoundaryMap& bmap, const mesh::CellView& q,
                  const mesh::CellView& dtau, const mesh::CellView& res,
                  const mesh::CellView& dq) {
  const mesh::Ijk& n = m.cells;
  AfAdiWork& w = *work_;
  const double a0 = levels == TimeLevels::Bdf2 ? 1.5 : (levels == TimeLevels::Bdf1 ? 1.0 : 0.0);
  // N = Gamma V/dtau + a0 V/dt dW/dQ of a cell, recomputed where needed (cheaper than storing
  // 25 numbers per cell).
  auto n_matrix = [&](int i, int j, int k) {
    const CMap5 qc(q(i, j, k));
    const double vol = m.volume(i, j, k, 0);
    const double c = sound_speed(cfg.gas, qc[kT]);
    const double floor = face_ur_floor(cfg, qc, std::cbrt(vol) * std::cbrt(vol), vol,
                                       cell_pressure_jump(q, i, j, k));
    const double ur =
        cfg.roe.precondition ? reference_velocity(velocity(qc).norm(), c, floor) : c;
    Mat5 N = (vol / dtau(i, j, k, 0)) * weiss_smith_matrix(cfg.gas, qc, ur);
    if (a0 > 0.0) N += (a0 * vol / cfg.dt) * dw_dq(cfg.gas, qc);
    return N;
  };
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) Map5(dq(i, j, k)) = -CMap5(res(i, j, k));
  for (int d = 0; d < 3; ++d) {
    const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2;
    const int len = n[d];
    w.size_line(len);
    const long s = q.stride(d);
    for (int c1 = 0; c1 < n[t1]; ++c1)
      for (int c0 = 0; c0 < n[t0]; ++c0) {
        mesh::Ijk c{0, 0, 0};
        c[t0] = c0;
        c[t1] = c1;
        for (int t = 0; t < len; ++t) {
          c[d] = t;
          w.n[t] = n_matrix(c[0], c[1], c[2]);
          w.diag[t] = w.n[t];
          w.lower[t].setZero();
          w.upper[t].setZero();
          w.rhs[t] = CMap5(dq(c[0], c[1], c[2]));
        }
        // Faces 0..len along the line: face f lies between cells f-1 and f.
        for (int f = 0; f <= len; ++f) {
          c[d] = f;
          const long cr = q.cell(c[0], c[1], c[2]), cl = cr - s;
          const CMap5 ql(q.data + cl * 5), qr(q.data + cr * 5);
          const Eigen::Map<const Vec3> S(m.face(d, c[0], c[1], c[2]));
          const double vgn = face_vgn(gm, m, d, c[0], c[1], c[2]);
          const double vol = 0.5 * (m.volume.raw()[cl] + m.volume.raw()[cr]);
          const FaceJacobians fj = face_jacobians(cfg, ql, qr, S, vgn, vol);
          // Flux F_f ~ A+ dQ_L + A- dQ_R - N_v (dQ_R - dQ_L): +F into cell f-1, -F into cell f.
          const Mat5 jl = fj.plus_left + fj.viscous, jr = fj.minus_right - fj.viscous;
          if (f > 0 && f < len) {
            w.diag[f - 1] += jl;
            w.upper[f - 1] += jr;
            w.lower[f] -= jl;
            w.diag[f] -= jr;
            continue;
          }
          // Block boundary: a ghost state couples back to the interior cell; interfaces are
          // explicit.
          const mesh::Face face = mesh::make_face(d, f == len);
          const Beyond kind = bmap.at(face, c0, c1);
          if (kind == Beyond::Interface) {
            if (f == 0) w.diag[0] -= jr;
            else w.diag[len - 1] += jl;
            continue;
          }
          const BoundaryFace bf = boundary_face(m, gm, face, c);
          const Vec5 qi = f == 0 ? Vec5(qr) : Vec5(ql);
          const Mat5 jg = ghost_state_jacobian(
              cfg, kind, qi, bf, face_ur_floor(cfg, qi, bf.S_out.norm(), vol));
          if (f == 0) w.diag[0] -= jr + jl * jg;
          else w.diag[len - 1] += jl + jr * jg;
        }
        solve_block_tridiagonal(len, w.lower, w.diag, w.upper, w.rhs);
        // dq <- N x for the next factor, x itself after the last.
        for (int t = 0; t < len; ++t) {
          c[d] = t;
          Map5 out(dq(c[0], c[1], c[2]));
          if (d < 2) out = w.n[t] * w.rhs[t];
          else out = w.rhs[t];
        }
      }
  }
}

}  // namespace flapwing::solver

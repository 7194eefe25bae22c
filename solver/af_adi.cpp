#include "solver/af_adi.hpp"

#include <vector>

#include "solver/block5.hpp"

#include "solver/flux_jacobian.hpp"
#include "solver/residual.hpp"
#include "solver/viscous_flux.hpp"

namespace flapwing::solver {

using CMap5 = Eigen::Map<const Vec5>;
using Map5 = Eigen::Map<Vec5>;
// Row-major blocks: the rows of the augmented block rows of the Thomas solve (block5.hpp).
using Mat5R = Eigen::Matrix<double, 5, 5, Eigen::RowMajor>;

// One cell of the line being solved: N, the right-hand side, and after the forward sweep of
// the block Thomas algorithm the eliminated block row [D^-1 U | D^-1 (r + J_L x_prev)], whose
// last column becomes the solution in the back substitution.
struct LineCell {
  Mat5R n;
  Vec5 rhs;
  block5::Eliminated e;
};

struct AfAdiWork {
  std::vector<LineCell> line;
  std::vector<double> theta;  // Theta of N per interior cell (i fastest), once per solve
  void size_line(int len) {
    if (int(line.size()) < len) line.resize(len);
  }
};

namespace {

// N = c_tau Gamma + c_t dW/dQ in closed form (c_tau = V/dtau, c_t = a0 V/dt): Gamma and dW/dQ
// differ only in their first column, which is (Theta or rho_p) (1, u, v, w, H) - e_4
// (solver/weiss_smith.hpp, solver/gas_model.hpp).
Mat5R pseudo_time_matrix(const GasModel& gas, const Vec5& q, double theta, double c_tau,
                         double c_t) {
  const double rho = density(gas, q), rho_p = rho / q[kP], rho_T = -rho / q[kT];
  const double H = total_enthalpy(gas, q), c = c_tau + c_t;
  const double s0 = c_tau * theta + c_t * rho_p, sr = c * rho, sT = c * rho_T;
  Mat5R m = Mat5R::Zero();
  m(0, 0) = s0;
  m(0, 4) = sT;
  for (int i = 0; i < 3; ++i) {
    const double u = q[kU + i];
    m(1 + i, 0) = s0 * u;
    m(1 + i, 1 + i) = sr;
    m(1 + i, 4) = sT * u;
    m(4, 1 + i) = sr * u;
  }
  m(4, 0) = s0 * H - c;
  m(4, 4) = sT * H + sr * gas.cp();
  return m;
}

struct FaceJacobians {
  Mat5R left;   // J_L = A+(Q_L) + N_v: dF/dQ_L
  Mat5R right;  // J_R = A-(Q_R) - N_v: dF/dQ_R
};
// A+ = (A(Q_L) + D)/2 and A- = (A(Q_R) - D)/2 with one dissipation matrix D = |S| Gamma
// |Gamma^-1 A| per face, at the mean state of the two cells (the Roe flux's dissipation
// linearised at the face); thin-layer N_v for the viscous flux.
FaceJacobians face_jacobians(const FlowConfig& cfg, const Vec5& ql, const Vec5& qr, const Vec3& S,
                             double vgn, double vol) {
  FaceJacobians fj;
  const double area = S.norm();
  const Vec5 qf = 0.5 * (ql + qr);
  const double u_rel = velocity(qf).dot(S) / area - vgn / area;
  const double ur = face_reference_velocity(
      cfg.gas, qf, u_rel, dissipation_ur_floor(cfg, qf, area, vol, qr[kP] - ql[kP]),
      cfg.roe.precondition);
  const Mat5 d = preconditioned_dissipation_matrix(cfg.gas, qf, S, vgn, ur, cfg.roe.entropy_fix,
                                                   cfg.roe.entropy_fix_convective);
  if (cfg.viscous && cfg.implicit_viscous) {
    const Mat5 nv = viscous_jacobian_thin_layer(cfg.gas, qf, S, vol);
    fj.left = 0.5 * (inviscid_flux_jacobian(cfg.gas, ql, S, vgn) + d) + nv;
    fj.right = 0.5 * (inviscid_flux_jacobian(cfg.gas, qr, S, vgn) - d) - nv;
  } else {
    fj.left = 0.5 * (inviscid_flux_jacobian(cfg.gas, ql, S, vgn) + d);
    fj.right = 0.5 * (inviscid_flux_jacobian(cfg.gas, qr, S, vgn) - d);
  }
  return fj;
}

// Theta of N = Gamma V/dtau + a0 V/dt dW/dQ for every interior cell: Ur from the cell's speed
// with the floor of an isotropic cell (|S| ~ V^(2/3)).
void cell_thetas(const FlowConfig& cfg, const mesh::BlockMetrics& m, const mesh::CellView& q,
                 std::vector<double>& theta) {
  const mesh::Ijk& n = m.cells;
  theta.resize(std::size_t(n[0]) * n[1] * n[2]);
  std::size_t c = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i, ++c) {
        const CMap5 qc(q(i, j, k));
        const double vol = m.volume(i, j, k, 0);
        const double cs = sound_speed(cfg.gas, qc[kT]);
        const double h = std::cbrt(vol);
        const double floor = face_ur_floor(cfg, qc, h * h, vol, cell_pressure_jump(q, i, j, k));
        const double ur =
            cfg.roe.precondition ? reference_velocity(velocity(qc).norm(), cs, floor) : cs;
        theta[c] = weiss_smith_theta(cfg.gas, qc, ur);
      }
}

// Eliminates cell t of the line in the forward sweep of the block Thomas algorithm: d is its
// complete diagonal block, up its upper block (null for the last cell), jl_prev the J_L of its
// left face (its lower block is -jl_prev).
void eliminate(std::vector<LineCell>& line, int t, const Mat5R& d, const Mat5R* up,
               const Mat5R& jl_prev) {
  auto assemble = [&](block5::AugmentedRow& row) {
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) row.a[i][j] = d(i, j);
      row.a[i][5] = line[t].rhs[i];
      for (int j = 0; j < 5; ++j) row.a[i][6 + j] = up ? (*up)(i, j) : 0.0;
      row.a[i][11] = 0.0;
    }
    if (t > 0) block5::schur_update(row, jl_prev.data(), line[t - 1].e);
  };
  block5::AugmentedRow row;
  assemble(row);
  if (block5::eliminate_row(row, line[t].e)) return;
  assemble(row);  // a pivot was too small: again, with partial pivoting
  block5::pivoted_eliminate_row(row, line[t].e);
}

}  // namespace

AfAdi::AfAdi() : work_(new AfAdiWork) {}
AfAdi::~AfAdi() {
  delete work_;
}
AfAdi::AfAdi(AfAdi&& o) noexcept : work_(o.work_) {
  o.work_ = nullptr;
}
AfAdi& AfAdi::operator=(AfAdi&& o) noexcept {
  std::swap(work_, o.work_);
  return *this;
}

void AfAdi::solve(const FlowConfig& cfg, TimeLevels levels, const mesh::BlockMetrics& m,
                  const GridMotion& gm, const BoundaryMap& bmap, const mesh::CellView& q,
                  const mesh::CellView& dtau, const mesh::CellView& res, const mesh::CellView& dq) {
  const mesh::Ijk& n = m.cells;
  AfAdiWork& w = *work_;
  const double a0 = levels == TimeLevels::Bdf2 ? 1.5 : (levels == TimeLevels::Bdf1 ? 1.0 : 0.0);
  cell_thetas(cfg, m, q, w.theta);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) Map5(dq(i, j, k)) = -CMap5(res(i, j, k));
  for (int d = 0; d < 3; ++d) {
    const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2;
    const int len = n[d];
    w.size_line(len);
    std::vector<LineCell>& line = w.line;
    const long s = q.stride(d);
    const long ts[3] = {1, long(n[0]), long(n[0]) * n[1]};  // strides of w.theta
    for (int c1 = 0; c1 < n[t1]; ++c1)
      for (int c0 = 0; c0 < n[t0]; ++c0) {
        mesh::Ijk c{0, 0, 0};
        c[t0] = c0;
        c[t1] = c1;
        const long th0 = c0 * ts[t0] + c1 * ts[t1];
        for (int t = 0; t < len; ++t) {
          c[d] = t;
          const double vol = m.volume(c[0], c[1], c[2], 0);
          line[t].n = pseudo_time_matrix(cfg.gas, CMap5(q(c[0], c[1], c[2])),
                                         w.theta[th0 + t * ts[d]], vol / dtau(c[0], c[1], c[2], 0),
                                         a0 > 0.0 ? a0 * vol / cfg.dt : 0.0);
          line[t].rhs = CMap5(dq(c[0], c[1], c[2]));
        }
        // Faces 0..len along the line: face f lies between cells f-1 and f. The forward sweep
        // of the block Thomas algorithm runs with the assembly: cell f-1 is eliminated as soon
        // as face f completed its diagonal block.
        Mat5R diag, jl_prev;
        for (int f = 0; f <= len; ++f) {
          c[d] = f;
          const long cr = q.cell(c[0], c[1], c[2]), cl = cr - s;
          const CMap5 ql(q.data + cl * 5), qr(q.data + cr * 5);
          const Eigen::Map<const Vec3> S(m.face(d, c[0], c[1], c[2]));
          const double vgn = face_vgn(gm, m, d, c[0], c[1], c[2]);
          const double vol = 0.5 * (m.volume.raw()[cl] + m.volume.raw()[cr]);
          const FaceJacobians fj = face_jacobians(cfg, ql, qr, S, vgn, vol);
          const Mat5R &jl = fj.left, &jr = fj.right;
          // Flux F_f ~ A+ dQ_L + A- dQ_R - N_v (dQ_R - dQ_L): +F into cell f-1, -F into cell f,
          // so lower(f) = -J_L, diag(f-1) += J_L, upper(f-1) = J_R, diag(f) -= J_R.
          if (f > 0 && f < len) {
            diag += jl;
            eliminate(line, f - 1, diag, &jr, jl_prev);
            diag = line[f].n - jr;
            jl_prev = jl;
            continue;
          }
          // Block boundary: a ghost state couples back to the interior cell; interfaces are
          // explicit.
          const mesh::Face face = mesh::make_face(d, f == len);
          const Beyond kind = bmap.at(face, c0, c1);
          if (kind == Beyond::Interface) {
            if (f == 0)
              diag = line[0].n - jr;
            else
              diag += jl;
          } else {
            const BoundaryFace bf = boundary_face(m, gm, face, c);
            const Vec5 qi = f == 0 ? Vec5(qr) : Vec5(ql);
            const Mat5 jg = ghost_state_jacobian(cfg, kind, qi, bf,
                                                 face_ur_floor(cfg, qi, bf.S_out.norm(), vol));
            if (f == 0)
              diag = line[0].n - (jr + jl * jg);
            else
              diag += jl + jr * jg;
          }
          if (f == len)
            eliminate(line, len - 1, diag, nullptr, jl_prev);
          else
            jl_prev = jl;
        }
        // Back substitution x_t = y_t - (D^-1 U)_t x_{t+1}; then dq <- N x for the next
        // factor, x itself after the last.
        for (int t = len - 2; t >= 0; --t) block5::back_substitute(line[t].e, line[t + 1].e);
        for (int t = 0; t < len; ++t) {
          c[d] = t;
          const block5::Eliminated& e = line[t].e;
          const Vec5 x(e.e[0][5], e.e[1][5], e.e[2][5], e.e[3][5], e.e[4][5]);
          Map5 out(dq(c[0], c[1], c[2]));
          if (d < 2)
            out.noalias() = line[t].n * x;
          else
            out = x;
        }
      }
  }
}

}  // namespace flapwing::solver

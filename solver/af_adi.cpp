#include "solver/af_adi.hpp"

#include <algorithm>
#include <vector>

#include "solver/block5.hpp"
#include "solver/block5_lanes.hpp"
#include "solver/diagonal_adi.hpp"
#include "solver/flux_jacobian.hpp"
#include "solver/jacobian_kernels.hpp"
#include "solver/jacobian_lanes.hpp"
#include "solver/residual.hpp"
#include "solver/viscous_flux.hpp"

namespace flapwing::solver {

using CMap5 = Eigen::Map<const Vec5>;
using Map5 = Eigen::Map<Vec5>;

// One cell of a line being assembled: N, its state and the right-hand side.
struct LineCell {
  kernels::Block5 n;
  kernels::CellState state;
  double rhs[5];
};

// The scalar type of the block Thomas solve: float, four lines per SSE packet (the Jacobians are
// assembled and N x formed in double; the right-hand side -R is double, so the converged
// solution does not depend on the precision of the approximate factorisation).
using Real = float;
constexpr int kL = block5::lanes_of<Real>;
static_assert(kL == kernels::kFaceLanes);

// The block rows of kL lines solved together: the row being eliminated ([D | r | U]
// and its lower block J_L) and, per cell, the eliminated block row
// [D^-1 U | D^-1 (r + J_L x_prev)] of the forward sweep of the block Thomas algorithm, whose
// last column becomes the solution in the back substitution.
struct LaneLines {
  block5::LaneRowT<Real> row;
  block5::LaneBlockT<Real> lower;
  std::vector<block5::LaneEliminatedT<Real>> e;
};

// One cell of a line of the diagonal operator (solve_diagonal): its characteristic
// decomposition (Gamma_d with Ur^2/c^2 = b), c = c_tau + c_t, the split eigenvalues (times the
// cell's mean area of the direction), the time term C on the acoustic columns, the
// characteristic right-hand side / solution and the coefficients of the forward sweeps.
struct DiagonalCell {
  PreconditionedCharacteristics ch;
  SplitEigenvalues ev;
  double b, c;
  double ct[2][2];  // rows/columns w_4, w_5 of C = T^-1 Gamma_d^-1 N T
  Char6 w;
  double up[4];    // modified upper coefficients of w_0..3 (scalar)
  double up_a[4];  // modified upper 2x2 block of (w_4, w_5), row-major
};

struct AfAdiWork {
  std::vector<LineCell> line[kL];
  LaneLines lanes;
  std::vector<DiagonalCell> dline;
  std::vector<double> sigma;      // viscous coefficient per face of a line (diagonal operator)
  std::vector<double> face_area;  // |S| per face of a line (diagonal operator)
  std::vector<double> theta;      // Theta of N per interior cell (i fastest), once per solve
  void size_line(int len) {
    for (auto& l : line)
      if (int(l.size()) < len) l.resize(len);
    if (int(lanes.e.size()) < len) lanes.e.resize(len);
  }
  void size_diagonal_line(int len) {
    if (int(dline.size()) < len) dline.resize(len);
    if (int(sigma.size()) < len + 1) sigma.resize(len + 1);
    if (int(face_area.size()) < len + 1) face_area.resize(len + 1);
  }
};

namespace {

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
        const double floor =
            pseudo_time_ur_floor(cfg, qc, h * h, vol, cell_pressure_jump(q, i, j, k));
        const double ur =
            cfg.roe.precondition ? reference_velocity(velocity(qc).norm(), cs, floor) : cs;
        theta[c] = weiss_smith_theta(cfg.gas, qc, ur);
      }
}

Mat5 to_mat5(const kernels::Block5& b) {
  Mat5 m;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) m(i, j) = b.a[i][j];
  return m;
}

// Physical boundary term of the diagonal operator for the end cell of a line: the ghost-state
// part of the boundary face's flux Jacobian, A-(Q_g) dQ_g/dQ_i at the end face (-A+(Q_g) dQ_g/dQ_i
// at the start), with the operator's own frozen A-+ = Gamma_d T Lambda-+ T^-1 and viscous
// term of the cell, so that in its characteristic variables it is (Lambda- - V) T^-1 J_g T
// (start: -(Lambda+ + V) T^-1 J_g T). Kept are its diagonal and the block of the two acoustic
// waves (a wall or symmetry plane reflects one into the other: at U = 0 a mirror ghost maps a+
// to -a- and back); the other couplings are dropped (they vanish for a mirror ghost at U = 0).
// (The block operator's face Jacobians, with the Roe dissipation's Ur at the face state, are
// not consistent with the cell's T and made the diagonal negative at walls.)
struct CharBoundary {
  double diag[4] = {0.0, 0.0, 0.0, 0.0};      // rows 0..3: diagonal entries
  double a[2][2] = {{0.0, 0.0}, {0.0, 0.0}};  // the (w_4, w_5) block
};

// Viscous coefficients of a face for the equations of cell dc: thin-layer F_v ~ N_v (Q_R - Q_L)
// (solver/viscous_flux.hpp) in the cell's characteristic variables, with sigma = mu |S|^2/(rho V)
// of the face: mu/rho on the tangential velocity (w_0..2), k (1 + (gamma - 1) b)/(rho c_p) on
// the entropy variable (the temperature diffusivity of Gamma_d^-1 N_v), 4/3 mu/rho on the
// normal velocity w_4 + w_5 (acting as sigma_n [[g4, g4], [g5, g5]] on (w_4, w_5)); the
// couplings through the viscous work and of T into p are dropped.
struct ViscousRow {
  double shear, entropy, normal;
  double g[2];
};
ViscousRow viscous_row(const GasModel& gas, const DiagonalCell& dc, double sigma) {
  return {sigma,
          sigma * (1.0 + (gas.gamma - 1.0) * dc.b) / gas.prandtl,
          sigma * (4.0 / 3.0),
          {dc.ch.acoustic_weight_plus(), dc.ch.acoustic_weight_minus()}};
}

CharBoundary char_boundary(const GasModel& gas, const DiagonalCell& dc, const Mat5& jg,
                           bool end_face, double sigma, double face_area) {
  const ViscousRow vr = viscous_row(gas, dc, sigma);
  const double sgn = end_face ? 1.0 : -1.0;
  Char6 col[6];  // columns of T^-1 J_g T
  for (int v = 0; v < 6; ++v) {
    Char6 e{};
    e[v] = 1.0;
    col[v] = dc.ch.to_characteristic(jg * dc.ch.from_characteristic(e));
  }
  CharBoundary cb;
  for (int v = 0; v < 4; ++v) {
    const double conv = (end_face ? dc.ev.minus[0] : dc.ev.plus[0]) * face_area;
    cb.diag[v] = (sgn * conv - (v < 3 ? vr.shear : vr.entropy)) * col[v][v];
  }
  for (int r = 0; r < 2; ++r) {
    const double conv = (end_face ? dc.ev.minus[1 + r] : dc.ev.plus[1 + r]) * face_area;
    for (int v = 0; v < 2; ++v) {
      const double jn = col[4 + v][4] + col[4 + v][5];  // normal-velocity part of the column
      cb.a[r][v] = sgn * conv * col[4 + v][4 + r] - vr.normal * vr.g[r] * jn;
    }
  }
  return cb;
}

// The diagonal AF-ADI (solver/diagonal_adi.hpp; Pulliam & Chaussee 1981). Each factor of
//   (N + d_i A) N^-1 (N + d_j B) N^-1 (N + d_k C) dQ = -R
// is solved in the characteristic variables of the direction: with Gamma_d the Weiss-Smith
// matrix of the Roe dissipation's Ur in direction d at the cell (the cell-mean area vector and
// grid flux, dissipation_ur_floor with the direction's larger pressure jump),
// A = Gamma_d T Lambda T^-1 and A+- = Gamma_d T Lambda+- T^-1 (the split of the Roe
// dissipation |S| Gamma_d |Gamma_d^-1 A|, the same entropy fix), T frozen per cell, so that
//   N + d J = Gamma_d T (C + d Lambda+-) T^-1,   C = T^-1 Gamma_d^-1 N T,
//   x_d = T (C + d Lambda+-)^-1 T^-1 Gamma_d^-1 N x_{d-1}   (N x_{-1} = -R).
// C is c = c_tau + c_t but for its acoustic 2x2 block (Gamma_d and N/c = G differ only in their
// dp column, a rank-one difference along the acoustic waves), so the time term is exact.
// Per line: four scalar tridiagonal systems (shear, entropy: eigenvalue U) and one 2x2 block
// tridiagonal system (the acoustic pair: C, the viscous normal-velocity term and the boundary
// reflections couple it), first-order upwind lambda+ y_L + lambda- y_R per face plus the
// viscous terms of viscous_row. With one Gamma per direction the factors are consistent for
// any Gamma_d (each factor is N + d J up to the freezing of T and the dropped couplings).
// Boundaries as in the block operator: at interfaces the cell's own contributions stay on the
// diagonal (the neighbour's update is taken as zero); at physical boundaries the ghost-state
// Jacobian term enters through char_boundary.
void solve_diagonal(const FlowConfig& cfg, double a0, const mesh::BlockMetrics& m,
                    const GridMotion& gm, const BoundaryMap& bmap, const mesh::CellView& q,
                    const mesh::CellView& dtau, const mesh::CellView& dq, AfAdiWork& w) {
  const mesh::Ijk& n = m.cells;
  const GasModel& gas = cfg.gas;
  const bool viscous = cfg.viscous && cfg.implicit_viscous;
  for (int d = 0; d < 3; ++d) {
    const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2;
    const int len = n[d];
    w.size_diagonal_line(len);
    std::vector<DiagonalCell>& line = w.dline;
    double* sigma = w.sigma.data();
    double* face_area = w.face_area.data();
    const long s = q.stride(d);
    const long ts[3] = {1, long(n[0]), long(n[0]) * n[1]};  // strides of w.theta
    for (int c1 = 0; c1 < n[t1]; ++c1)
      for (int c0 = 0; c0 < n[t0]; ++c0) {
        mesh::Ijk c{0, 0, 0};
        c[t0] = c0;
        c[t1] = c1;
        const long th0 = c0 * ts[t0] + c1 * ts[t1];
        // Faces 0..len: sigma = mu |S|^2 / (rho V) at the face state and the mean volume.
        for (int f = 0; f <= len; ++f) {
          if (!viscous) {
            sigma[f] = 0.0;
            continue;
          }
          c[d] = f;
          const long cr = q.cell(c[0], c[1], c[2]), cl = cr - s;
          const Vec5 qf = 0.5 * (CMap5(q.data + cl * 5) + CMap5(q.data + cr * 5));
          const Eigen::Map<const Vec3> S(m.face(d, c[0], c[1], c[2]));
          const double vol = 0.5 * (m.volume.raw()[cl] + m.volume.raw()[cr]);
          sigma[f] = viscosity(gas, qf[kT]) * S.squaredNorm() / (density(gas, qf) * vol);
        }
        for (int f = 0; f <= len; ++f) {
          c[d] = f;
          face_area[f] = Eigen::Map<const Vec3>(m.face(d, c[0], c[1], c[2])).norm();
        }
        // Cells: characteristics, time term C and right-hand side T^-1 Gamma_d^-1 N x.
        c[d] = 0;
        Vec3 s_lo = Eigen::Map<const Vec3>(m.face(d, c[0], c[1], c[2]));
        double vgn_lo = face_vgn(gm, m, d, c[0], c[1], c[2]);
        for (int t = 0; t < len; ++t) {
          c[d] = t + 1;
          const Vec3 s_hi = Eigen::Map<const Vec3>(m.face(d, c[0], c[1], c[2]));
          const double vgn_hi = face_vgn(gm, m, d, c[0], c[1], c[2]);
          c[d] = t;
          DiagonalCell& dc = line[t];
          const CMap5 qc(q(c[0], c[1], c[2]));
          const double vol = m.volume(c[0], c[1], c[2], 0);
          const double c_tau = vol / dtau(c[0], c[1], c[2], 0);
          const double c_t = a0 > 0.0 ? a0 * vol / cfg.dt : 0.0;
          dc.c = c_tau + c_t;
          const double b_n = dual_time_ur_ratio(gas, qc, w.theta[th0 + t * ts[d]], c_tau, c_t);
          const Vec3 sm = 0.5 * (s_lo + s_hi);
          const double area = sm.norm();
          const Vec3 nm = sm / area;
          const double U = velocity(qc).dot(nm) - 0.5 * (vgn_lo + vgn_hi) / area;
          const long cc = q.cell(c[0], c[1], c[2]);
          const double dp = std::max(std::abs(q.data[(cc + s) * 5] - qc[kP]),
                                     std::abs(qc[kP] - q.data[(cc - s) * 5]));
          const double ur_d = face_reference_velocity(
              gas, qc, U, dissipation_ur_floor(cfg, qc, area, vol, dp), cfg.roe.precondition);
          dc.b = std::min(1.0, ur_d * ur_d / sound_speed_squared(gas, qc[kT]));
          dc.ch = PreconditionedCharacteristics(gas, qc, nm, U, dc.b);
          dc.ev =
              split_eigenvalues(dc.ch, 1.0, cfg.roe.entropy_fix, cfg.roe.entropy_fix_convective);
          // Gamma_d^-1 G x = x + kappa x_p (1, 0, 0, 0, phi), kappa = b_d/b' - 1 (Gamma_b =
          // dW/dQ (I + (1/b - 1) e_phi e_p^T), e_phi = (1, 0, 0, 0, phi)): C = c (I + kappa
          // T^-1 e_phi e_p^T T) with T^-1 e_phi = (0, 0, 0, 0, 1, -1)/(2 rho c') and e_p^T T =
          // rho (0, 0, 0, 0, l+ - U, l- - U), so C is c I but for its acoustic 2x2 block.
          const double kappa = dc.b / b_n - 1.0;
          const double lu[2] = {dc.ch.plus() - U, dc.ch.minus() - U};
          const double k2 = kappa / (dc.ch.plus() - dc.ch.minus());  // 2 c' = l+ - l-
          for (int r = 0; r < 2; ++r)
            for (int v = 0; v < 2; ++v)
              dc.ct[r][v] = dc.c * ((r == v ? 1.0 : 0.0) + (r == 0 ? k2 : -k2) * lu[v]);
          const CMap5 x(dq(c[0], c[1], c[2]));
          if (d == 0) {
            dc.w = dc.ch.to_characteristic(weiss_smith_solve_ratio(gas, qc, dc.b, x));
          } else {
            Vec5 y = dc.c * x;
            y[kP] += kappa * y[kP];
            y[kT] += kappa * dc.c * x[kP] * dc.ch.phi();
            dc.w = dc.ch.to_characteristic(y);
          }
          s_lo = s_hi;
          vgn_lo = vgn_hi;
        }
        // Physical boundaries at the two ends of the line.
        CharBoundary ends[2];
        for (int e = 0; e < 2; ++e) {
          const int f = e == 0 ? 0 : len;
          const mesh::Face face = mesh::make_face(d, f == len);
          const Beyond kind = bmap.at(face, c0, c1);
          if (kind == Beyond::Interface) continue;
          c[d] = f;
          const long cr = q.cell(c[0], c[1], c[2]), cl = cr - s;
          const double vol = 0.5 * (m.volume.raw()[cl] + m.volume.raw()[cr]);
          const BoundaryFace bf = boundary_face(m, gm, face, c);
          const Vec5 qi = CMap5(q.data + (f == 0 ? cr : cl) * 5);
          const Mat5 jg = ghost_state_jacobian(cfg, kind, qi, bf,
                                               boundary_ur_floor(cfg, qi, bf.S_out.norm(), vol));
          ends[e] =
              char_boundary(gas, line[f == 0 ? 0 : len - 1], jg, f == len, sigma[f], face_area[f]);
        }
        auto end_terms = [&](int t, CharBoundary& extra) {
          for (int e = 0; e < 2; ++e)
            if ((e == 0 && t == 0) || (e == 1 && t == len - 1)) {
              for (int v = 0; v < 4; ++v) extra.diag[v] += ends[e].diag[v];
              for (int r = 0; r < 2; ++r)
                for (int v = 0; v < 2; ++v) extra.a[r][v] += ends[e].a[r][v];
            }
        };
        // Acoustic pair: 2x2 block Thomas algorithm. Cell t:
        // (C + Lambda+_t - Lambda-_t + V_lo + V_hi + ends) y_t - (Lambda+_t-1 + V_lo) y_t-1
        // + (Lambda-_t+1 - V_hi) y_t+1 = w_t.
        // Cell t of the line, its neighbours (null beyond the ends) and its boundary terms.
        struct Around {
          DiagonalCell& dc;
          const DiagonalCell *prev, *next;
          CharBoundary extra;
        };
        auto around = [&](int t) {
          Around a{line[t], t > 0 ? &line[t - 1] : nullptr, t + 1 < len ? &line[t + 1] : nullptr,
                   CharBoundary{}};
          end_terms(t, a.extra);
          return a;
        };
        for (int t = 0; t < len; ++t) {
          auto [dc, prev, next, extra] = around(t);
          const ViscousRow lo = viscous_row(gas, dc, sigma[t]);
          const double a_lo = face_area[t], a_hi = face_area[t + 1];
          const double vn_lo = lo.normal, vn_hi = (4.0 / 3.0) * sigma[t + 1];
          double a[2][2], low[2][2], up[2][2];
          for (int r = 0; r < 2; ++r)
            for (int v = 0; v < 2; ++v) {
              const double dg = r == v ? 1.0 : 0.0;
              a[r][v] = dc.ct[r][v] + dg * (dc.ev.plus[1 + r] * a_hi - dc.ev.minus[1 + r] * a_lo) +
                        (vn_lo + vn_hi) * lo.g[r] + extra.a[r][v];
              low[r][v] = -(dg * (prev ? prev->ev.plus[1 + r] * a_lo : 0.0) + vn_lo * lo.g[r]);
              up[r][v] = dg * (next ? next->ev.minus[1 + r] * a_hi : 0.0) - vn_hi * lo.g[r];
            }
          double r0 = dc.w[4], r1 = dc.w[5];
          if (prev) {
            const double* pu = prev->up_a;  // row-major 2x2
            for (int r = 0; r < 2; ++r) {
              a[r][0] -= low[r][0] * pu[0] + low[r][1] * pu[2];
              a[r][1] -= low[r][0] * pu[1] + low[r][1] * pu[3];
            }
            const double p0 = prev->w[4], p1 = prev->w[5];
            r0 -= low[0][0] * p0 + low[0][1] * p1;
            r1 -= low[1][0] * p0 + low[1][1] * p1;
          }
          const double det = 1.0 / (a[0][0] * a[1][1] - a[0][1] * a[1][0]);
          const double i00 = a[1][1] * det, i01 = -a[0][1] * det, i10 = -a[1][0] * det,
                       i11 = a[0][0] * det;
          dc.up_a[0] = i00 * up[0][0] + i01 * up[1][0];
          dc.up_a[1] = i00 * up[0][1] + i01 * up[1][1];
          dc.up_a[2] = i10 * up[0][0] + i11 * up[1][0];
          dc.up_a[3] = i10 * up[0][1] + i11 * up[1][1];
          dc.w[4] = i00 * r0 + i01 * r1;
          dc.w[5] = i10 * r0 + i11 * r1;
        }
        for (int t = len - 2; t >= 0; --t) {
          DiagonalCell& dc = line[t];
          const double x4 = line[t + 1].w[4], x5 = line[t + 1].w[5];
          dc.w[4] -= dc.up_a[0] * x4 + dc.up_a[1] * x5;
          dc.w[5] -= dc.up_a[2] * x4 + dc.up_a[3] * x5;
        }
        // Shear (w_0..2) and entropy (w_3): scalar Thomas algorithm.
        for (int t = 0; t < len; ++t) {
          auto [dc, prev, next, extra] = around(t);
          const ViscousRow lo = viscous_row(gas, dc, sigma[t]),
                           hi = viscous_row(gas, dc, sigma[t + 1]);
          const double a_lo = face_area[t], a_hi = face_area[t + 1];
          for (int v = 0; v < 4; ++v) {
            const double s_lo = v < 3 ? lo.shear : lo.entropy, s_hi = v < 3 ? hi.shear : hi.entropy;
            double diag =
                dc.c + dc.ev.plus[0] * a_hi - dc.ev.minus[0] * a_lo + s_lo + s_hi + extra.diag[v];
            double r = dc.w[v];
            if (prev) {
              const double lower = -(prev->ev.plus[0] * a_lo + s_lo);
              diag -= lower * prev->up[v];
              r -= lower * prev->w[v];
            }
            const double inv = 1.0 / diag;
            dc.up[v] = next ? (next->ev.minus[0] * a_hi - s_hi) * inv : 0.0;
            dc.w[v] = r * inv;
          }
        }
        for (int t = len - 2; t >= 0; --t)
          for (int v = 0; v < 4; ++v) line[t].w[v] -= line[t].up[v] * line[t + 1].w[v];
        for (int t = 0; t < len; ++t) {
          c[d] = t;
          Map5(dq(c[0], c[1], c[2])) = line[t].ch.from_characteristic(line[t].w);
        }
      }
  }
}

// What the lines of one direction share.
struct BlockSweep {
  const FlowConfig& cfg;
  const kernels::Constants& kc;
  double a0;
  const mesh::BlockMetrics& m;
  const GridMotion& gm;
  const BoundaryMap& bmap;
  const mesh::CellView &q, &dtau, &dq;
  int d;
  bool last;  // the last factor of FlowConfig::sweep_order
};

// One line of a group, cells c[d] = 0..len-1 (c: the line's other two indices): its cells' N,
// states and right-hand sides (prepare_line).
struct BlockLine {
  mesh::Ijk c{};
  const double* theta = nullptr;  // Theta of the line's first cell
  long theta_stride = 0;
  LineCell* line;
};

// The cells of the line: state, N and right-hand side.
void prepare_line(const BlockSweep& bs, BlockLine& bl) {
  const mesh::BlockMetrics& m = bs.m;
  const int d = bs.d;
  mesh::Ijk c = bl.c;
  for (int t = 0; t < m.cells[d]; ++t) {
    c[d] = t;
    const double vol = m.volume(c[0], c[1], c[2], 0);
    LineCell& lc = bl.line[t];
    const double* qc = bs.q(c[0], c[1], c[2]);
    lc.state = kernels::cell_state(bs.kc, qc);
    kernels::pseudo_time_matrix(bs.kc, lc.state, bl.theta[t * bl.theta_stride],
                                vol / bs.dtau(c[0], c[1], c[2], 0),
                                bs.a0 > 0.0 ? bs.a0 * vol / bs.cfg.dt : 0.0, lc.n);
    const double* r = bs.dq(c[0], c[1], c[2]);
    for (int v = 0; v < 5; ++v) lc.rhs[v] = r[v];
    if (d > 0) {
      // Lines across i: the next lines (i + 1, ...) continue in the cache lines after these,
      // one page or more away from the next cell of this line, where the hardware prefetchers
      // do not look. Fetch them now (the same arrays as this line reads, one line ahead).
      __builtin_prefetch(qc + 8);
      __builtin_prefetch(r + 8);
      __builtin_prefetch(m.volume.raw().data() + bs.q.cell(c[0], c[1], c[2]) + 8);
      __builtin_prefetch(bs.dtau(c[0], c[1], c[2]) + 8);
      __builtin_prefetch(bl.theta + t * bl.theta_stride + 8);
      __builtin_prefetch(m.face(d, c[0], c[1], c[2]) + 8);
      if (bs.gm.moving()) __builtin_prefetch(&bs.gm.vgn[d][m.face_index(d, c[0], c[1], c[2])] + 8);
    }
  }
}

// The face f = 0..len of a line (between cells f-1 and f): its left and right cells in q, S,
// the grid flux and the mean volume.
struct LineFace {
  long cl, cr;
  const double* S;
  double vgn, vol;
};
LineFace line_face(const BlockSweep& bs, const BlockLine& bl, int f) {
  const mesh::BlockMetrics& m = bs.m;
  mesh::Ijk c = bl.c;
  c[bs.d] = f;
  const long cr = bs.q.cell(c[0], c[1], c[2]), cl = cr - bs.q.stride(bs.d);
  return {cl, cr, m.face(bs.d, c[0], c[1], c[2]), face_vgn(bs.gm, m, bs.d, c[0], c[1], c[2]),
          0.5 * (m.volume.raw()[cl] + m.volume.raw()[cr])};
}

// A block boundary face f = 0 or len of a line: J_L, J_R with the ghost-side cell's state
// (computed here, not kept) and g, the ghost state's coupling back to the interior cell, to be
// added to its diagonal block: -J_L dQ_g/dQ_i at f = 0, +J_R dQ_g/dQ_i at f = len (zero at
// interfaces, which are explicit). With FlowConfig::impermeable_walls a wall face's mass flux is
// zero in the residual, so its mass rows of J_L, J_R are zero too.
void end_face(const BlockSweep& bs, const BlockLine& bl, int f, kernels::Block5& jl,
              kernels::Block5& jr, kernels::Block5& g) {
  const int d = bs.d, len = bs.m.cells[d];
  const bool viscous = bs.cfg.viscous && bs.cfg.implicit_viscous;
  const LineFace lf = line_face(bs, bl, f);
  const double *ql = bs.q.data + lf.cl * 5, *qr = bs.q.data + lf.cr * 5;
  const kernels::CellState gs = kernels::cell_state(bs.kc, f == 0 ? ql : qr);
  if (f == 0)
    kernels::face_jacobians(bs.kc, bs.cfg, ql, qr, gs, bl.line[0].state, lf.S, lf.vgn, lf.vol,
                            viscous, jl, jr);
  else
    kernels::face_jacobians(bs.kc, bs.cfg, ql, qr, bl.line[len - 1].state, gs, lf.S, lf.vgn, lf.vol,
                            viscous, jl, jr);
  const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2;
  const mesh::Face face = mesh::make_face(d, f == len);
  const Beyond kind = bs.bmap.at(face, bl.c[t0], bl.c[t1]);
  if (bs.cfg.impermeable_walls && is_wall(kind))
    for (int j = 0; j < 5; ++j) jl.a[kRho][j] = jr.a[kRho][j] = 0.0;  // zero mass flux
  g = kernels::Block5{};
  if (kind == Beyond::Interface) return;
  mesh::Ijk c = bl.c;
  c[d] = f;
  const BoundaryFace bf = solver::boundary_face(bs.m, bs.gm, face, c);
  const Vec5 qi = CMap5(f == 0 ? qr : ql);
  const Mat5 jg = ghost_state_jacobian(bs.cfg, kind, qi, bf,
                                       boundary_ur_floor(bs.cfg, qi, bf.S_out.norm(), lf.vol));
  const Mat5 t = f == 0 ? Mat5(-(to_mat5(jl) * jg)) : Mat5(to_mat5(jr) * jg);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) g.a[i][j] = t(i, j);
}

// The lane rows of the group (solver/block5_lanes.hpp, float; lanes.row.a[i][j] is one packet).
// Starts the row of cell t of every lane: D = N_t - J_R, r = the cell's right-hand side; src[l]
// is the line of lane l, jr the J_R of the face before the cell.
void start_lane_row(LaneLines& lanes, const BlockLine* lines, const int* src, int t,
                    const kernels::v4f (&jr)[5][5]) {
  auto& a = lanes.row.a;
  const LineCell* lc[kL];
  for (int l = 0; l < kL; ++l) lc[l] = &lines[src[l]].line[t];
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j)
      kernels::pstore(a[i][j], kernels::pack4([&](int l) { return lc[l]->n.a[i][j]; }) - jr[i][j]);
    kernels::pstore(a[i][5], kernels::pack4([&](int l) { return lc[l]->rhs[i]; }));
  }
}
// Completes the rows of the lanes with J_L of their right face (diagonal) and J_R (upper).
void finish_lane_row(LaneLines& lanes, const kernels::v4f (&jl)[5][5],
                     const kernels::v4f (&jr)[5][5]) {
  auto& a = lanes.row.a;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      kernels::pstore(a[i][j], kernels::pload(a[i][j]) + jl[i][j]);
      kernels::pstore(a[i][6 + j], jr[i][j]);
    }
}
// The lower block of the next row: J_L of the face before it.
void copy_lower(LaneLines& lanes, const kernels::v4f (&jl)[5][5]) {
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) kernels::pstore(lanes.lower.a[i][j], jl[i][j]);
}
// Lane-packed copy of a double block per lane (b[l] for lane l).
void pack_blocks(const kernels::Block5* b, const int* src, kernels::v4f (&out)[5][5]) {
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      out[i][j] = kernels::pack4([&](int l) { return b[src[l]].a[i][j]; });
}

// dq <- N x for the next factor, x itself after the last, for the line in lane w.
void store_solution(const BlockSweep& bs, const BlockLine& bl, const LaneLines& lanes, int w) {
  mesh::Ijk c = bl.c;
  for (int t = 0; t < bs.m.cells[bs.d]; ++t) {
    c[bs.d] = t;
    const block5::LaneEliminatedT<Real>& e = lanes.e[t];
    double* out = bs.dq(c[0], c[1], c[2]);
    for (int i = 0; i < 5; ++i) {
      if (bs.last) {
        out[i] = e.e[i][5][w];
        continue;
      }
      double y = 0.0;
      for (int j = 0; j < 5; ++j) y += bl.line[t].n.a[i][j] * double(e.e[j][5][w]);
      out[i] = y;
    }
  }
}

// The block operator: the three factors in turn, kL neighbouring lines (c0,
// c0 + 1, ...) at a time, each group assembled face by face and solved by the block Thomas
// algorithm (Pulliam & Chaussee 1981): the forward sweep eliminates cell f-1 of all lanes as
// soon as face f completed their block rows (Schur update with the lower block, elimination
// of the diagonal block), then the back substitution x_t = y_t - (D^-1 U)_t x_{t+1}.
void solve_block(const FlowConfig& cfg, double a0, const mesh::BlockMetrics& m,
                 const GridMotion& gm, const BoundaryMap& bmap, const mesh::CellView& q,
                 const mesh::CellView& dtau, const mesh::CellView& dq, AfAdiWork& w) {
  const mesh::Ijk& n = m.cells;
  const kernels::Constants kc(cfg);
  const kernels::LaneConstants lk(kc, cfg.roe);
  const bool viscous = cfg.viscous && cfg.implicit_viscous;
  LaneLines& lanes = w.lanes;
  const auto& order = cfg.sweep_order;  // a permutation of the three directions
  FLAPWING_ASSERT(order[0] != order[1] && order[1] != order[2] && order[0] != order[2] &&
                  std::min({order[0], order[1], order[2]}) == 0 &&
                  std::max({order[0], order[1], order[2]}) == 2);
  for (int sweep = 0; sweep < 3; ++sweep) {
    const int d = order[sweep];
    const BlockSweep bs{cfg, kc, a0, m, gm, bmap, q, dtau, dq, d, sweep == 2};
    const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2, len = n[d];
    w.size_line(len);
    const long ts[3] = {1, long(n[0]), long(n[0]) * n[1]};  // strides of w.theta
    for (int c1 = 0; c1 < n[t1]; ++c1)
      for (int c0 = 0; c0 < n[t0]; c0 += kL) {
        const int count = std::min(kL, n[t0] - c0);
        BlockLine lines[kL];
        for (int l = 0; l < count; ++l) {
          lines[l].c = {0, 0, 0};
          lines[l].c[t0] = c0 + l;
          lines[l].c[t1] = c1;
          lines[l].theta = w.theta.data() + (c0 + l) * ts[t0] + c1 * ts[t1];
          lines[l].theta_stride = ts[d];
          lines[l].line = w.line[l].data();
          prepare_line(bs, lines[l]);
        }
        int src[kL];  // the line of each lane (a group short of lines repeats its last)
        for (int l = 0; l < kL; ++l) src[l] = std::min(l, count - 1);
        kernels::v4f jl[5][5], jr[5][5];
        for (int f = 0; f <= len; ++f) {
          if (f == 0 || f == len) {
            kernels::Block5 bjl[kL], bjr[kL], bg[kL];
            for (int l = 0; l < count; ++l) end_face(bs, lines[l], f, bjl[l], bjr[l], bg[l]);
            kernels::v4f g[5][5];
            pack_blocks(bjl, src, jl);
            pack_blocks(bjr, src, jr);
            pack_blocks(bg, src, g);
            if (f == 0) {
              start_lane_row(lanes, lines, src, 0, jr);
            } else {
              const kernels::v4f zero[5][5] = {};
              finish_lane_row(lanes, jl, zero);
            }
            for (int i = 0; i < 5; ++i)
              for (int j = 0; j < 5; ++j)
                kernels::pstore(lanes.row.a[i][j], kernels::pload(lanes.row.a[i][j]) + g[i][j]);
          } else {
            const double *ql[kL], *qr[kL], *S[kL];
            const kernels::CellState *sl[kL], *sr[kL];
            double vgn[kL], vol[kL];
            for (int l = 0; l < kL; ++l) {
              const BlockLine& bl = lines[src[l]];
              const LineFace lf = line_face(bs, bl, f);
              ql[l] = q.data + lf.cl * 5;
              qr[l] = q.data + lf.cr * 5;
              S[l] = lf.S;
              vgn[l] = lf.vgn;
              vol[l] = lf.vol;
              sl[l] = &bl.line[f - 1].state;
              sr[l] = &bl.line[f].state;
            }
            kernels::FaceLanes in;
            kernels::set_faces(in, kc, ql, qr, sl, sr, S, vgn, vol);
            kernels::face_jacobians(lk, cfg, in, viscous, jl, jr);
            finish_lane_row(lanes, jl, jr);
          }
          if (f == 0) {
            copy_lower(lanes, jl);
            continue;
          }
          if (f > 1) block5::schur_update(lanes.row, lanes.lower, lanes.e[f - 2]);
          block5::eliminate_row_or_pivot(lanes.row, lanes.e[f - 1]);
          if (f == len) break;
          copy_lower(lanes, jl);
          start_lane_row(lanes, lines, src, f, jr);
        }
        for (int t = len - 2; t >= 0; --t) block5::back_substitute(lanes.e[t], lanes.e[t + 1]);
        for (int l = 0; l < count; ++l) store_solution(bs, lines[l], lanes, l);
      }
  }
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
  if (cfg.implicit == ImplicitOperator::Diagonal) {
    solve_diagonal(cfg, a0, m, gm, bmap, q, dtau, dq, w);
    return;
  }
  solve_block(cfg, a0, m, gm, bmap, q, dtau, dq, w);
}

}  // namespace flapwing::solver

#include "solver/residual.hpp"

#include <algorithm>
#include <cmath>

#include "solver/face_gradient.hpp"
#include "solver/viscous_flux.hpp"

namespace flapwing::solver {

namespace {

using CMap5 = Eigen::Map<const Vec5>;
using Map5 = Eigen::Map<Vec5>;

// Cell index offsets along direction d.
inline mesh::Ijk step(int d) {
  mesh::Ijk s{0, 0, 0};
  s[d] = 1;
  return s;
}

// Calls fn(i, j, k) for every face of direction d: index along d in [0, n_d], others cells.
template <class Fn>
void for_each_face(const mesh::Ijk& cells, int d, Fn&& fn) {
  const int n0 = cells[0] + (d == 0), n1 = cells[1] + (d == 1), n2 = cells[2] + (d == 2);
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) fn(i, j, k);
}

inline bool physical(const Vec5& q) { return q[kP] > 0.0 && q[kT] > 0.0; }

}  // namespace

double cell_pressure_jump(const mesh::CellView& q, int i, int j, int k) {
  const long c = q.cell(i, j, k);
  const double p = q.data[5 * c];
  double jump = 0.0;
  for (int d = 0; d < 3; ++d) {
    const long s = q.stride(d);
    jump = std::max({jump, std::abs(q.data[5 * (c + s)] - p), std::abs(q.data[5 * (c - s)] - p)});
  }
  return jump;
}

namespace {
double inviscid_ur_floor(const FlowConfig& cfg, const Vec5& q, double dp) {
  return std::max(cfg.ur_epsilon, std::sqrt(std::abs(dp) / density(cfg.gas, q)));
}
double steady_ur_floor(const FlowConfig& cfg, const Vec5& q, double area, double volume,
                       double dp) {
  double floor = inviscid_ur_floor(cfg, q, dp);
  if (cfg.viscous) {
    const double nu = viscosity(cfg.gas, q[kT]) / density(cfg.gas, q);
    floor = std::max(floor, nu * area / volume);  // nu / dx with dx = V / |S|
  }
  return floor;
}
}  // namespace

double dissipation_ur_floor(const FlowConfig& cfg, const Vec5& q, double area, double volume,
                            double dp) {
  switch (cfg.dissipation_floors) {
    case DissipationFloors::Inviscid: return inviscid_ur_floor(cfg, q, dp);
    case DissipationFloors::Steady: return steady_ur_floor(cfg, q, area, volume, dp);
    case DissipationFloors::Preconditioner: break;
  }
  return face_ur_floor(cfg, q, area, volume, dp);
}

double face_ur_floor(const FlowConfig& cfg, const Vec5& q, double area, double volume,
                     double dp) {
  double floor = steady_ur_floor(cfg, q, area, volume, dp);
  if (cfg.unsteady && cfg.dt > 0.0) floor = std::max(floor, 1.0 / (M_PI * cfg.dt));
  return floor;
}

void inviscid_residual(const FlowConfig& cfg, const mesh::BlockMetrics& m, const GridMotion& gm,
                       const mesh::CellView& q, const mesh::CellView& res) {
  const mesh::Ijk& n = m.cells;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) Map5(res(i, j, k)).setZero();
  const PreconditionedRoe roe(cfg.gas, cfg.roe);
  for (int d = 0; d < 3; ++d) {
    const long s = q.stride(d);
    const mesh::Ijk e = step(d);
    for_each_face(n, d, [&](int i, int j, int k) {
      const long cr = q.cell(i, j, k), cl = cr - s;
      const CMap5 q0(q.data + cl * 5), q1(q.data + cr * 5);
      Vec5 qL = q0, qR = q1;
      if (cfg.second_order) {
        const auto lr = muscl(CMap5(q.data + (cl - s) * 5), q0, q1, CMap5(q.data + (cr + s) * 5),
                              cfg.muscl);
        if (physical(lr.first) && physical(lr.second)) {
          qL = lr.first;
          qR = lr.second;
        }
      }
      const Eigen::Map<const Vec3> S(m.face(d, i, j, k));
      const double area = S.norm();
      const double vol = 0.5 * (m.volume.raw()[cl] + m.volume.raw()[cr]);
      const double floor =
          dissipation_ur_floor(cfg, 0.5 * (q0 + q1), area, vol, q1[kP] - q0[kP]);
      const Vec5 f = roe.flux(qL, qR, S, face_vgn(gm, m, d, i, j, k), floor);
      const int t = (d == 0 ? i : (d == 1 ? j : k));
      if (t > 0) Map5(res(i - e[0], j - e[1], k - e[2])) += f;
      if (t < n[d]) Map5(res(i, j, k)) -= f;
    });
  }
}

void cell_gradients(const mesh::BlockMetrics& m, const mesh::CellView& q,
                    const mesh::CellView& grad) {
  const mesh::Ijk& n = m.cells;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        double* g = grad(i, j, k);
        for (int c = 0; c < kNumGradients; ++c) g[c] = 0.0;
      }
  for (int d = 0; d < 3; ++d) {
    const mesh::Ijk e = step(d);
    const long s = q.stride(d);
    for_each_face(n, d, [&](int i, int j, int k) {
      const long cr = q.cell(i, j, k), cl = cr - s;
      const double* S = m.face(d, i, j, k);
      double f[kNumGradients];
      for (int v = 0; v < 4; ++v) {
        const double qf = 0.5 * (q.data[cl * 5 + 1 + v] + q.data[cr * 5 + 1 + v]);
        for (int x = 0; x < 3; ++x) f[3 * v + x] = qf * S[x];
      }
      const int t = (d == 0 ? i : (d == 1 ? j : k));
      if (t > 0) {
        double* g = grad(i - e[0], j - e[1], k - e[2]);
        for (int c = 0; c < kNumGradients; ++c) g[c] += f[c];
      }
      if (t < n[d]) {
        double* g = grad(i, j, k);
        for (int c = 0; c < kNumGradients; ++c) g[c] -= f[c];
      }
    });
  }
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const double inv = 1.0 / m.volume(i, j, k, 0);
        double* g = grad(i, j, k);
        for (int c = 0; c < kNumGradients; ++c) g[c] *= inv;
      }
}

PrimitiveGradient face_gradient(const mesh::BlockMetrics& m, const mesh::CellView& q,
                                const mesh::CellView& grad, long cl, long cr) {
  const double* xc = m.centre.raw().data();
  PrimitiveGradient gl, gr;
  for (int v = 0; v < 4; ++v) {
    gl[v] = Eigen::Map<const Vec3>(grad.data + cl * kNumGradients + 3 * v);
    gr[v] = Eigen::Map<const Vec3>(grad.data + cr * kNumGradients + 3 * v);
  }
  const Vec3 dr(xc[3 * cr] - xc[3 * cl], xc[3 * cr + 1] - xc[3 * cl + 1],
                xc[3 * cr + 2] - xc[3 * cl + 2]);
  return corrected_face_gradient(gl, gr, CMap5(q.data + cl * 5), CMap5(q.data + cr * 5), dr);
}

void viscous_residual(const FlowConfig& cfg, const mesh::BlockMetrics& m,
                      const mesh::CellView& q, const mesh::CellView& grad,
                      const mesh::CellView& res) {
  const mesh::Ijk& n = m.cells;
  for (int d = 0; d < 3; ++d) {
    const mesh::Ijk e = step(d);
    const long s = q.stride(d);
    for_each_face(n, d, [&](int i, int j, int k) {
      const long cr = q.cell(i, j, k), cl = cr - s;
      const PrimitiveGradient g = face_gradient(m, q, grad, cl, cr);
      const Eigen::Map<const Vec3> S(m.face(d, i, j, k));
      const Vec5 fv =
          viscous_flux(cfg.gas, 0.5 * (CMap5(q.data + cl * 5) + CMap5(q.data + cr * 5)), g, S);
      const int tt = (d == 0 ? i : (d == 1 ? j : k));
      if (tt > 0) Map5(res(i - e[0], j - e[1], k - e[2])) -= fv;
      if (tt < n[d]) Map5(res(i, j, k)) += fv;
    });
  }
}

void volume_times_conservative(const FlowConfig& cfg, const mesh::BlockMetrics& m,
                               const mesh::CellView& q, const mesh::CellView& vw) {
  const mesh::Ijk& n = m.cells;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        Map5(vw(i, j, k)) = m.volume(i, j, k, 0) * to_conservative(cfg.gas, CMap5(q(i, j, k)));
}

void time_residual(const FlowConfig& cfg, TimeLevels levels, const mesh::BlockMetrics& m,
                   const mesh::CellView& q, const mesh::CellView& vw_n,
                   const mesh::CellView& vw_nm1, const mesh::CellView& res) {
  if (levels == TimeLevels::Steady) return;
  const mesh::Ijk& n = m.cells;
  const double dt = cfg.dt;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const Vec5 vw = m.volume(i, j, k, 0) * to_conservative(cfg.gas, CMap5(q(i, j, k)));
        if (levels == TimeLevels::Bdf1)
          Map5(res(i, j, k)) += (vw - CMap5(vw_n(i, j, k))) / dt;
        else
          Map5(res(i, j, k)) +=
              (3.0 * vw - 4.0 * CMap5(vw_n(i, j, k)) + CMap5(vw_nm1(i, j, k))) / (2.0 * dt);
      }
}

void local_time_steps(const FlowConfig& cfg, const mesh::BlockMetrics& m, const GridMotion& gm,
                      const mesh::CellView& q, const mesh::CellView& dtau) {
  const mesh::Ijk& n = m.cells;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const CMap5 qc(q(i, j, k));
        const double vol = m.volume(i, j, k, 0);
        const double dp = cell_pressure_jump(q, i, j, k);
        double lambda = 0.0;
        for (int d = 0; d < 3; ++d) {
          mesh::Ijk hi{i, j, k};
          hi[d] += 1;
          const Eigen::Map<const Vec3> s0(m.face(d, i, j, k)), s1(m.face(d, hi[0], hi[1], hi[2]));
          const Vec3 S = 0.5 * (s0 + s1);
          const double vgn =
              0.5 * (face_vgn(gm, m, d, i, j, k) + face_vgn(gm, m, d, hi[0], hi[1], hi[2]));
          const double area = S.norm();
          const double u_rel = velocity(qc).dot(S) / area - vgn / area;
          const double ur = face_reference_velocity(cfg.gas, qc, u_rel,
                                                    face_ur_floor(cfg, qc, area, vol, dp),
                                                    cfg.roe.precondition);
          lambda += preconditioned_spectral_radius(cfg.gas, qc, S, vgn, ur);
          if (cfg.viscous) lambda += viscous_spectral_radius(cfg.gas, qc, S, vol);
        }
        dtau(i, j, k, 0) = cfg.cfl * vol / lambda;
      }
}

}  // namespace flapwing::solver

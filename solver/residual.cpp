#include "solver/residual.hpp"

#include <algorithm>
#include <cmath>

#include "solver/boundary.hpp"
#include "solver/face_gradient.hpp"
#include "solver/residual_kernels.hpp"
#include "solver/viscous_flux.hpp"

namespace flapwing::solver {

namespace {

using CMap5 = Eigen::Map<const Vec5>;
using Map5 = Eigen::Map<Vec5>;

// Calls fn(d, i, j, k) for every face (direction d: index along d in [0, n_d], others cells),
// plane by plane in k: the faces of directions 0 and 1 in cell plane k, then the direction-2
// faces between planes k-1 and k. Every cell still receives its faces in the order of separate
// sweeps per direction (low and high face of direction 0, then 1, then 2), so accumulated sums
// are unchanged, while the planes a face reads stay in cache for all three directions.
// start(k) is called first for every cell plane k (e.g. to clear it: no face of an earlier
// plane touches it), done(k) once the faces of plane k are complete.
template <class Start, class Done, class Fn>
void for_each_face_by_plane(const mesh::Ijk& n, Start&& start, Done&& done, Fn&& fn) {
  for (int k = 0; k <= n[2]; ++k) {
    if (k < n[2]) {
      start(k);
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i <= n[0]; ++i) fn(0, i, j, k);
      for (int j = 0; j <= n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) fn(1, i, j, k);
    }
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) fn(2, i, j, k);
    if (k > 0) done(k - 1);  // its last faces were the direction-2 faces just done
  }
}

inline bool physical(const Vec5& q) {
  return q[kP] > 0.0 && q[kT] > 0.0;
}

void no_plane(int) {}

// Adds the physical time derivative of V W (BDF1 or BDF2; eq. (1) first term) to plane k.
void time_residual_plane(const kernels::Constants& kc, TimeLevels levels, double dt,
                         const mesh::BlockMetrics& m, const mesh::CellView& q,
                         const mesh::CellView& vw_n, const mesh::CellView& vw_nm1,
                         const mesh::CellView& res, int k) {
  const mesh::Ijk& n = m.cells;
  const bool bdf1 = levels == TimeLevels::Bdf1;
  const double inv_dt = (bdf1 ? 1.0 : 0.5) / dt;
  for (int j = 0; j < n[1]; ++j)
    for (int i = 0; i < n[0]; ++i) {
      const CMap5 qc(q(i, j, k));
      const double rho = qc[kP] / (kc.R * qc[kT]);
      const double H = kc.cp * qc[kT] + 0.5 * velocity(qc).squaredNorm();
      const Vec5 vw = m.volume(i, j, k, 0) * to_conservative(qc, rho, H);
      if (bdf1)
        Map5(res(i, j, k)) += (vw - CMap5(vw_n(i, j, k))) * inv_dt;
      else
        Map5(res(i, j, k)) +=
            (3.0 * vw - 4.0 * CMap5(vw_n(i, j, k)) + CMap5(vw_nm1(i, j, k))) * inv_dt;
    }
}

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
  const double rho = density(cfg.gas, q);
  const double dp0 = 2.0 * cfg.ur_stagnation * cfg.ur_stagnation *
                     std::abs(q[kP] - cfg.gas.free_stream_pressure());  // FlowConfig::ur_stagnation
  return std::max(cfg.ur_epsilon, std::sqrt(std::max(std::abs(dp), dp0) / rho));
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
    case DissipationFloors::Inviscid:
      return inviscid_ur_floor(cfg, q, dp);
    case DissipationFloors::Steady:
      return steady_ur_floor(cfg, q, area, volume, dp);
    case DissipationFloors::Preconditioner:
      break;
  }
  return face_ur_floor(cfg, q, area, volume, dp);
}

namespace {
// steady_ur_floor and, when unsteady, the floor L/(pi dt) (Venkateswaran & Merkle).
double unsteady_ur_floor(const FlowConfig& cfg, const Vec5& q, double area, double volume,
                         double dp, double length) {
  double floor = steady_ur_floor(cfg, q, area, volume, dp);
  if (cfg.unsteady && cfg.dt > 0.0) floor = std::max(floor, length / (M_PI * cfg.dt));
  return floor;
}
}  // namespace

double face_ur_floor(const FlowConfig& cfg, const Vec5& q, double area, double volume, double dp) {
  return unsteady_ur_floor(cfg, q, area, volume, dp, 1.0);
}

double boundary_ur_floor(const FlowConfig& cfg, const Vec5& q, double area, double volume) {
  if (cfg.far_field_ur == FarFieldUr::Dissipation)
    return dissipation_ur_floor(cfg, q, area, volume, 0.0);
  return face_ur_floor(cfg, q, area, volume);
}

double pseudo_time_ur_floor(const FlowConfig& cfg, const Vec5& q, double area, double volume,
                            double dp) {
  return unsteady_ur_floor(cfg, q, area, volume, dp, cfg.unsteady_floor_length);
}

namespace {

// Whether face (d, i, j, k) of a block with n cells lies on a no-slip wall of its boundary map
// (FlowConfig::impermeable_walls): a block face (index 0 or n[d] along d) whose tangential cells
// (c0, c1) are a Wall or WallIsothermal in the map.
bool wall_face(const BoundaryMap& walls, const mesh::Ijk& n, int d, int i, int j, int k) {
  const int ijk[3] = {i, j, k};
  if (ijk[d] != 0 && ijk[d] != n[d]) return false;
  const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2;
  return is_wall(walls.at(mesh::make_face(d, ijk[d] == n[d]), ijk[t0], ijk[t1]));
}

// res = sum of the face fluxes F (Roe with MUSCL states) minus, with kViscous, the viscous
// fluxes F_v (grad: cell gradients, ghosts filled), in one sweep: F - F_v per face.
// With levels != Steady each finished plane also gets the time term (as time_residual).
// walls (non-null with FlowConfig::impermeable_walls): the mass flux of wall faces is zero.
template <bool kViscous>
void face_residual(const FlowConfig& cfg, TimeLevels levels, const mesh::BlockMetrics& m,
                   const GridMotion& gm, const mesh::CellView& q, const mesh::CellView& grad,
                   const mesh::CellView& vw_n, const mesh::CellView& vw_nm1,
                   const mesh::CellView& res, const BoundaryMap* walls) {
  const mesh::Ijk& n = m.cells;
  const kernels::Constants kc(cfg);
  const RoeSettings rs = cfg.roe;
  const MusclSettings ms = cfg.muscl;
  const bool second_order = cfg.second_order;
  const double* vol = m.volume.raw().data();
  const double* xc = m.centre.raw().data();
  const long strides[3] = {q.stride(0), q.stride(1), q.stride(2)};
  const long rstrides[3] = {res.stride(0), res.stride(1), res.stride(2)};
  const double* vgns[3] = {nullptr, nullptr, nullptr};
  if (gm.moving())
    for (int d = 0; d < 3; ++d) vgns[d] = gm.vgn[d].data();
  auto clear = [&](int k) {
    for (int j = 0; j < n[1]; ++j) {
      double* r = res(0, j, k);
      for (int c = 0; c < 5 * n[0]; ++c) r[c] = 0.0;
    }
  };
  // The faces are computed in pairs (kernels::roe_flux2, viscous_flux2: bitwise per lane) and
  // scattered in their order of the sweep, so every cell receives the same sums as face by face.
  struct Pending {
    Vec5 qL, qR, q0, q1;  // reconstructed face states, cell states
    Vec3 dr;              // x_R - x_L (viscous)
    const double *S, *gl, *gr;
    double area, vgn, floor2;
    long lo, hi;       // the residual cells (rr - stride, rr) or -1
    bool impermeable;  // a wall face: no mass flux (FlowConfig::impermeable_walls)
  };
  Pending pend[2];
  int np = 0;
  auto flush = [&]() {
    if (np == 0) return;
    if (np == 1) pend[1] = pend[0];  // a lone face fills both lanes
    const Vec5 qL[2] = {pend[0].qL, pend[1].qL}, qR[2] = {pend[0].qR, pend[1].qR};
    const double* S[2] = {pend[0].S, pend[1].S};
    const double area[2] = {pend[0].area, pend[1].area}, vgn[2] = {pend[0].vgn, pend[1].vgn};
    const double floor2[2] = {pend[0].floor2, pend[1].floor2};
    Vec5 f[2], fv[2];
    kernels::roe_flux2(kc, rs, qL, qR, S, area, vgn, floor2, f);
    for (int l = 0; l < np; ++l)
      if (pend[l].impermeable) f[l][kRho] = 0.0;
    if constexpr (kViscous) {
      const Vec5 q0[2] = {pend[0].q0, pend[1].q0}, q1[2] = {pend[0].q1, pend[1].q1};
      const Vec3 dr[2] = {pend[0].dr, pend[1].dr};
      const double* gl[2] = {pend[0].gl, pend[1].gl};
      const double* gr[2] = {pend[0].gr, pend[1].gr};
      kernels::viscous_flux2(kc, gl, gr, q0, q1, dr, S, fv);
    }
    for (int l = 0; l < np; ++l) {
      if constexpr (kViscous) f[l] -= fv[l];
      if (pend[l].lo >= 0) Map5(res.data + pend[l].lo * 5) += f[l];
      if (pend[l].hi >= 0) Map5(res.data + pend[l].hi * 5) -= f[l];
    }
    np = 0;
  };
  auto start = [&](int k) {
    flush();
    clear(k);
  };
  auto done = [&](int k) {
    flush();
    if (levels != TimeLevels::Steady)
      time_residual_plane(kc, levels, cfg.dt, m, q, vw_n, vw_nm1, res, k);
  };
  for_each_face_by_plane(n, start, done, [&](int d, int i, int j, int k) {
    const long s = strides[d];
    const long cr = q.cell(i, j, k), cl = cr - s;
    const CMap5 q0(q.data + cl * 5), q1(q.data + cr * 5);
    Pending& p = pend[np];
    p.qL = q0;
    p.qR = q1;
    if (second_order) {
      const auto lr = muscl(CMap5(q.data + (cl - s) * 5), q0, q1, CMap5(q.data + (cr + s) * 5), ms);
      if (physical(lr.first) && physical(lr.second)) {
        p.qL = lr.first;
        p.qR = lr.second;
      }
    }
    const long fi = m.face_index(d, i, j, k);
    p.S = m.s[d].data() + 3 * fi;
    p.area = Eigen::Map<const Vec3>(p.S).norm();
    p.floor2 = kernels::ur_floor2(kc, cfg, 0.5 * (q0 + q1), p.area, 0.5 * (vol[cl] + vol[cr]),
                                  q1[kP] - q0[kP], false);
    p.vgn = vgns[d] ? vgns[d][fi] : 0.0;
    if constexpr (kViscous) {
      p.q0 = q0;
      p.q1 = q1;
      p.dr = Vec3(xc[3 * cr] - xc[3 * cl], xc[3 * cr + 1] - xc[3 * cl + 1],
                  xc[3 * cr + 2] - xc[3 * cl + 2]);
      p.gl = grad.data + cl * kNumGradients;
      p.gr = grad.data + cr * kNumGradients;
    }
    const long rr = res.cell(i, j, k);
    const int t = (d == 0 ? i : (d == 1 ? j : k));
    p.lo = t > 0 ? rr - rstrides[d] : -1;
    p.hi = t < n[d] ? rr : -1;
    p.impermeable = walls && wall_face(*walls, n, d, i, j, k);
    if (++np == 2) flush();
  });
}

}  // namespace

void inviscid_residual(const FlowConfig& cfg, const mesh::BlockMetrics& m, const GridMotion& gm,
                       const mesh::CellView& q, const mesh::CellView& res) {
  face_residual<false>(cfg, TimeLevels::Steady, m, gm, q, {}, {}, {}, res, nullptr);
}

void block_residual(const FlowConfig& cfg, TimeLevels levels, const mesh::BlockMetrics& m,
                    const GridMotion& gm, const mesh::CellView& q, const mesh::CellView& grad,
                    const mesh::CellView& vw_n, const mesh::CellView& vw_nm1,
                    const mesh::CellView& res, const BoundaryMap* bmap) {
  const BoundaryMap* walls = cfg.impermeable_walls ? bmap : nullptr;
  if (cfg.viscous)
    face_residual<true>(cfg, levels, m, gm, q, grad, vw_n, vw_nm1, res, walls);
  else
    face_residual<false>(cfg, levels, m, gm, q, grad, vw_n, vw_nm1, res, walls);
}

void cell_gradients(const mesh::BlockMetrics& m, const mesh::CellView& q,
                    const mesh::CellView& grad) {
  // One pass over the cells, each gathering its six faces in the order of a face sweep per
  // direction (low face -, high face +, directions 0, 1, 2), so the sums are the same
  // floating-point operations as scattering face by face, and grad is written once.
  const mesh::Ijk& n = m.cells;
  const long sq[3] = {q.stride(0), q.stride(1), q.stride(2)};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const long c = q.cell(i, j, k);
        double g[kNumGradients];
        for (int v = 0; v < kNumGradients; ++v) g[v] = 0.0;
        for (int d = 0; d < 3; ++d) {
          const int up[3] = {i + (d == 0), j + (d == 1), k + (d == 2)};
          const double* s_lo = m.face(d, i, j, k);
          const double* s_hi = m.face(d, up[0], up[1], up[2]);
          const double* qm = q.data + (c - sq[d]) * 5 + 1;
          const double* q0 = q.data + c * 5 + 1;
          const double* qp = q.data + (c + sq[d]) * 5 + 1;
          for (int v = 0; v < 4; ++v) {
            const double lo = 0.5 * (qm[v] + q0[v]), hi = 0.5 * (q0[v] + qp[v]);
            for (int x = 0; x < 3; ++x) {
              g[3 * v + x] -= lo * s_lo[x];
              g[3 * v + x] += hi * s_hi[x];
            }
          }
        }
        const double inv = 1.0 / m.volume(i, j, k, 0);
        double* out = grad(i, j, k);
        for (int v = 0; v < kNumGradients; ++v) out[v] = g[v] * inv;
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

void viscous_residual(const FlowConfig& cfg, const mesh::BlockMetrics& m, const mesh::CellView& q,
                      const mesh::CellView& grad, const mesh::CellView& res) {
  const mesh::Ijk& n = m.cells;
  const kernels::Constants kc(cfg);
  const double* xc = m.centre.raw().data();
  const long strides[3] = {q.stride(0), q.stride(1), q.stride(2)};
  const long rstrides[3] = {res.stride(0), res.stride(1), res.stride(2)};
  for_each_face_by_plane(n, no_plane, no_plane, [&](int d, int i, int j, int k) {
    const long cr = q.cell(i, j, k), cl = cr - strides[d];
    const Vec3 dr(xc[3 * cr] - xc[3 * cl], xc[3 * cr + 1] - xc[3 * cl + 1],
                  xc[3 * cr + 2] - xc[3 * cl + 2]);
    const Eigen::Map<const Vec3> S(m.s[d].data() + 3 * m.face_index(d, i, j, k));
    const Vec5 fv =
        kernels::viscous_flux(kc, grad.data + cl * kNumGradients, grad.data + cr * kNumGradients,
                              CMap5(q.data + cl * 5), CMap5(q.data + cr * 5), dr, S);
    const long rr = res.cell(i, j, k);
    const int tt = (d == 0 ? i : (d == 1 ? j : k));
    if (tt > 0) Map5(res.data + (rr - rstrides[d]) * 5) -= fv;
    if (tt < n[d]) Map5(res.data + rr * 5) += fv;
  });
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
  const kernels::Constants kc(cfg);
  for (int k = 0; k < m.cells[2]; ++k)
    time_residual_plane(kc, levels, cfg.dt, m, q, vw_n, vw_nm1, res, k);
}

void local_time_steps(const FlowConfig& cfg, const mesh::BlockMetrics& m, const GridMotion& gm,
                      const mesh::CellView& q, const mesh::CellView& dtau) {
  // Per cell: lambda = sum_d |S_d| (|u'| + c') (preconditioned_spectral_radius with the Ur of
  // face_reference_velocity and the floor of pseudo_time_ur_floor) + viscous_spectral_radius,
  // at the mean S_d and vgn of the cell's two faces of direction d; the cell's scalars once.
  const mesh::Ijk& n = m.cells;
  const kernels::Constants kc(cfg);
  const bool precondition = cfg.roe.precondition, viscous = cfg.viscous;
  // (L/(pi dt))^2 of pseudo_time_ur_floor (kc.unsteady2 has L = 1; 0 if steady).
  const double unsteady2 = cfg.unsteady_floor_length * cfg.unsteady_floor_length * kc.unsteady2;
  const double cfl = cfg.cfl, visc_weight = cfg.viscous_time_step_weight;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const CMap5 qc(q(i, j, k));
        const double vol = m.volume(i, j, k, 0);
        const double dp = cell_pressure_jump(q, i, j, k);
        const Vec3 u = velocity(qc);
        const double u2 = u.squaredNorm();
        const double c2 = kc.gamma * kc.R * qc[kT], inv_c2 = 1.0 / c2;
        const double rt = kc.R * qc[kT], inv_pv = 1.0 / (qc[kP] * vol);
        const double mu = kc.mu(qc[kT]);
        // (nu / dx)^2 = (nu |S| / V)^2 = (mu R T |S| / (p V))^2; 1/rho = R T / p.
        const double nu_v = mu * rt * inv_pv;
        const double floor2 =
            std::max(std::max(kc.eps2, kernels::floor_pressure(kc, qc[kP], dp) * rt * vol * inv_pv),
                     unsteady2);
        const double visc = viscous ? visc_weight * kc.visc_radius * mu * rt * inv_pv : 0.0;
        double lambda = 0.0;
        for (int d = 0; d < 3; ++d) {
          mesh::Ijk hi{i, j, k};
          hi[d] += 1;
          const Eigen::Map<const Vec3> s0(m.face(d, i, j, k)), s1(m.face(d, hi[0], hi[1], hi[2]));
          const Vec3 S = 0.5 * (s0 + s1);
          const double vgn =
              0.5 * (face_vgn(gm, m, d, i, j, k) + face_vgn(gm, m, d, hi[0], hi[1], hi[2]));
          const double s2 = S.squaredNorm(), area = std::sqrt(s2);
          const double U = (u.dot(S) - vgn) / area;
          double f2 = floor2;
          if (viscous) f2 = std::max(f2, (nu_v * area) * (nu_v * area));
          const double ur_2 = kernels::ur2(precondition, c2, u2, U, f2);
          lambda += kernels::spectral_radius(area, U, ur_2, c2, inv_c2) + visc * s2;
        }
        dtau(i, j, k, 0) = cfl * vol / lambda;
      }
}

}  // namespace flapwing::solver

// Order of accuracy by the method of manufactured solutions (tests/solver_flow/mms.hpp) on a
// curvilinear, non-orthogonal two-block 3D grid whose second block is rotated (index axes
// (j, k, i) of the box: a right-handed cyclic permutation, so the interface maps i to k etc.).
// Boundary closure (ghost_hook, Closure below): Dirichlet ghosts (both layers) from the exact
// solution at the ghost centres, or the characteristic closure (exact data on the incoming waves
// only; the Re = 20 cases), the exact source integrated by the midpoint rule, res -= S(x_c) V
// (residual_hook; R = sum F.S - sum F_v.S = int div(F - F_v) dV = int S dV for the exact
// solution), unlimited MUSCL (kappa = 1/3 or -1). The discrete solution is converged (solve() to a
// deep drop) and its error against the exact cell-centre values is measured in the volume-weighted
// L2 norm per variable. Reference: a second-order finite-volume scheme has observed order 2 (Roache
// 2002); a first-order term anywhere (boundary stencil, metric, face gradient) gives 1.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mesh/box_grid.hpp"
#include "solver/bc/farfield.hpp"
#include "solver/boundary.hpp"
#include "solver/residual.hpp"
#include "tests/solver_flow/fixture.hpp"
#include "tests/solver_flow/mms.hpp"
#include "tests/solver_flow/slab_grid.hpp"
#include "tests/test_params.hpp"

using namespace flapwing;

namespace {

// As test::wiggle, with the bump squared: the displacement and its normal derivative vanish at
// the box boundary, so grid lines meet the Dirichlet boundaries at right angles (to O(h^2) at the
// first cells) while the interior and the block interface stay curvilinear and non-orthogonal.
// Needed because the metric ghost centres are mirror images across the boundary face: with grid
// lines that cross the boundary at an angle, the MUSCL stencil (g2, g1, i1, i2) has a kink there
// and its face value is only O(h) accurate -> O(1) truncation error in the boundary cells and a
// first-order solution (measured with test::wiggle: orders 1.05-1.37 on 16/32, see the report).
void wiggle_orthogonal_at_boundary(mesh::MultiBlock& mb, const std::array<double, 3>& lo,
                                   const std::array<double, 3>& hi, double amp) {
  for (auto& b : mb.blocks)
    for (long n = 0; n < b.num_nodes(); ++n) {
      double* x = &b.xyz[3 * n];
      double s[3];
      for (int d = 0; d < 3; ++d) s[d] = (x[d] - lo[d]) / (hi[d] - lo[d]);
      double bump = std::sin(M_PI * s[0]) * std::sin(M_PI * s[1]) * std::sin(M_PI * s[2]);
      bump *= bump;
      if (flapwing::test::param("MMS_BUMP_CUBED")) bump *= std::sqrt(bump);  // diagnosis: bump^3
      x[0] += amp * (hi[0] - lo[0]) * bump * std::sin(2 * M_PI * s[1]);
      x[1] += amp * (hi[1] - lo[1]) * bump * std::sin(2 * M_PI * s[2]);
      x[2] += amp * (hi[2] - lo[2]) * bump * std::sin(2 * M_PI * s[0]);
    }
}

// Boundary closure of the MMS box (run_mms; MMS_BC overrides: dirichlet, characteristic, charp).
//  Dirichlet: both ghost layers are the exact state at the ghost centres (all five variables on
//    every face, inflow and outflow).
//  Characteristic: the far-field ghost of solver/bc/farfield.hpp with the exact solution as its
//    free stream, written for the error: Q_g = Q_e(x_g) + P_out (Q_0 - Q_e(x_0)), Q_0 the boundary
//    cell, P_out = I - P_in the projection on the waves of the preconditioned Gamma^-1 A_n that
//    leave the box (ghost_far_field(Q_0 + Q_e(x_g) - Q_e(x_0), Q_e(x_g)) = Q_0' + P_in (Q_e(x_g) -
//    Q_0')). So only the incoming characteristics carry exact data (at the ghost centres, as in
//    the Dirichlet case, which keeps the MUSCL face state second order), the outgoing ones carry
//    the boundary cell's error. The second layer takes the same error, Q_g2 = Q_e(x_g2) + (Q_g1 -
//    Q_e(x_g1)). The plain far-field ghost ghost_far_field(Q_0, Q_e(x_g)) is not usable here: its
//    outgoing waves keep Q_0, so the viscous face gradient of the tangential velocity and of T at
//    an outflow face is (Q_0 - Q_0)/h instead of the exact one (an O(1) flux error).
//  CharP: u, v, w, T Dirichlet as above, the pressure of the Characteristic ghost.
enum class Closure { Dirichlet, Characteristic, CharP };

Closure closure_from_env(Closure c) {
  if (const char* e = flapwing::test::param("MMS_BC")) {
    const std::string v = e;
    return v == "characteristic" ? Closure::Characteristic
           : v == "charp"        ? Closure::CharP
                                 : Closure::Dirichlet;
  }
  return c;
}

// Overwrites the ghosts of the physical (patch) faces of one block with the Characteristic or
// CharP closure; the exact-state ghosts must be set before (edges and corners stay exact).
void characteristic_ghosts(const solver::FlowConfig& cfg, const mesh::Block& b,
                           const mesh::BlockMetrics& m, const test::mms::Solution& sol,
                           Closure closure, const mesh::CellView& q) {
  for (const mesh::Patch& p : b.patches) {
    const int d = mesh::face_dir(p.face);
    const bool hi = mesh::face_is_max(p.face);
    solver::for_each_patch_cell(b, p, [&](int, int, auto&& cell, const mesh::Ijk& fi) {
      const mesh::Ijk i0 = cell(1, false), g1 = cell(1, true), g2 = cell(2, true);
      const solver::Vec3 S =
          (hi ? 1.0 : -1.0) * Eigen::Map<const solver::Vec3>(m.face(d, fi[0], fi[1], fi[2]));
      const solver::Vec5 e0 = sol.value(m.centre(i0[0], i0[1], i0[2]));
      const solver::Vec5 e1 = sol.value(m.centre(g1[0], g1[1], g1[2]));
      const solver::Vec5 e2 = sol.value(m.centre(g2[0], g2[1], g2[2]));
      const solver::Vec5 q0 = Eigen::Map<const solver::Vec5>(q(i0[0], i0[1], i0[2]));
      const double floor =
          solver::boundary_ur_floor(cfg, q0, S.norm(), m.volume(i0[0], i0[1], i0[2], 0));
      solver::Vec5 err =
          solver::ghost_far_field(cfg.gas, q0 + e1 - e0, e1, S, 0.0, floor, cfg.roe.precondition) -
          e1;
      if (closure == Closure::CharP) err.tail<4>().setZero();
      Eigen::Map<solver::Vec5>(q(g1[0], g1[1], g1[2])) = e1 + err;
      Eigen::Map<solver::Vec5>(q(g2[0], g2[1], g2[2])) = e2 + err;
    });
  }
}

struct MmsResult {
  std::array<double, 5> l2{}, linf{};
  int iterations = 0;
  double drop = 0, seconds = 0;
};

// ur_epsilon > 0: one grid-independent floor of the Roe dissipation's Ur, ur_epsilon U_inf
// (instead of the fixture's 1e-3), with the "inviscid" dissipation floors (no nu/dx).
MmsResult run_mms(int n, bool viscous, int max_iter, double kappa, bool truncation = false,
                  double re = 20.0, Closure closure = Closure::Dirichlet, double ur_epsilon = 0.0) {
  closure = closure_from_env(closure);
  mesh::BoxGridSpec spec;
  spec.lo = {0, 0, 0};
  spec.hi = {2, 1, 1};
  spec.cells = {2 * n, n, n};
  spec.blocks = {2, 1, 1};
  for (auto& bc : spec.bc) bc = {mesh::BcKind::Farfield, "farfield"};
  const bool rotate = !flapwing::test::param("MMS_NOROT");
  spec.orientation = [rotate](int bi, int, int) {
    return bi == 0 || !rotate ? mesh::Transform{{1, 2, 3}} : mesh::Transform{{2, 3, 1}};
  };
  mesh::MultiBlock zones = mesh::make_box_grid(spec);
  const double amp =
      flapwing::test::param("MMS_AMP") ? std::atof(flapwing::test::param("MMS_AMP")) : 0.04;
  if (flapwing::test::param("MMS_LINEAR_BUMP"))
    test::wiggle(zones, spec.lo, spec.hi, amp);
  else
    wiggle_orthogonal_at_boundary(zones, spec.lo, spec.hi, amp);
  auto cfg = test::basic_config(
      0.3, flapwing::test::param("MMS_RE") ? std::atof(flapwing::test::param("MMS_RE")) : re,
      viscous);
  cfg.muscl.limiter = solver::Limiter::None;
  cfg.muscl.kappa =
      flapwing::test::param("MMS_KAPPA") ? std::atof(flapwing::test::param("MMS_KAPPA")) : kappa;
  cfg.cfl = 5.0;
  if (const char* e = flapwing::test::param("MMS_CFL")) cfg.cfl = std::atof(e);
  if (const char* e = flapwing::test::param("MMS_ITER")) max_iter = std::atoi(e);
  if (flapwing::test::param("MMS_NOPREC")) cfg.roe.precondition = false;  // diagnosis: plain Roe
  if (ur_epsilon > 0.0) {
    cfg.ur_epsilon = ur_epsilon;
    cfg.dissipation_floors = solver::DissipationFloors::Inviscid;
  }
  // Diagnosis: a grid-independent Ur floor eps U_inf (e.g. 1.6 = nu/dx of the 32 grid at Re 20).
  if (const char* e = flapwing::test::param("MMS_UR_EPS")) cfg.ur_epsilon = std::atof(e);
  if (const char* e =
          flapwing::test::param("MMS_DISS")) {  // diagnosis: floors of the Roe dissipation
    const std::string v = e;
    cfg.dissipation_floors = v == "inviscid"  ? solver::DissipationFloors::Inviscid
                             : v == "precond" ? solver::DissipationFloors::Preconditioner
                                              : solver::DissipationFloors::Steady;
  }
  test::FlowFixture fx(zones, cfg);
  test::mms::Solution sol;
  sol.p_inf = cfg.gas.free_stream_pressure();
  const solver::GasModel gas = cfg.gas;
  // Exact state everywhere (ghosts included) and as the initial state.
  auto set_exact = [&](int slot, const mesh::CellView& q, bool ghosts_only) {
    const auto& m = fx.metrics[slot];
    const mesh::Ijk c = m.cells;
    for (int k = -2; k < c[2] + 2; ++k)
      for (int j = -2; j < c[1] + 2; ++j)
        for (int i = -2; i < c[0] + 2; ++i) {
          const int out = (i < 0 || i >= c[0]) + (j < 0 || j >= c[1]) + (k < 0 || k >= c[2]);
          if (out > 1 || (ghosts_only && out == 0)) continue;  // edges/corners are unused
          Eigen::Map<solver::Vec5>(q(i, j, k)) = sol.value(m.centre(i, j, k));
        }
  };
  for (std::size_t l = 0; l < fx.metrics.size(); ++l)
    set_exact(int(l), fx.flow->blocks()[l].q.view(), false);
  const bool p_out = flapwing::test::param("MMS_POUT") != nullptr;
  fx.flow->ghost_hook = [&](int slot, const mesh::CellView& q) {
    set_exact(slot, q, true);
    if (closure != Closure::Dirichlet)
      characteristic_ghosts(fx.flow->config(), fx.piece(slot), fx.metrics[slot], sol, closure, q);
    if (!p_out) return;
    // Where the exact flow leaves the box (u . (x_ghost - x_interior) > 0) the ghost pressures
    // carry the error of the boundary cell (p_ghost = p_exact(x_ghost) + p_0 - p_exact(x_0)):
    // the pressure is not imposed at outflow, the boundary data of a well-posed viscous problem.
    const auto& m = fx.metrics[slot];
    const mesh::Ijk c = m.cells;
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side) {
        const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2;
        for (int b = 0; b < c[t1]; ++b)
          for (int a = 0; a < c[t0]; ++a) {
            auto idx = [&](int o) {
              mesh::Ijk x{0, 0, 0};
              x[d] = side == 0 ? o : c[d] - 1 - o;
              x[t0] = a;
              x[t1] = b;
              return x;
            };
            const mesh::Ijk i0 = idx(0), g1 = idx(-1), g2 = idx(-2);
            const double* x0 = m.centre(i0[0], i0[1], i0[2]);
            const double* xg = m.centre(g1[0], g1[1], g1[2]);
            const solver::Vec5 e0 = sol.value(x0);
            const Eigen::Vector3d out(xg[0] - x0[0], xg[1] - x0[1], xg[2] - x0[2]);
            if (e0.segment<3>(solver::kU).dot(out) <= 0.0) continue;
            const double err = q(i0[0], i0[1], i0[2])[0] - e0[0];
            q(g1[0], g1[1], g1[2])[0] += err;
            q(g2[0], g2[1], g2[2])[0] += err;
          }
      }
  };
  // Midpoint-rule source per cell, computed once.
  std::vector<std::vector<solver::Vec5>> src(fx.metrics.size());
  for (std::size_t l = 0; l < fx.metrics.size(); ++l) {
    const auto& m = fx.metrics[l];
    for (int k = 0; k < m.cells[2]; ++k)
      for (int j = 0; j < m.cells[1]; ++j)
        for (int i = 0; i < m.cells[0]; ++i)
          src[l].push_back(m.volume(i, j, k, 0) *
                           test::mms::source(gas, sol, m.centre(i, j, k), viscous));
  }
  fx.flow->residual_hook = [&](int slot, const mesh::CellView& res) {
    const auto& m = fx.metrics[slot];
    long c = 0;
    for (int k = 0; k < m.cells[2]; ++k)
      for (int j = 0; j < m.cells[1]; ++j)
        for (int i = 0; i < m.cells[0]; ++i)
          Eigen::Map<solver::Vec5>(res(i, j, k)) -= src[slot][c++];
  };
  if (const char* region = flapwing::test::param("MMS_TAU_REGION")) {
    // Diagnosis: remove the truncation error tau = R(Q_exact) - S V from the cells of a region
    // (boundary: within 2 cells of the box boundary; interior: the others; all) for the
    // equations in MMS_TAU_EQ (digits 0-4, default all), so that the remaining solution error is
    // the response to the truncation error elsewhere.
    const std::string reg = region;
    const std::string eqs =
        flapwing::test::param("MMS_TAU_EQ") ? flapwing::test::param("MMS_TAU_EQ") : "01234";
    fx.flow->residual();
    std::vector<std::vector<solver::Vec5>> tau(fx.metrics.size());
    for (std::size_t l = 0; l < fx.metrics.size(); ++l) {
      const auto& m = fx.metrics[l];
      const auto& res = fx.flow->blocks()[l].res;
      const double h = 1.0 / n;
      for (int k = 0; k < m.cells[2]; ++k)
        for (int j = 0; j < m.cells[1]; ++j)
          for (int i = 0; i < m.cells[0]; ++i) {
            const double* x = m.centre(i, j, k);
            const double db = std::min({x[0], 2.0 - x[0], x[1], 1.0 - x[1], x[2], 1.0 - x[2]}) / h;
            const bool in = reg == "all" || (reg == "boundary") == (db < 2.0);
            solver::Vec5 t = solver::Vec5::Zero();
            for (int c = 0; c < 5; ++c)
              if (in && eqs.find(char('0' + c)) != std::string::npos) t[c] = res(i, j, k, c);
            tau[l].push_back(t);
          }
    }
    for (std::size_t l = 0; l < fx.metrics.size(); ++l)
      for (std::size_t c = 0; c < src[l].size(); ++c) src[l][c] += tau[l][c];
  }
  if (const char* e = flapwing::test::param("MMS_MASS_SOURCE")) {
    // Diagnosis: a uniform mass source (per unit volume) on top of the exact source, for the
    // response of the discrete solution (with MMS_TAU_REGION=all: the response alone).
    const double eps = std::atof(e);
    for (std::size_t l = 0; l < fx.metrics.size(); ++l) {
      const auto& m = fx.metrics[l];
      long c = 0;
      for (int k = 0; k < m.cells[2]; ++k)
        for (int j = 0; j < m.cells[1]; ++j)
          for (int i = 0; i < m.cells[0]; ++i) src[l][c++][0] += eps * m.volume(i, j, k, 0);
    }
  }
  if (truncation) {
    // Truncation error: the residual R/V - S of the exact state, L2 (volume-weighted) and
    // max over all cells, per equation.
    fx.flow->residual();
    std::vector<double> s2(6, 0.0);
    MmsResult out;
    for (std::size_t l = 0; l < fx.metrics.size(); ++l) {
      const auto& m = fx.metrics[l];
      const auto& res = fx.flow->blocks()[l].res;
      for (int k = 0; k < m.cells[2]; ++k)
        for (int j = 0; j < m.cells[1]; ++j)
          for (int i = 0; i < m.cells[0]; ++i) {
            const double v = m.volume(i, j, k, 0);
            for (int c = 0; c < 5; ++c) {
              const double e = res(i, j, k, c) / v;
              s2[c] += v * e * e;
              out.linf[c] = std::max(out.linf[c], std::abs(e));
            }
            s2[5] += v;
          }
    }
    if (flapwing::test::param(
            "MMS_TRUNC_LAYERS")) {  // diagnosis: max by distance from the boundary
      double mx[4][5] = {};
      for (std::size_t l = 0; l < fx.metrics.size(); ++l) {
        const auto& m = fx.metrics[l];
        const auto& res = fx.flow->blocks()[l].res;
        for (int k = 0; k < m.cells[2]; ++k)
          for (int j = 0; j < m.cells[1]; ++j)
            for (int i = 0; i < m.cells[0]; ++i) {
              const int d = std::min(
                  {3, i, j, k, m.cells[0] - 1 - i, m.cells[1] - 1 - j, m.cells[2] - 1 - k});
              for (int c = 0; c < 5; ++c)
                mx[d][c] = std::max(mx[d][c], std::abs(res(i, j, k, c)) / m.volume(i, j, k, 0));
            }
      }
      for (int d = 0; d < 4; ++d)
        std::printf("  n %d layer %d: %.3e %.3e %.3e %.3e %.3e\n", n, d, mx[d][0], mx[d][1],
                    mx[d][2], mx[d][3], mx[d][4]);
    }
    if (flapwing::test::param("MMS_TRUNC_LAYERS")) {  // diagnosis: the global sums of R - S V
      double g[5] = {};
      for (std::size_t l = 0; l < fx.metrics.size(); ++l) {
        const auto& m = fx.metrics[l];
        const auto& res = fx.flow->blocks()[l].res;
        for (int k = 0; k < m.cells[2]; ++k)
          for (int j = 0; j < m.cells[1]; ++j)
            for (int i = 0; i < m.cells[0]; ++i)
              for (int c = 0; c < 5; ++c) g[c] += res(i, j, k, c);
      }
      std::printf("  n %d global sum: %.3e %.3e %.3e %.3e %.3e\n", n, g[0], g[1], g[2], g[3], g[4]);
    }
    const auto t = fx.comm.sum_ordered(s2);
    for (int c = 0; c < 5; ++c) out.l2[c] = std::sqrt(t[c] / t[5]);
    std::printf(
        "mms truncation %s n %d: L2 %.3e %.3e %.3e %.3e %.3e, max %.3e %.3e %.3e %.3e "
        "%.3e\n",
        viscous ? "NS" : "Euler", n, out.l2[0], out.l2[1], out.l2[2], out.l2[3], out.l2[4],
        out.linf[0], out.linf[1], out.linf[2], out.linf[3], out.linf[4]);
    return out;
  }
  test::Stopwatch sw;
  const auto rep = fx.flow->solve(max_iter, 9.0);
  MmsResult out;
  out.seconds = sw.seconds();
  out.iterations = rep.iterations;
  out.drop = rep.drop_decades();
  if (fx.comm.rank() == 0)
    std::printf("  truncation |R/V - S| rms: %.3e %.3e %.3e %.3e %.3e\n", rep.first.rms[0],
                rep.first.rms[1], rep.first.rms[2], rep.first.rms[3], rep.first.rms[4]);
  std::vector<double> s(7, 0.0);
  for (std::size_t l = 0; l < fx.metrics.size(); ++l) {
    const auto& m = fx.metrics[l];
    const auto& q = fx.flow->blocks()[l].q;
    for (int k = 0; k < m.cells[2]; ++k)
      for (int j = 0; j < m.cells[1]; ++j)
        for (int i = 0; i < m.cells[0]; ++i) {
          const solver::Vec5 e =
              Eigen::Map<const solver::Vec5>(q(i, j, k)) - sol.value(m.centre(i, j, k));
          const double v = m.volume(i, j, k, 0);
          for (int c = 0; c < 5; ++c) s[c] += v * e[c] * e[c];
          s[5] += v;
          s[6] += v * e[0];
        }
  }
  const auto t = fx.comm.sum_ordered(s);
  if (flapwing::test::param("MMS_ERR_LAYERS"))
    std::printf("  n %d mean p error %.3e\n", n, t[6] / t[5]);
  for (int c = 0; c < 5; ++c) out.l2[c] = std::sqrt(t[c] / t[5]);
  if (flapwing::test::param("MMS_ERR_LAYERS")) {
    // Diagnosis: max |error| and L2 by distance (in cells) from the box boundary (layers 0..3,
    // 4: deeper) and within two cells of the block interface x = 1 (row 5).
    double mx[6][5] = {}, l2[6][6] = {};
    const double h = 1.0 / n;
    for (std::size_t l = 0; l < fx.metrics.size(); ++l) {
      const auto& m = fx.metrics[l];
      const auto& q = fx.flow->blocks()[l].q;
      for (int k = 0; k < m.cells[2]; ++k)
        for (int j = 0; j < m.cells[1]; ++j)
          for (int i = 0; i < m.cells[0]; ++i) {
            const double* x = m.centre(i, j, k);
            const double db = std::min({x[0], 2.0 - x[0], x[1], 1.0 - x[1], x[2], 1.0 - x[2]}) / h;
            int row = std::min(4, int(db));
            if (row >= 2 && std::abs(x[0] - 1.0) / h < 2.0) row = 5;
            const solver::Vec5 e =
                Eigen::Map<const solver::Vec5>(q(i, j, k)) - sol.value(m.centre(i, j, k));
            const double v = m.volume(i, j, k, 0);
            for (int c = 0; c < 5; ++c) {
              mx[row][c] = std::max(mx[row][c], std::abs(e[c]));
              l2[row][c] += v * e[c] * e[c];
            }
            l2[row][5] += v;
          }
    }
    for (int r = 0; r < 6; ++r)
      std::printf("  n %d %s: max %.3e %.3e %.3e %.3e %.3e  L2 %.3e %.3e %.3e %.3e %.3e\n", n,
                  r < 4 ? (r == 0   ? "layer 0"
                           : r == 1 ? "layer 1"
                           : r == 2 ? "layer 2"
                                    : "layer 3")
                        : (r == 4 ? "deeper " : "iface  "),
                  mx[r][0], mx[r][1], mx[r][2], mx[r][3], mx[r][4], std::sqrt(l2[r][0] / l2[r][5]),
                  std::sqrt(l2[r][1] / l2[r][5]), std::sqrt(l2[r][2] / l2[r][5]),
                  std::sqrt(l2[r][3] / l2[r][5]), std::sqrt(l2[r][4] / l2[r][5]));
  }
  if (fx.comm.rank() == 0)
    std::printf(
        "mms %s (%s) n %d: %d iterations, drop %.2f, %.1f s; L2 p %.3e u %.3e v %.3e w %.3e "
        "T %.3e\n",
        viscous ? "NS" : "Euler",
        closure == Closure::Dirichlet        ? "dirichlet"
        : closure == Closure::Characteristic ? "characteristic"
                                             : "charp",
        n, out.iterations, out.drop, out.seconds, out.l2[0], out.l2[1], out.l2[2], out.l2[3],
        out.l2[4]);
  return out;
}

// Observed orders of the converged solution error between successive grids (printed); on the
// finest pair every variable within `tol` of 2.
void check_orders(bool viscous, const std::vector<int>& ns, double kappa, double tol,
                  double re = 20.0, double min_drop = 9.0, Closure closure = Closure::Dirichlet,
                  double ur_epsilon = 0.0) {
  std::vector<MmsResult> r;
  std::vector<int> grids = ns;
  if (const char* e = flapwing::test::param("MMS_GRIDS")) {  // diagnosis: other grids, e.g. "32,64"
    grids.clear();
    for (const char* c = e; *c;) {
      char* end = nullptr;
      grids.push_back(int(std::strtol(c, &end, 10)));
      c = *end ? end + 1 : end;
    }
  }
  for (int n : grids) r.push_back(run_mms(n, viscous, 2000, kappa, false, re, closure, ur_epsilon));
  for (std::size_t g = 0; g < r.size(); ++g) CHECK(r[g].drop >= min_drop);
  const std::vector<int>& ns_run = grids;
  for (std::size_t g = 1; g < r.size(); ++g)
    for (int c = 0; c < 5; ++c) {
      const double order =
          std::log(r[g - 1].l2[c] / r[g].l2[c]) / std::log(double(ns_run[g]) / ns_run[g - 1]);
      std::printf("  order %s var %d grids %d/%d: %.3f\n", viscous ? "NS" : "Euler", c,
                  ns_run[g - 1], ns_run[g], order);
      INFO("variable " << c << " grids " << ns_run[g - 1] << "/" << ns_run[g]);
      if (g + 1 == r.size()) CHECK(std::abs(order - 2.0) < tol);  // the finest pair
    }
}

// Orders of the truncation error between n and 2n: L2 at least 1.6 (measured 1.74-2.41 with the
// ghost centres reflected through the face centres; an O(h) boundary defect, e.g. plane-mirrored
// ghost centres on grids that meet the boundary obliquely, gives 0.4-0.65). Above 2 is error
// cancellation on this smooth grid, not a defect; the solution-order tests are two-sided.
// (The max norm is printed: 1.1-2.2 on 16/32, lowest for the w momentum.)
void check_truncation(bool viscous, int n) {
  if (const char* e = flapwing::test::param("MMS_TRUNC_N"))
    n = std::atoi(e);  // diagnosis: n and 2n
  const auto a = run_mms(n, viscous, 0, 1.0 / 3.0, true);
  const auto b = run_mms(2 * n, viscous, 0, 1.0 / 3.0, true);
  for (int c = 0; c < 5; ++c) {
    const double o2 = std::log2(a.l2[c] / b.l2[c]), oi = std::log2(a.linf[c] / b.linf[c]);
    std::printf("  truncation order %s var %d: L2 %.3f, max %.3f\n", viscous ? "NS" : "Euler", c,
                o2, oi);
    INFO("variable " << c);
    CHECK(o2 > 1.6);
  }
}

}  // namespace

// Truncation error of the residual operator (cheap: one residual per grid, 16 and 32 cells per
// block). Cell-centred finite volumes on smooth grids have an O(h^2) truncation error R/V - S
// (in every cell, boundary cells included); an inconsistent boundary closure shows up as O(1)
// in the boundary cells (e.g. with test::wiggle: max-norm ratio 1.0 between 16 and 32, L2 order
// ~0.6).
TEST_CASE("flow: MMS truncation error is second order - Euler", "[flow][mms]") {
  check_truncation(false, 16);
}

TEST_CASE("flow: MMS truncation error is second order - Navier-Stokes", "[flow][mms]") {
  check_truncation(true, 16);
}

// Solution error on 8 and 16 cells per block (CI): kappa = 1/3, whose orders on these grids are
// 2.0-2.45 (pre-asymptotic, above 2); a band of 0.5 still rejects the first-order boundary
// closure (1.44 for v on the same grids with test::wiggle).
TEST_CASE("flow: MMS solution second order on 8/16 - Euler", "[flow][mms]") {
  check_orders(false, {8, 16}, 1.0 / 3.0, 0.5);
}

TEST_CASE("flow: MMS solution second order on 8/16 - Navier-Stokes", "[flow][mms]") {
  check_orders(true, {8, 16}, 1.0 / 3.0, 0.5);
}

// The characteristic boundary closure (Closure above) at Re = 20, kappa = -1, 8/16, where the
// viscous floor of Ur is inactive on both grids: measured p 1.955, u 2.138, v 1.833, w 1.986,
// T 1.804, band 0.25 (the Dirichlet closure: p 1.72, outside). ~3 s.
TEST_CASE("flow: MMS solution second order on 8/16 - Navier-Stokes Re 20 - characteristic closure",
          "[flow][mms]") {
  check_orders(true, {8, 16}, -1.0, 0.25, 20.0, 9.0, Closure::Characteristic);
}

// The issue-4 criterion (within 0.1 of 2, L2, every variable) needs 64 cells per block (the
// [.mms64] cases below); here 8/16/32 with kappa = -1 (its orders approach 2 from below; kappa =
// 1/3 gives 2.2-2.4 and kappa = 0 2.4-2.55 on 16/32) and a band of 0.3 on the finest pair 16/32,
// which still rejects a first-order boundary closure (1.05-1.37 with test::wiggle). Measured
//, 16/32: p 2.083, u 1.883, v 1.756, w 1.941, T 1.848 (8/16: 1.84 2.04
// 1.61 1.60 1.41); ~30 s on an idle core, 5-6 min on a shared one. v is pre-asymptotic, not a
// regression: its order rises to 1.916 on 32/64 ([.mms64]), and the 1.97 that this case had
// when it was written (band 0.2; 1.99 1.95 1.97 1.99 1.84) comes back exactly with the ghost-cell
// centres of that time, a plane mirror of the boundary cell (mesh/metrics.cpp before 926a7ae,
// reverted for the measurement only: 1.989 1.954 1.967 1.991 1.837). 926a7ae reflects them
// through the face centre instead (second-order truncation on oblique grids); both place the
// Dirichlet data O(h^2) consistently on this grid, with different error constants at 16 and 32.
// The characteristic closure gives the same orders to three digits (the Roe flux does not see the
// outgoing waves of the ghost with kappa = -1).
TEST_CASE("flow: MMS three grids 8-16-32 per block - Euler", "[.long][flow][mms]") {
  check_orders(false, {8, 16, 32}, -1.0, 0.3);
}

// Navier-Stokes at Re = 200, where the viscous floor of the Weiss-Smith reference velocity
// nu |S| / V (<= 0.16 on these grids) stays below |u| ~ 1. Measured (kappa = -1, 16/32): p 1.91,
// u 2.02, v 2.02, w 2.09, T 1.88 (8/16: T 1.56). ~2 min.
TEST_CASE("flow: MMS three grids 8-16-32 per block - Navier-Stokes", "[.long][flow][mms]") {
  check_orders(true, {8, 16, 32}, -1.0, 0.2, 200.0);
}

// The issue-4 criterion itself (within 0.1 of 2, L2, every variable, finest pair) on 16/32/64
// cells per block (524,288 cells on the finest grid), kappa = -1. The 64 grid reaches 8.7
// decades in the 2000 iterations (the iteration error is then ~1e-9 of the initial residual,
// four decades below the discretisation error), so 8 decades are required here. Measured
// (Euler, 2026-12-15): 32/64 p 2.097, u 1.911, v 1.916, w 2.034, T 1.982 (16/32: 2.084 1.884
// 1.756 1.941 1.848); 81 min on a shared core (~30 min CPU). Navier-Stokes at Re = 200:
// 32/64 p 1.950, u 1.952, v 1.942, w 2.095, T 1.986 (16/32: 2.015 1.969 1.815 2.059 1.892),
// 64 grid 8.78 decades, ~38 min on one core. Tag [.mms64]: not in
// tools/verify_flow.sh's default run (FLAPWING_VERIFY_MMS64=1 adds it).
TEST_CASE("flow: MMS three grids 16-32-64 per block - Euler", "[.mms64][flow][mms]") {
  check_orders(false, {16, 32, 64}, -1.0, 0.1, 20.0, 8.0);
}

TEST_CASE("flow: MMS three grids 16-32-64 per block - Navier-Stokes", "[.mms64][flow][mms]") {
  check_orders(true, {16, 32, 64}, -1.0, 0.1, 200.0, 8.0);
}

// Re = 20. With the Dirichlet closure (both ghost layers exact, all five variables on every face)
// the pressure order on 16/32 is 1.49 (u 1.83, v 1.79, w 2.05, T 1.99; 8/16: 1.72 2.07 1.81 2.04
// 1.91). Two causes:
//  1. The Dirichlet closure over-specifies the viscous problem: the O(h^2) net boundary-flux
//     defect of kappa = -1 (mass: 8.4e-4 / 2.1e-4 on 16/32) has to be absorbed by a pressure level
//     whose response to a mass imbalance grows like h^-1/2 (level error ~h^1.5; "inviscid" floors:
//     p 1.70 on 16/32, 1.54 on 32/64). FIXED by the characteristic closure (Closure above: the
//     exact state imposed on the incoming waves of the preconditioned system only, as the far
//     field does with its free stream): with "inviscid" floors p 2.113, u 2.025, v 1.812,
//     w 2.005, T 2.025 on 16/32 (mean p error -4.9e-4 / -1.2e-4 / -2.8e-5 on 8/16/32, order 2).
//  2. The viscous floor nu |S| / V of the Roe dissipation's Ur (Weiss & Smith 1995) is 0.4 / 0.8
//     / 1.6 / 3.2 on 8/16/32/64 against |u| ~ 1 (c = 3.3): inactive on 8 and 16, active from 32
//     on, and while |u| < nu/dx < c the dissipation's Ur grows like 1/h, so its momentum part
//     (~ Ur times the O(h^2) face jump of kappa = -1) is O(nu h): first order. Truncation error of
//     the exact state, kappa = -1, 32/64 (MMS_TRUNC_N=32 MMS_KAPPA=-1): y/z momentum L2 orders
//     1.69 / 1.24 (max 0.52 / 0.35) with the default floors, 2.15 / 1.73 (max 1.26 / 1.02) with
//     "inviscid". With the characteristic closure and the default floors: p 1.783, u 1.848,
//     v 1.814, w 2.090, T 2.038 on 16/32 (8/16: 1.955 2.138 1.833 1.986 1.804) and p 1.320,
//     u 1.713, v 1.915, w 2.087, T 2.051 on 32/64 (64: 2000 iterations, 8.74 decades, 30 min).
//     With the 32 grid's floor on every grid (ur_epsilon = 1.6, "inviscid" floors; the 32 grid's
//     errors within 0.5 % of the default floors'): 2.139 2.040 1.816 2.027 2.023 on 16/32 (next
//     case). Ur <= c bounds it (Ur = c, plain Roe dissipation, for n >= ~67 here), so the order
//     returns to 2 only beyond the grids that can be run; the opt-in cure is the existing
//     numerics.dissipation_ur = "inviscid" (not the default: the eps problem, README).
// Characteristic closure, default floors: fails p (cause 2), kept hidden ([.solver-bug] as before:
// a known failure, tools/verify_flow.sh with FLAPWING_VERIFY_KNOWN_BUGS=1). ~1 min.
// Diagnosis switches: MMS_BC, MMS_DISS, MMS_UR_EPS, MMS_NOPREC, MMS_GRIDS, MMS_ERR_LAYERS,
// MMS_TAU_REGION / MMS_TAU_EQ, MMS_MASS_SOURCE, MMS_POUT (run_mms, check_orders), MMS_TRUNC_N
// (check_truncation).
TEST_CASE("flow: MMS three grids 8-16-32 per block - Navier-Stokes Re 20",
          "[.solver-bug][flow][mms]") {
  check_orders(true, {8, 16, 32}, -1.0, 0.2, 20.0, 9.0, Closure::Characteristic);
}

// Re = 20, characteristic closure, one Weiss-Smith floor on every grid (ur_epsilon = 1.6, the
// 32 grid's nu/dx; "inviscid" dissipation floors so that nu/dx does not switch on between
// grids): the order of one discretisation. Measured 16/32: p 2.139, u 2.040, v 1.816, w 2.027,
// T 2.023 (8/16: 1.959 2.144 1.800 1.980 1.793). ~1 min (32 grid 555 iterations): [.long].
TEST_CASE("flow: MMS three grids 8-16-32 per block - Navier-Stokes Re 20 - one Ur floor",
          "[.long][flow][mms]") {
  check_orders(true, {8, 16, 32}, -1.0, 0.2, 20.0, 9.0, Closure::Characteristic, 1.6);
}

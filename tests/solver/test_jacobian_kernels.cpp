// The closed-form kernels of the AF-ADI block operator (solver/jacobian_kernels.hpp) agree with
// the layer-1 point functions they replace to round-off: the face Jacobians
// J_L = (A(Q_L) + D)/2 + N_v and J_R = (A(Q_R) - D)/2 - N_v with D at the mean state and the
// Roe dissipation's Ur, and the time term N = c_tau Gamma + c_t dW/dQ; the single-precision
// four-face kernels (solver/jacobian_lanes.hpp) agree with the double ones to float round-off.
#include <catch2/catch.hpp>
#include <random>

#include "solver/flux_jacobian.hpp"
#include "solver/jacobian_kernels.hpp"
#include "solver/jacobian_lanes.hpp"
#include "solver/residual.hpp"
#include "solver/viscous_flux.hpp"
#include "tests/solver/random_states.hpp"
#include "tests/solver/recorded_config.hpp"

using namespace flapwing::solver;
using flapwing::solver::test::gas_at;
using flapwing::solver::test::random_state;
using flapwing::solver::test::random_vector;

namespace {

Mat5 to_mat5(const kernels::Block5& b) {
  Mat5 m;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) m(i, j) = b.a[i][j];
  return m;
}

// Largest entry error relative to the largest entry of the reference.
double block_err(const kernels::Block5& b, const Mat5& ref) {
  return (to_mat5(b) - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

// The flow settings the face-Jacobian cases loop over (Sutherland or constant viscosity).
FlowConfig face_config(double mach, bool precondition, double fix_conv, bool viscous,
                       DissipationFloors floors, bool sutherland) {
  FlowConfig cfg = flapwing::test::recorded_config();
  cfg.dissipation_floors = floors;
  cfg.gas = gas_at(mach);
  cfg.gas.reynolds = 50.0;
  if (sutherland) cfg.gas.viscosity_law = ViscosityLaw::Sutherland;
  cfg.viscous = viscous;
  cfg.ur_epsilon = 1e-3;
  cfg.ur_stagnation = sutherland ? 1.0 : 0.0;  // the stagnation floor in a third of the cases
  cfg.unsteady = true;
  cfg.dt = 0.05;
  cfg.roe.precondition = precondition;
  cfg.roe.entropy_fix_convective = fix_conv;
  return cfg;
}

}  // namespace

TEST_CASE("jacobian kernels: face Jacobians as inviscid, dissipation and thin-layer Jacobians",
          "[solver][kernels]") {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double worst = 0.0;
  for (double mach : {0.02, 0.3, 1.5})
    for (bool precondition : {true, false})
      for (double fix_conv : {0.0, 0.1})
        for (bool viscous : {true, false})
          for (DissipationFloors floors : {DissipationFloors::Steady, DissipationFloors::Inviscid,
                                           DissipationFloors::Preconditioner})
            for (int n = 0; n < 50; ++n) {
              // face_dissipation has its own copy of ur_floor2's floor (one division shared with
              // 1/p, 1/T, 1/V): every dissipation_floors mode is compared with the generic path.
              const FlowConfig cfg =
                  face_config(mach, precondition, fix_conv, viscous, floors, n % 3 == 0);
              const kernels::Constants kc(cfg);
              const Vec5 ql = random_state(rng, cfg.gas, n % 3 == 0 ? 0.01 : 1.5);
              Vec5 qr = random_state(rng, cfg.gas, 1.5);
              if (n % 2 == 0) qr = ql + 1e-3 * (qr - ql);
              const Vec3 S = random_vector(rng, 2.0);
              const double area = S.norm();
              const double vgn = n % 4 == 0 ? 0.0 : 0.3 * (u01(rng) - 0.5) * area;
              const double vol = 1e-3 + u01(rng);
              // Reference: the generic path (as af_adi.cpp before the kernels).
              const Vec5 qf = 0.5 * (ql + qr);
              const double u_rel = velocity(qf).dot(S) / area - vgn / area;
              const double ur = face_reference_velocity(
                  cfg.gas, qf, u_rel, dissipation_ur_floor(cfg, qf, area, vol, qr[kP] - ql[kP]),
                  precondition);
              const Mat5 d = preconditioned_dissipation_matrix(cfg.gas, qf, S, vgn, ur,
                                                               cfg.roe.entropy_fix, fix_conv);
              const Mat5 nv =
                  viscous ? viscous_jacobian_thin_layer(cfg.gas, qf, S, vol) : Mat5(Mat5::Zero());
              const Mat5 al = inviscid_flux_jacobian(cfg.gas, ql, S, vgn);
              const Mat5 ar = inviscid_flux_jacobian(cfg.gas, qr, S, vgn);
              const Mat5 ref_l = 0.5 * (al + d) + nv, ref_r = 0.5 * (ar - d) - nv;
              // J_R = (A - D)/2 cancels where the flow is supersonic: errors relative to the terms.
              const double scale = std::max({al.cwiseAbs().maxCoeff(), ar.cwiseAbs().maxCoeff(),
                                             d.cwiseAbs().maxCoeff(), nv.cwiseAbs().maxCoeff()});
              kernels::Block5 jl, jr;
              kernels::face_jacobians(
                  kc, cfg, ql.data(), qr.data(), kernels::cell_state(kc, ql.data()),
                  kernels::cell_state(kc, qr.data()), S.data(), vgn, vol, viscous, jl, jr);
              worst = std::max({worst, (to_mat5(jl) - ref_l).cwiseAbs().maxCoeff() / scale,
                                (to_mat5(jr) - ref_r).cwiseAbs().maxCoeff() / scale});
            }
  INFO("worst " << worst);
  CHECK(worst < 1e-13);
}

TEST_CASE("jacobian kernels: time term N = c_tau Gamma + c_t dW/dQ", "[solver][kernels]") {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (double mach : {0.02, 0.5})
    for (int n = 0; n < 100; ++n) {
      FlowConfig cfg = flapwing::test::recorded_config();
      cfg.gas = gas_at(mach);
      const kernels::Constants kc(cfg);
      const Vec5 q = random_state(rng, cfg.gas, 1.5);
      const double ur = 1e-3 + u01(rng);
      const double c_tau = u01(rng), c_t = n % 2 == 0 ? 0.0 : u01(rng);
      const Mat5 ref = c_tau * weiss_smith_matrix(cfg.gas, q, ur) + c_t * dw_dq(cfg.gas, q);
      kernels::Block5 m;
      kernels::pseudo_time_matrix(kc, kernels::cell_state(kc, q.data()),
                                  weiss_smith_theta(cfg.gas, q, ur), c_tau, c_t, m);
      CHECK(block_err(m, ref) < 1e-14);
    }
}

TEST_CASE("jacobian kernels: four faces in float lanes against face_jacobians",
          "[solver][kernels]") {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double worst = 0.0;
  for (double mach : {0.02, 0.3, 1.5})
    for (bool precondition : {true, false})
      for (double fix_conv : {0.0, 0.1})
        for (bool viscous : {true, false})
          for (DissipationFloors floors : {DissipationFloors::Steady, DissipationFloors::Inviscid,
                                           DissipationFloors::Preconditioner})
            for (int n = 0; n < 12; ++n) {
              const FlowConfig cfg =
                  face_config(mach, precondition, fix_conv, viscous, floors, n % 3 == 0);
              const kernels::Constants kc(cfg);
              const kernels::LaneConstants lk(kc, cfg.roe);
              Vec5 ql[kernels::kFaceLanes], qr[kernels::kFaceLanes];
              Vec3 S[kernels::kFaceLanes];
              kernels::CellState sl[kernels::kFaceLanes], sr[kernels::kFaceLanes];
              double vgn[kernels::kFaceLanes], vol[kernels::kFaceLanes];
              kernels::Block5 ref_l[kernels::kFaceLanes], ref_r[kernels::kFaceLanes];
              double scale[kernels::kFaceLanes];
              for (int l = 0; l < kernels::kFaceLanes; ++l) {
                ql[l] = random_state(rng, cfg.gas, (n + l) % 3 == 0 ? 0.01 : 1.5);
                qr[l] = random_state(rng, cfg.gas, 1.5);
                if ((n + l) % 2 == 0) qr[l] = ql[l] + 1e-3 * (qr[l] - ql[l]);
                S[l] = random_vector(rng, 2.0);
                vgn[l] = (n + l) % 4 == 0 ? 0.0 : 0.3 * (u01(rng) - 0.5) * S[l].norm();
                vol[l] = 1e-3 + u01(rng);
                sl[l] = kernels::cell_state(kc, ql[l].data());
                sr[l] = kernels::cell_state(kc, qr[l].data());
                kernels::face_jacobians(kc, cfg, ql[l].data(), qr[l].data(), sl[l], sr[l],
                                        S[l].data(), vgn[l], vol[l], viscous, ref_l[l], ref_r[l]);
                // Relative to the terms (A(Q_L)/2, A(Q_R)/2, P), as above.
                kernels::Block5 al, ar;
                kernels::half_flux_jacobian(kc, sl[l], S[l].data(), vgn[l], al);
                kernels::half_flux_jacobian(kc, sr[l], S[l].data(), vgn[l], ar);
                scale[l] = 0.0;
                for (int i = 0; i < 5; ++i)
                  for (int j = 0; j < 5; ++j)
                    scale[l] = std::max({scale[l], std::abs(al.a[i][j]), std::abs(ar.a[i][j]),
                                         std::abs(ref_l[l].a[i][j] - al.a[i][j])});
              }
              const double *pl[kernels::kFaceLanes], *pr[kernels::kFaceLanes],
                  *ps[kernels::kFaceLanes];
              const kernels::CellState *psl[kernels::kFaceLanes], *psr[kernels::kFaceLanes];
              for (int l = 0; l < kernels::kFaceLanes; ++l) {
                pl[l] = ql[l].data();
                pr[l] = qr[l].data();
                ps[l] = S[l].data();
                psl[l] = &sl[l];
                psr[l] = &sr[l];
              }
              kernels::FaceLanes in;
              kernels::set_faces(in, kc, pl, pr, psl, psr, ps, vgn, vol);
              kernels::v4f jl[5][5], jr[5][5];
              kernels::face_jacobians(lk, cfg, in, viscous, jl, jr);
              for (int l = 0; l < kernels::kFaceLanes; ++l)
                for (int i = 0; i < 5; ++i)
                  for (int j = 0; j < 5; ++j)
                    worst = std::max({worst, std::abs(jl[i][j][l] - ref_l[l].a[i][j]) / scale[l],
                                      std::abs(jr[i][j][l] - ref_r[l].a[i][j]) / scale[l]});
            }
  INFO("worst " << worst);
  CHECK(worst < 4e-6);  // float: 2^-24 = 6e-8 per rounding; measured 8.0e-7
}

// The closed-form kernels of the residual sweeps agree with the layer-1 point functions to
// round-off: the Roe flux (solver/roe.hpp) and its dissipation against the eigen-system form
// written with WeissSmithEigensystem and weiss_smith_apply, the two Ur floors, the viscous face
// flux with the corrected face gradient and the spectral radius (solver/residual_kernels.hpp);
// the two-face lane instantiations of the Roe and viscous fluxes are bitwise their one-face
// instantiations in each lane.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "solver/face_gradient.hpp"
#include "solver/residual.hpp"
#include "solver/residual_kernels.hpp"
#include "solver/roe.hpp"
#include "solver/viscous_flux.hpp"
#include "tests/solver/random_states.hpp"
#include "tests/solver/recorded_config.hpp"

using namespace flapwing::solver;
using flapwing::solver::test::gas_at;
using flapwing::solver::test::random_state;
using flapwing::solver::test::random_vector;
using flapwing::solver::test::rel_err;

namespace {

FlowConfig config(double mach, bool sutherland, DissipationFloors floors, bool unsteady) {
  FlowConfig cfg = flapwing::test::recorded_config();
  cfg.gas = gas_at(mach);
  if (sutherland) cfg.gas.viscosity_law = ViscosityLaw::Sutherland;
  cfg.gas.reynolds = 50.0;  // nu/dx matters
  cfg.ur_epsilon = 1e-3;
  cfg.dissipation_floors = floors;
  cfg.unsteady = unsteady;
  cfg.dt = 0.05;
  return cfg;
}

}  // namespace

TEST_CASE("residual kernels: Ur floors squared", "[solver][kernels]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (auto floors :
       {DissipationFloors::Steady, DissipationFloors::Inviscid, DissipationFloors::Preconditioner})
    for (bool viscous : {true, false})
      for (bool unsteady : {true, false})
        for (int n = 0; n < 50; ++n) {
          FlowConfig cfg = config(0.02, n % 2 == 1, floors, unsteady);
          cfg.viscous = viscous;
          cfg.ur_stagnation = n % 3 == 0 ? 1.0 : 0.0;  // FlowConfig::ur_stagnation
          const kernels::Constants kc(cfg);
          const Vec5 q = random_state(rng, cfg.gas, 0.3);
          const double area = 1e-4 + u01(rng), vol = 1e-6 + u01(rng) * 1e-2;
          const double dp = (u01(rng) - 0.5) * std::pow(10.0, -6.0 + 6.0 * u01(rng));
          const double f = dissipation_ur_floor(cfg, q, area, vol, dp);
          const double p = face_ur_floor(cfg, q, area, vol, dp);
          CHECK(std::sqrt(kernels::ur_floor2(kc, cfg, q, area, vol, dp, false)) ==
                Approx(f).epsilon(1e-14));
          CHECK(std::sqrt(kernels::ur_floor2(kc, cfg, q, area, vol, dp, true)) ==
                Approx(p).epsilon(1e-14));
        }
}

// |S| Gamma |Gamma^-1 A| dQ at the Roe state through the layer-1 functions: the reference of the
// Roe flux's upwind part (the formula of solver/roe.hpp's header).
Vec5 reference_dissipation(const GasModel& gas, const RoeSettings& rs, const Vec5& qL,
                           const Vec5& qR, const Vec3& S, double vgn, double ur_floor) {
  const Vec5 qa = roe_average(gas, qL, qR);
  const Vec5 dq = dq_from_dw(gas, qa, to_conservative(gas, qR) - to_conservative(gas, qL));
  const double area = S.norm();
  const Vec3 n = S / area;
  const double u_rel = velocity(qa).dot(n) - vgn / area;
  const double ur = face_reference_velocity(gas, qa, u_rel, ur_floor, rs.precondition);
  const WeissSmithEigensystem es(gas, qa, n, u_rel, ur);
  return area * weiss_smith_apply(gas, qa, ur,
                                  es.apply_abs(dq, rs.entropy_fix, rs.entropy_fix_convective));
}

TEST_CASE("residual kernels: Roe flux and dissipation against the eigen-system form",
          "[solver][kernels]") {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double worst_flux = 0.0, worst_diss = 0.0;
  for (double mach : {0.02, 0.3, 1.5})
    for (bool precondition : {true, false})
      for (double fix_conv : {0.0, 0.1})
        for (int n = 0; n < 200; ++n) {
          const FlowConfig cfg = config(mach, false, DissipationFloors::Steady, true);
          RoeSettings rs;
          rs.precondition = precondition;
          rs.entropy_fix_convective = fix_conv;
          const PreconditionedRoe roe(cfg.gas, rs);
          const kernels::Constants kc(cfg);
          const Vec5 qL = random_state(rng, cfg.gas, n % 3 == 0 ? 0.01 : 1.5);
          // Neighbouring states (small jumps, where the dissipation is a small difference) and
          // unrelated ones.
          Vec5 qR = random_state(rng, cfg.gas, 1.5);
          if (n % 2 == 0) qR = qL + 1e-3 * (qR - qL);
          const Vec3 S = random_vector(rng, 2.0);
          const double area = S.norm();
          const double vgn = n % 4 == 0 ? 0.0 : 0.3 * (u01(rng) - 0.5) * area;
          const double floor = 0.5 * u01(rng) * (n % 5 == 0 ? 1e-3 : 1.0);
          const Vec5 central =
              0.5 * (inviscid_flux(cfg.gas, qL, S, vgn) + inviscid_flux(cfg.gas, qR, S, vgn));
          const Vec5 diss = reference_dissipation(cfg.gas, rs, qL, qR, S, vgn, floor);
          const Vec5 ref = central - 0.5 * diss;
          const Vec5 f = kernels::roe_flux(kc, rs, qL, qR, S, area, vgn, floor * floor);
          CHECK(roe.flux(qL, qR, S, vgn, floor) == f);  // the point function is the kernel
          worst_flux = std::max(worst_flux, rel_err(f, ref));
          // Relative to the dissipation, or to the flux where that cancels (1/(gamma M^2) in p).
          const double scale =
              std::max(diss.cwiseAbs().maxCoeff(), 1e-3 * ref.cwiseAbs().maxCoeff() * mach * mach);
          worst_diss =
              std::max(worst_diss, (2.0 * (central - f) - diss).cwiseAbs().maxCoeff() / scale);
          worst_diss = std::max(
              worst_diss,
              (roe.dissipation(qL, qR, S, vgn, floor) - diss).cwiseAbs().maxCoeff() / scale);
        }
  CHECK(worst_flux < 1e-13);
  CHECK(worst_diss < 1e-9);
}

TEST_CASE("residual kernels: viscous face flux as viscous_flux(corrected_face_gradient)",
          "[solver][kernels]") {
  std::mt19937 rng(13);
  double worst = 0.0;
  for (bool sutherland : {false, true})
    for (int n = 0; n < 200; ++n) {
      const FlowConfig cfg = config(0.05, sutherland, DissipationFloors::Steady, false);
      const kernels::Constants kc(cfg);
      const Vec5 ql = random_state(rng, cfg.gas), qr = random_state(rng, cfg.gas);
      double gl[kNumGradients], gr[kNumGradients];
      PrimitiveGradient pl, pr;
      for (int a = 0; a < 4; ++a) {
        pl[a] = random_vector(rng, 3.0);
        pr[a] = random_vector(rng, 3.0);
        for (int b = 0; b < 3; ++b) {
          gl[3 * a + b] = pl[a][b];
          gr[3 * a + b] = pr[a][b];
        }
      }
      const Vec3 dr = random_vector(rng, 0.1), S = random_vector(rng, 0.01);
      const Vec5 ref =
          viscous_flux(cfg.gas, 0.5 * (ql + qr), corrected_face_gradient(pl, pr, ql, qr, dr), S);
      const Vec5 f = kernels::viscous_flux(kc, gl, gr, ql, qr, dr, S);
      CHECK(f[kRho] == 0.0);
      worst = std::max(worst, rel_err(f, ref));
    }
  CHECK(worst < 1e-12);
}

TEST_CASE("residual kernels: spectral radius with Ur squared", "[solver][kernels]") {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (double mach : {0.02, 0.5, 2.0})
    for (int n = 0; n < 100; ++n) {
      const GasModel gas = gas_at(mach);
      const Vec5 q = random_state(rng, gas, 1.5);
      const Vec3 S = random_vector(rng, 1.0);
      const double area = S.norm(), vgn = 0.2 * (u01(rng) - 0.5) * area;
      const double floor = u01(rng);
      const double U = (velocity(q).dot(S) - vgn) / area;
      const double ur = face_reference_velocity(gas, q, U, floor, true);
      const double c2 = sound_speed_squared(gas, q[kT]);
      const double ur_2 = kernels::ur2(true, c2, velocity(q).squaredNorm(), U, floor * floor);
      CHECK(std::sqrt(ur_2) == Approx(ur).epsilon(1e-14));
      CHECK(kernels::spectral_radius(area, U, ur_2, c2, 1.0 / c2) ==
            Approx(preconditioned_spectral_radius(gas, q, S, vgn, ur)).epsilon(1e-13));
    }
}

TEST_CASE("residual kernels: two-face Roe flux bitwise roe_flux per lane", "[solver][kernels]") {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (double mach : {0.02, 0.3, 1.5})
    for (bool precondition : {true, false})
      for (double fix_conv : {0.0, 0.1})
        for (double fix : {0.0, 0.1})
          for (int n = 0; n < 100; ++n) {
            const FlowConfig cfg = config(mach, false, DissipationFloors::Steady, true);
            RoeSettings rs;
            rs.precondition = precondition;
            rs.entropy_fix_convective = fix_conv;
            rs.entropy_fix = fix;
            const kernels::Constants kc(cfg);
            Vec5 qL[2], qR[2], f[2];
            Vec3 S[2];
            double area[2], vgn[2], floor2[2];
            for (int l = 0; l < 2; ++l) {
              qL[l] = random_state(rng, cfg.gas, (n + l) % 3 == 0 ? 0.01 : 1.5);
              qR[l] = random_state(rng, cfg.gas, 1.5);
              if ((n + l) % 2 == 0) qR[l] = qL[l] + 1e-3 * (qR[l] - qL[l]);
              if ((n + l) % 7 == 0) qR[l] = qL[l];  // no jump
              S[l] = random_vector(rng, 2.0);
              area[l] = S[l].norm();
              vgn[l] = (n + l) % 4 == 0 ? 0.0 : 0.3 * (u01(rng) - 0.5) * area[l];
              const double floor = 0.5 * u01(rng) * ((n + l) % 5 == 0 ? 1e-3 : 1.0);
              floor2[l] = floor * floor;
            }
            const double* ps[2] = {S[0].data(), S[1].data()};
            kernels::roe_flux2(kc, rs, qL, qR, ps, area, vgn, floor2, f);
            for (int l = 0; l < 2; ++l) {
              const Vec5 ref =
                  kernels::roe_flux(kc, rs, qL[l], qR[l], S[l], area[l], vgn[l], floor2[l]);
              for (int v = 0; v < 5; ++v) CHECK(f[l][v] == ref[v]);
            }
          }
}

TEST_CASE("residual kernels: two-face viscous flux bitwise viscous_flux per lane",
          "[solver][kernels]") {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (bool sutherland : {false, true}) {
    const FlowConfig cfg = config(0.2, sutherland, DissipationFloors::Steady, true);
    const kernels::Constants kc(cfg);
    for (int n = 0; n < 500; ++n) {
      double g[2][2][kNumGradients];
      Vec5 ql[2], qr[2], f[2];
      Vec3 dr[2], S[2];
      for (int l = 0; l < 2; ++l) {
        for (auto& side : g[l])
          for (double& v : side) v = u(rng);
        ql[l] = random_state(rng, cfg.gas, 1.5);
        qr[l] = random_state(rng, cfg.gas, 1.5);
        dr[l] = random_vector(rng, 1.0);
        S[l] = random_vector(rng, 2.0);
      }
      const double* gl[2] = {g[0][0], g[1][0]};
      const double* gr[2] = {g[0][1], g[1][1]};
      const double* ps[2] = {S[0].data(), S[1].data()};
      kernels::viscous_flux2(kc, gl, gr, ql, qr, dr, ps, f);
      for (int l = 0; l < 2; ++l) {
        const Vec5 ref = kernels::viscous_flux(kc, gl[l], gr[l], ql[l], qr[l], dr[l], S[l]);
        for (int v = 0; v < 5; ++v) CHECK(f[l][v] == ref[v]);
      }
    }
  }
}

// Viscous flux and its thin-layer Jacobian.
#include <catch2/catch.hpp>
#include <cstdio>
#include <random>

#include "solver/face_gradient.hpp"
#include "solver/viscous_flux.hpp"
#include "tests/solver/random_states.hpp"

using namespace flapwing::solver;
using flapwing::solver::test::gas_at;
using flapwing::solver::test::random_state;
using flapwing::solver::test::random_vector;
using flapwing::solver::test::rel_err;

TEST_CASE("viscous flux: Couette shear stress and heat flux", "[solver][viscous]") {
  GasModel gas = gas_at(0.1);
  gas.reynolds = 250.0;
  const double a = 0.7;  // du/dy
  const double y = 0.4;
  const Vec5 q = primitive(gas.free_stream_pressure(), Vec3(a * y, 0, 0), 1.0);
  PrimitiveGradient g{Vec3(0, a, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  const double area = 0.3;
  const Vec3 S(0, area, 0);  // face normal to y
  const Vec5 f = viscous_flux(gas, q, g, S);
  const double mu = 1.0 / gas.reynolds;
  CHECK(f[0] == 0.0);
  CHECK(f[1] == Approx(mu * a * area).epsilon(1e-14));  // tau_xy |S|
  CHECK(std::abs(f[2]) < 1e-16);
  CHECK(std::abs(f[3]) < 1e-16);
  CHECK(f[4] == Approx(a * y * mu * a * area).epsilon(1e-14));  // u tau_xy |S|
  // Face normal to x sees tau_xx = 0 for this field, and tau_yx = mu a in y.
  const Vec5 fx = viscous_flux(gas, q, g, Vec3(area, 0, 0));
  CHECK(std::abs(fx[1]) < 1e-16);
  CHECK(fx[2] == Approx(mu * a * area).epsilon(1e-14));

  // Linear temperature: Fourier flux k dT/dy |S| (Sutherland viscosity at T = 1.3).
  gas.viscosity_law = ViscosityLaw::Sutherland;
  const Vec5 qt = primitive(gas.free_stream_pressure(), Vec3::Zero(), 1.3);
  PrimitiveGradient gt{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3(0, -2.0, 0)};
  const Vec5 ft = viscous_flux(gas, qt, gt, S);
  CHECK(ft[4] == Approx(conductivity(gas, 1.3) * -2.0 * area).epsilon(1e-14));
  CHECK(ft.segment<3>(1).norm() == 0.0);
}

TEST_CASE("viscous flux: uniform flow, solid rotation and dilatation", "[solver][viscous]") {
  const GasModel gas = gas_at(0.2);
  std::mt19937 rng(31);
  const Vec5 q = random_state(rng, gas);
  const Vec3 S = random_vector(rng);
  const PrimitiveGradient zero{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  CHECK(viscous_flux(gas, q, zero, S).norm() == 0.0);
  // solid-body rotation u = omega x r has no strain: zero stress
  const Vec3 om(0.3, -0.5, 0.8);
  PrimitiveGradient rot{Vec3(0, -om.z(), om.y()), Vec3(om.z(), 0, -om.x()),
                        Vec3(-om.y(), om.x(), 0), Vec3::Zero()};
  CHECK(viscous_flux(gas, q, rot, S).norm() < 1e-17);
  // pure dilatation u = e x: tau = mu diag(2 - 2/3, -2/3, -2/3) e (Stokes hypothesis)
  const double e = 0.9;
  PrimitiveGradient dil{Vec3(e, 0, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  const Vec5 f = viscous_flux(gas, q, dil, S);
  const double mu = viscosity(gas, q[kT]);
  const Vec3 expect(mu * e * (4.0 / 3.0) * S.x(), -mu * e * (2.0 / 3.0) * S.y(),
                    -mu * e * (2.0 / 3.0) * S.z());
  CHECK(rel_err(Vec3(f.segment<3>(1)), expect) < 1e-14);
  CHECK(f[4] == Approx(velocity(q).dot(expect)).epsilon(1e-13));
}

TEST_CASE("thin-layer viscous Jacobian reproduces the normal-gradient flux", "[solver][viscous]") {
  // For a field varying only along the face normal, F_v = N (Q_R - Q_L) exactly for the
  // momentum and heat terms evaluated with the gradient (Q_R - Q_L) n |S| / V.
  const GasModel gas = gas_at(0.1);
  std::mt19937 rng(32);
  double worst = 0;
  for (int k = 0; k < 20; ++k) {
    const Vec5 q = random_state(rng, gas);
    const Vec3 S = random_vector(rng, 0.5);
    const double V = 0.02;
    const Vec5 dq = 1e-3 * primitive(0.0, random_vector(rng), random_vector(rng)[0]);
    const Vec3 n = S.normalized();
    const double dn = V / S.norm();
    PrimitiveGradient g;
    for (int i = 0; i < 4; ++i) g[i] = dq[1 + i] / dn * n;
    const Vec5 f = viscous_flux(gas, q, g, S);
    const Vec5 lin = viscous_jacobian_thin_layer(gas, q, S, V) * dq;
    worst = std::max(worst, rel_err(lin, f));
  }
  std::printf("[viscous] thin-layer Jacobian vs normal-gradient flux max rel %.2e\n", worst);
  CHECK(worst < 1e-12);
  const Vec5 q = free_stream(gas, Vec3(1, 0, 0));
  CHECK(viscous_spectral_radius(gas, q, Vec3(0, 2, 0), 0.5) ==
        Approx(gas.gamma / gas.prandtl / gas.reynolds * 4.0 / 0.5));
}

TEST_CASE("corrected face gradient: exact for linear fields, compact along the centre line",
          "[solver][viscous]") {
  std::mt19937 rng(33);
  const GasModel gas = gas_at(0.1);
  PrimitiveGradient g;
  for (auto& x : g) x = random_vector(rng);
  const Vec5 ql = random_state(rng, gas);
  const Vec3 dr = random_vector(rng, 0.1);
  Vec5 qr = ql;
  for (int k = 0; k < 4; ++k) qr[kU + k] += g[k].dot(dr);  // linear field
  const PrimitiveGradient f = corrected_face_gradient(g, g, ql, qr, dr);
  for (int k = 0; k < 4; ++k) CHECK((f[k] - g[k]).norm() < 1e-14);
  // odd-even mode: cell gradients (0) miss the jump; the correction sees it along dr
  const PrimitiveGradient zero{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  const PrimitiveGradient c = corrected_face_gradient(zero, zero, ql, qr, dr);
  for (int k = 0; k < 4; ++k) {
    CHECK(c[k].dot(dr) == Approx(qr[kU + k] - ql[kU + k]).epsilon(1e-12));
    CHECK((c[k] - c[k].dot(dr.normalized()) * dr.normalized()).norm() < 1e-14);
  }
}

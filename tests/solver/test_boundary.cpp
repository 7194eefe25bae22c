// Boundary ghost states.
#include <catch2/catch.hpp>
#include <cstdio>
#include <random>

#include "solver/bc/farfield.hpp"
#include "solver/bc/ghost_jacobian.hpp"
#include "solver/bc/inlet.hpp"
#include "solver/bc/outlet.hpp"
#include "solver/bc/symmetry.hpp"
#include "solver/bc/wall.hpp"
#include "solver/flux_jacobian.hpp"
#include "solver/roe.hpp"
#include "solver/surface_loads.hpp"
#include "tests/solver/random_states.hpp"

using namespace flapwing::solver;
using flapwing::solver::test::gas_at;
using flapwing::solver::test::random_state;
using flapwing::solver::test::random_vector;
using flapwing::solver::test::rel_err;

TEST_CASE("moving no-slip wall: face velocity is the wall velocity", "[solver][bc]") {
  std::mt19937 rng(41);
  const GasModel gas = gas_at(0.05);
  for (int k = 0; k < 20; ++k) {
    const Vec5 qi = random_state(rng, gas);
    const Vec3 vw = random_vector(rng, 0.7);
    const Vec5 qg = ghost_no_slip_adiabatic_wall(qi, vw);
    CHECK(rel_err(Vec3(0.5 * (velocity(qi) + velocity(qg))), vw, 1.0) < 1e-15);
    CHECK(qg[kP] == qi[kP]);
    CHECK(qg[kT] == qi[kT]);  // adiabatic
    const Vec5 qgt = ghost_no_slip_isothermal_wall(qi, vw, 1.2);
    CHECK(0.5 * (qi[kT] + qgt[kT]) == Approx(1.2).epsilon(1e-15));
    // No mass through the moving wall with the Roe flux (vgn = v_wall . S).
    const Vec3 S = random_vector(rng);
    for (bool pre : {true, false}) {
      RoeSettings rs;
      rs.precondition = pre;
      const Vec5 f = PreconditionedRoe(gas, rs).flux(qi, qg, S, vw.dot(S), 1e-3);
      CHECK(std::abs(f[0]) < 1e-12 * (std::abs(f[1]) + std::abs(f[2]) + std::abs(f[3])));
    }
  }
}

TEST_CASE("symmetry: zero normal mass flux through the Roe flux", "[solver][bc]") {
  std::mt19937 rng(42);
  double worst = 0;
  for (double mach : {0.01, 0.5}) {
    const GasModel gas = gas_at(mach);
    for (bool pre : {true, false}) {
      RoeSettings rs;
      rs.precondition = pre;
      const PreconditionedRoe roe(gas, rs);
      for (int k = 0; k < 30; ++k) {
        const Vec5 qi = random_state(rng, gas);
        const Vec3 S = random_vector(rng);
        const double vgn = random_vector(rng, 0.4).dot(S);
        const Vec5 qg = ghost_symmetry(qi, S, vgn);
        // tangential velocity preserved, relative normal velocity mirrored
        const Vec3 n = S.normalized();
        const Vec3 ui = velocity(qi), ug = velocity(qg);
        CHECK((ug - ug.dot(n) * n - (ui - ui.dot(n) * n)).norm() < 1e-14);
        CHECK(0.5 * (ui + ug).dot(S) == Approx(vgn).margin(1e-14));
        const Vec5 f = roe.flux(qi, qg, S, vgn, 1e-3);
        worst = std::max(worst, std::abs(f[0]) / f.segment<3>(1).norm());
        // momentum flux is normal (pressure only)
        CHECK((f.segment<3>(1) - f.segment<3>(1).dot(n) * n).norm() <
              1e-12 * f.segment<3>(1).norm());
      }
    }
  }
  std::printf("[bc] symmetry Roe mass flux / momentum flux max %.2e\n", worst);
  CHECK(worst < 1e-13);
}

TEST_CASE("far field: free stream in, free stream out; characteristic split", "[solver][bc]") {
  std::mt19937 rng(43);
  for (double mach : {0.01, 0.1, 0.6}) {
    const GasModel gas = gas_at(mach);
    const Vec5 qinf = free_stream(gas, Vec3(0.8, 0.6, 0));
    for (bool pre : {true, false}) {
      for (int k = 0; k < 20; ++k) {
        const Vec3 S = random_vector(rng);
        const double vgn = random_vector(rng, 0.3).dot(S);
        const Vec5 qg = ghost_far_field(gas, qinf, qinf, S, vgn, 1e-3, pre);
        CHECK(rel_err(qg, qinf) < 1e-15);

        // An interior state that differs from the free stream only by an outgoing acoustic
        // wave is passed through unchanged (no reflection); an incoming wave is removed.
        const Vec3 n = S.normalized();
        const double u_rel = velocity(qinf).dot(n) - vgn / S.norm();
        const double ur = face_reference_velocity(gas, qinf, u_rel, 1e-3, pre);
        const WeissSmithEigensystem es(gas, qinf, n, u_rel, ur);
        const double eps = 1e-7;                       // velocity amplitude of the wave
        const int out_sign = es.plus() > 0 ? +1 : -1;  // u'+c' > 0 always
        REQUIRE(out_sign == 1);
        const Vec5 q_out = qinf + eps * es.acoustic_eigenvector(+1);
        const Vec5 g_out = ghost_far_field(gas, q_out, qinf, S, vgn, 1e-3, pre);
        // linearisation about the interior state: second-order small differences only
        CHECK(rel_err(Vec5(g_out - qinf), Vec5(q_out - qinf)) < 1e-5);
        if (es.minus() < 0) {  // subsonic: the u'-c' wave enters
          const Vec5 q_in = qinf + eps * es.acoustic_eigenvector(-1);
          const Vec5 g_in = ghost_far_field(gas, q_in, qinf, S, vgn, 1e-3, pre);
          CHECK((g_in - qinf).cwiseAbs().maxCoeff() < 1e-5 * (q_in - qinf).cwiseAbs().maxCoeff());
        }
      }
    }
  }
}

TEST_CASE("far field: entropy and shear follow the flow direction", "[solver][bc]") {
  const GasModel gas = gas_at(0.05);
  const Vec5 qinf = free_stream(gas, Vec3(1, 0, 0));
  Vec5 qi = qinf;
  qi[kT] += 0.01;  // entropy/temperature spot
  qi[kV] += 0.02;  // shear
  // outflow boundary (n = +x): everything convected out keeps the interior values, p is set
  // by the incoming acoustic wave
  const Vec5 g_out = ghost_far_field(gas, qi, qinf, Vec3(1, 0, 0), 0.0, 1e-3, true);
  CHECK(g_out[kV] == Approx(qi[kV]).epsilon(1e-12));
  CHECK(g_out[kT] != Approx(qinf[kT]).epsilon(1e-4));
  // inflow boundary (n = -x): the tangential velocity and entropy come from the free stream
  const Vec5 g_in = ghost_far_field(gas, qi, qinf, Vec3(-1, 0, 0), 0.0, 1e-3, true);
  CHECK(g_in[kV] == Approx(qinf[kV]).margin(1e-14));
  // moving boundary: a far field moving with the flow (relative velocity reversed) swaps roles
  const Vec5 g_mv = ghost_far_field(gas, qi, qinf, Vec3(-1, 0, 0), 2.0 * -1.0, 1e-3, true);
  // x_t = (2,0,0), u - x_t = (-1,...): relative flow leaves through n = -x
  CHECK(g_mv[kV] == Approx(qi[kV]).epsilon(1e-12));
}

TEST_CASE("inlets and pressure outlet", "[solver][bc]") {
  for (double mach : {0.01, 0.2}) {
    const GasModel gas = gas_at(mach);
    const Vec5 qinf = free_stream(gas, Vec3(1, 0, 0));
    Vec5 qi = qinf;
    qi[kU] = 0.9;
    qi[kT] = 1.02;
    // total conditions of the free stream with the free-stream static pressure: free stream
    const Vec5 g = ghost_total_inlet(gas, qinf, free_stream_total_pressure(gas),
                                     free_stream_total_temperature(gas), Vec3(2, 0, 0));
    CHECK(rel_err(g, qinf) < 1e-10);
    const Vec5 gv = ghost_velocity_inlet(qi, Vec3(1, 0, 0), 1.0);
    CHECK(gv[kP] == qi[kP]);
    CHECK(rel_err(gv, qinf) < 1e-15);
    // zero total-static difference: no flow
    CHECK(velocity(ghost_total_inlet(gas, qi, qi[kP] * 0.999, 1.0, Vec3(1, 0, 0))).norm() == 0.0);

    const double pb = gas.free_stream_pressure() * 1.001;
    const Vec5 go = ghost_pressure_outlet(gas, qi, Vec3(0.5, 0, 0), 0.0, pb, 1.0);
    CHECK(go[kP] == pb);
    CHECK(go[kU] == qi[kU]);
    CHECK(go[kT] == qi[kT]);
    // reverse flow: enters normal to the boundary with total conditions (p_b, T_backflow)
    Vec5 qr = qi;
    qr[kU] = -0.3;
    qr[kV] = 0.4;
    qr[kP] = gas.free_stream_pressure();
    const Vec5 gr = ghost_pressure_outlet(gas, qr, Vec3(0.5, 0, 0), 0.0, pb, 1.0);
    CHECK(gr[kU] < 0.0);
    CHECK(gr[kV] == 0.0);
    CHECK(gr[kT] < 1.0);
    // isentropic: p0 / p = (T0 / T)^(gamma/(gamma-1))
    CHECK(pb / gr[kP] ==
          Approx(std::pow(1.0 / gr[kT], gas.gamma / (gas.gamma - 1))).epsilon(1e-10));
    // same state, outlet moving outward faster than the flow: relative reverse flow
    const Vec5 gm = ghost_pressure_outlet(gas, qi, Vec3(0.5, 0, 0), 0.5 * 1.5, pb, 1.0);
    CHECK(gm[kU] < 0.0);
  }
}

namespace {

template <class F>
Mat5 fd_ghost_jacobian(F&& ghost, const Vec5& q) {
  Mat5 j;
  for (int k = 0; k < 5; ++k) {
    const double h = 1e-5 * std::max(std::abs(q[k]), 1.0);
    Vec5 qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    j.col(k) = (ghost(qp) - ghost(qm)) / (2 * h);
  }
  return j;
}

double jac_err(const Mat5& a, const Mat5& fd) {
  return (a - fd).cwiseAbs().maxCoeff() / std::max(1.0, fd.cwiseAbs().maxCoeff());
}

}  // namespace

TEST_CASE("ghost-state Jacobians match finite differences", "[solver][bc]") {
  std::mt19937 rng(44);
  double worst = 0;
  for (double mach : {0.02, 0.3}) {
    const GasModel gas = gas_at(mach);
    for (int k = 0; k < 10; ++k) {
      const Vec5 qi = random_state(rng, gas, 0.8);
      const Vec3 S = random_vector(rng);
      const double vgn = random_vector(rng, 0.2).dot(S);
      const Vec3 vw = random_vector(rng, 0.3);
      worst = std::max(
          worst,
          jac_err(ghost_no_slip_adiabatic_wall_jacobian(),
                  fd_ghost_jacobian(
                      [&](const Vec5& x) { return ghost_no_slip_adiabatic_wall(x, vw); }, qi)));
      worst = std::max(
          worst,
          jac_err(
              ghost_no_slip_isothermal_wall_jacobian(),
              fd_ghost_jacobian(
                  [&](const Vec5& x) { return ghost_no_slip_isothermal_wall(x, vw, 1.1); }, qi)));
      worst = std::max(
          worst,
          jac_err(ghost_symmetry_jacobian(S),
                  fd_ghost_jacobian([&](const Vec5& x) { return ghost_symmetry(x, S, vgn); }, qi)));
      worst = std::max(
          worst,
          jac_err(
              ghost_velocity_inlet_jacobian(),
              fd_ghost_jacobian(
                  [&](const Vec5& x) { return ghost_velocity_inlet(x, Vec3(1, 0, 0), 1.0); }, qi)));
      const double p0 = qi[kP] * 1.01, T0 = 1.05;
      const Vec3 dir(1.0, 0.2, -0.1);
      worst = std::max(
          worst,
          jac_err(ghost_total_inlet_jacobian(gas, qi, p0, T0, dir),
                  fd_ghost_jacobian(
                      [&](const Vec5& x) { return ghost_total_inlet(gas, x, p0, T0, dir); }, qi)));
      for (double pb_factor : {0.99, 1.01}) {
        const double pb = qi[kP] * pb_factor;
        worst = std::max(worst, jac_err(ghost_pressure_outlet_jacobian(gas, qi, S, vgn, pb, 1.0),
                                        fd_ghost_jacobian(
                                            [&](const Vec5& x) {
                                              return ghost_pressure_outlet(gas, x, S, vgn, pb, 1.0);
                                            },
                                            qi)));
      }
      // far field: exact derivative at the free stream (frozen eigen-system multiplies a zero jump)
      const Vec5 qinf = free_stream(gas, random_vector(rng).normalized());
      for (bool pre : {true, false}) {
        worst =
            std::max(worst, jac_err(ghost_far_field_jacobian(gas, qinf, S, vgn, 1e-3, pre),
                                    fd_ghost_jacobian(
                                        [&](const Vec5& x) {
                                          return ghost_far_field(gas, x, qinf, S, vgn, 1e-3, pre);
                                        },
                                        qinf)));
      }
    }
  }
  std::printf("[bc] ghost Jacobians vs FD max rel %.2e\n", worst);
  CHECK(worst < 1e-6);
}

TEST_CASE("surface loads: pressure and viscous force on a wall face", "[solver][bc]") {
  GasModel gas = gas_at(0.05);
  gas.reynolds = 100.0;
  // wall y = 0 below the fluid: S points out of the fluid, into the body: (0, -A, 0)
  const double area = 0.2, a = 3.0;
  const Vec3 S(0, -area, 0);
  const Vec5 q = primitive(gas.free_stream_pressure() + 0.25, Vec3::Zero(), 1.0);
  // pressure above the free stream pushes the body down (into -y)
  const Vec3 fp = pressure_force(q[kP], gas.free_stream_pressure(), S);
  CHECK(fp.y() == Approx(-0.25 * area));
  CHECK(pressure_coefficient(gas, q[kP]) == Approx(0.5));
  // Couette u = a y: the fluid drags the body along +x with tau_xy = mu a
  PrimitiveGradient g{Vec3(0, a, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  const Vec3 fv = viscous_force(gas, q, g, S);
  CHECK(fv.x() == Approx(a / gas.reynolds * area).epsilon(1e-14));
  CHECK(std::abs(fv.y()) < 1e-16);
  CHECK(skin_friction(gas, q, g, S).x() == Approx(2.0 * a / gas.reynolds).epsilon(1e-14));
}

TEST_CASE("far-field ghost Jacobian removes the incoming waves from the implicit operator",
          "[solver][bc]") {
  // Boundary face with outward area vector S: F(Q_i, Q_g(Q_i)), dF/dQ_i = A+(Q_i) + A-(Q_g) J.
  // A- keeps the waves moving against S, i.e. into the domain, and J = dQ_g/dQ_i = I - P_in
  // removes exactly those, so A-(q_inf) J = 0 at the free stream (without entropy fix).
  std::mt19937 rng(45);
  double worst = 0;
  for (double mach : {0.01, 0.4}) {
    const GasModel gas = gas_at(mach);
    for (bool pre : {true, false}) {
      for (int k = 0; k < 20; ++k) {
        const Vec5 qinf = free_stream(gas, random_vector(rng).normalized());
        const Vec3 S = random_vector(rng);  // outward normal of the boundary face
        const double vgn = random_vector(rng, 0.2).dot(S);
        const double u_rel = velocity(qinf).dot(S.normalized()) - vgn / S.norm();
        const double ur = face_reference_velocity(gas, qinf, u_rel, 1e-3, pre);
        const Mat5 j = ghost_far_field_jacobian(gas, qinf, S, vgn, 1e-3, pre);
        // the interior is the L side of a face with area vector S: the ghost enters through A-
        const SplitJacobians a = split_flux_jacobians(gas, qinf, S, vgn, ur);
        worst =
            std::max(worst, (a.minus * j).cwiseAbs().maxCoeff() / a.minus.cwiseAbs().maxCoeff());
      }
    }
  }
  std::printf("[bc] |A-(q_inf) dQg/dQi| / |A-| max %.2e\n", worst);
  CHECK(worst < 1e-12);
}

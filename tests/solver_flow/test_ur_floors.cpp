// Unit: the floors of the Weiss-Smith reference velocity (solver/residual.hpp). The pseudo-time
// preconditioner takes max(eps U_inf, sqrt(|dp|/rho), nu |S|/V, 1/(pi dt)) (Weiss & Smith 1995;
// Venkateswaran & Merkle 1995 for the unsteady term); the Roe dissipation by default the same
// without 1/(pi dt) ("steady"), without nu |S|/V too ("inviscid"), or all ("preconditioner").
#include <catch2/catch.hpp>
#include <cmath>

#include "solver/flow_config.hpp"
#include "solver/residual.hpp"
#include "tests/solver/recorded_config.hpp"

using namespace flapwing::solver;

namespace {

FlowConfig unsteady_viscous(double reynolds, double dt) {
  FlowConfig c = flapwing::test::recorded_config();
  c.gas.mach = 0.05;
  c.gas.reynolds = reynolds;
  c.viscous = true;
  c.unsteady = true;
  c.dt = dt;
  c.ur_epsilon = 1e-3;
  return c;
}

}  // namespace

TEST_CASE("Ur floors: each term dominates in turn; the dissipation modes drop theirs",
          "[unit][flow]") {
  const double area = 1e-2, volume = 1e-4;  // dx = V / |S| = 1e-2
  // Unsteady term dominant: 1/(pi dt) = 7.4 against nu/dx = 1/(3e4 * 1e-2) = 3.3e-3.
  FlowConfig c = unsteady_viscous(3e4, 0.043);
  const Vec5 q = free_stream(c.gas, Vec3(1, 0, 0));
  const double rho = density(c.gas, q);
  const double nu_dx = viscosity(c.gas, q[kT]) / rho / 1e-2;
  REQUIRE(face_ur_floor(c, q, area, volume, 0.0) == Approx(1.0 / (M_PI * 0.043)).epsilon(1e-14));
  c.dissipation_floors = DissipationFloors::Steady;
  CHECK(dissipation_ur_floor(c, q, area, volume, 0.0) == Approx(nu_dx).epsilon(1e-14));
  c.dissipation_floors = DissipationFloors::Inviscid;
  CHECK(dissipation_ur_floor(c, q, area, volume, 0.0) == Approx(1e-3).epsilon(1e-14));
  c.dissipation_floors = DissipationFloors::Preconditioner;
  CHECK(dissipation_ur_floor(c, q, area, volume, 0.0) ==
        Approx(1.0 / (M_PI * 0.043)).epsilon(1e-14));
  // Viscous term dominant (Re 20: nu/dx = 5), long time step: both floors are nu/dx, except
  // the inviscid dissipation floor.
  c = unsteady_viscous(20.0, 10.0);
  const double nu_dx20 = viscosity(c.gas, q[kT]) / rho / 1e-2;
  REQUIRE(nu_dx20 == Approx(5.0).epsilon(1e-12));
  CHECK(face_ur_floor(c, q, area, volume, 0.0) == Approx(nu_dx20).epsilon(1e-14));
  CHECK(dissipation_ur_floor(c, q, area, volume, 0.0) == Approx(nu_dx20).epsilon(1e-14));
  c.dissipation_floors = DissipationFloors::Inviscid;
  CHECK(dissipation_ur_floor(c, q, area, volume, 0.0) == Approx(1e-3).epsilon(1e-14));
  // Pressure-jump term dominant: sqrt(|dp| / rho) = 10 for dp = 100 rho, in every floor.
  for (auto mode : {DissipationFloors::Steady, DissipationFloors::Inviscid,
                    DissipationFloors::Preconditioner}) {
    c.dissipation_floors = mode;
    CHECK(dissipation_ur_floor(c, q, area, volume, -100.0 * rho) == Approx(10.0).epsilon(1e-14));
    CHECK(face_ur_floor(c, q, area, volume, 100.0 * rho) == Approx(10.0).epsilon(1e-14));
  }
}

TEST_CASE("Ur floors: the unsteady floor's length of the pseudo-time iteration", "[unit][flow]") {
  const double area = 1e-2, volume = 1e-4;
  FlowConfig c = unsteady_viscous(3e4, 0.043);
  const Vec5 q = free_stream(c.gas, Vec3(1, 0, 0));
  // Default L = 1: the floor of face_ur_floor, 1/(pi dt) = 7.4.
  CHECK(c.unsteady_floor_length == 1.0);
  CHECK(pseudo_time_ur_floor(c, q, area, volume) == face_ur_floor(c, q, area, volume));
  // L = 0.2: 0.2/(pi dt) = 1.48 in the pseudo-time iteration; the boundary conditions' and the
  // dissipation's floor keep L = 1.
  c.unsteady_floor_length = 0.2;
  CHECK(pseudo_time_ur_floor(c, q, area, volume) == Approx(0.2 / (M_PI * 0.043)).epsilon(1e-14));
  CHECK(face_ur_floor(c, q, area, volume) == Approx(1.0 / (M_PI * 0.043)).epsilon(1e-14));
  c.dissipation_floors = DissipationFloors::Preconditioner;
  CHECK(dissipation_ur_floor(c, q, area, volume, 0.0) ==
        Approx(1.0 / (M_PI * 0.043)).epsilon(1e-14));
  // L = 1e-4: 7.4e-4 falls below nu/dx = 1/(3e4 * 1e-2) = 3.3e-3; steady runs have no unsteady
  // floor whatever L.
  c.unsteady_floor_length = 1e-4;
  const double nu_dx = viscosity(c.gas, q[kT]) / density(c.gas, q) / 1e-2;
  CHECK(pseudo_time_ur_floor(c, q, area, volume) == Approx(nu_dx).epsilon(1e-14));
  c.unsteady_floor_length = 0.2;
  c.unsteady = false;
  CHECK(pseudo_time_ur_floor(c, q, area, volume) == Approx(nu_dx).epsilon(1e-14));
}

TEST_CASE("Ur floors: the far field's characteristics take the dissipation's floor by default",
          "[unit][flow]") {
  const double area = 1e-2, volume = 1e-4;
  FlowConfig c = unsteady_viscous(3e4, 0.043);
  const Vec5 q = free_stream(c.gas, Vec3(1, 0, 0));
  const double nu_dx = viscosity(c.gas, q[kT]) / density(c.gas, q) / 1e-2;
  // Default: the Roe dissipation's steady floors (nu/dx here), without 1/(pi dt) = 7.4.
  CHECK(c.far_field_ur == FarFieldUr::Dissipation);
  CHECK(boundary_ur_floor(c, q, area, volume) == Approx(nu_dx).epsilon(1e-14));
  // It follows the dissipation's mode: all floors with "preconditioner".
  c.dissipation_floors = DissipationFloors::Preconditioner;
  CHECK(boundary_ur_floor(c, q, area, volume) == Approx(1.0 / (M_PI * 0.043)).epsilon(1e-14));
  c.dissipation_floors = DissipationFloors::Steady;
  // Pseudo (before): face_ur_floor with the unsteady floor (L = 1 whatever L of the iteration).
  c.far_field_ur = FarFieldUr::Pseudo;
  c.unsteady_floor_length = 0.2;
  CHECK(boundary_ur_floor(c, q, area, volume) == Approx(1.0 / (M_PI * 0.043)).epsilon(1e-14));
  // Steady runs: the same floor either way.
  c.unsteady = false;
  const double pseudo = boundary_ur_floor(c, q, area, volume);
  c.far_field_ur = FarFieldUr::Dissipation;
  CHECK(boundary_ur_floor(c, q, area, volume) == pseudo);
  CHECK(pseudo == Approx(nu_dx).epsilon(1e-14));
}

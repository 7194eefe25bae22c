#pragma once
// Settings of the flow solver (layers 2-4), filled by the program from the case settings.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "solver/gas_model.hpp"
#include "solver/muscl.hpp"
#include "solver/roe.hpp"

namespace flapwing::solver {

// Which floors of the Weiss-Smith Ur enter the Roe dissipation (solver/residual.hpp,
// dissipation_ur_floor): Steady = eps U_inf, pressure jump and nu/dx (no unsteady floor);
// Inviscid = eps U_inf and pressure jump; Preconditioner = all floors of face_ur_floor.
enum class DissipationFloors { Inviscid, Steady, Preconditioner };

// Ur of the characteristic split of the far-field ghost states (solver/bc/farfield.hpp,
// solver/residual.hpp boundary_ur_floor): Dissipation = the floors of the Roe dissipation
// (DissipationFloors) of the boundary face, whose flux sees the ghost state; Pseudo = the
// pseudo-time preconditioner's floors with the unsteady floor L/(pi dt) (L = 1). Where a
// boundary layer or wake crosses the far field (|u - u_inf| = O(1)) the incoming acoustic wave
// gives the ghost a pressure jump of order rho Ur |u - u_inf|: with the unsteady floor (Ur = 32
// at dt = 0.01) p_g - p_i = -7.1 (7 dynamic heads) at the benchmark plate's outflow wall cell.
// Steady runs: the same floors either way.
enum class FarFieldUr { Pseudo, Dissipation };

// Implicit operator of the pseudo-time iteration (solver/af_adi.hpp): Block = AF-ADI with 5x5
// block-tridiagonal line solves (the paper's); Diagonal = the scalar-diagonal form of Pulliam &
// Chaussee (1981) on the preconditioned dual-time system (solver/diagonal_adi.hpp).
enum class ImplicitOperator { Block, Diagonal };

// Norm of the pseudo-time residual (ResidualNorms::total(): stop criteria, progress, Anderson's
// safeguard). Plain = sqrt of the sum of the five RMS of R/V; Scaled = each equation over its
// free-stream flux scale rho U, rho U^2, rho U H (H = c_p T + U^2/2, 6250.5 at M = 0.02). In the
// plain norm the energy residual, about H times the mass residual at low Mach, outweighs
// momentum by H, so the norm measures the mass equation only.
enum class ResidualNorm { Plain, Scaled };

// The settings of the flow solver. Its numerical settings have no defaults here: the program
// fills every field from the case settings (coupling/flow_setup.cpp), whose schema
// (io/settings_schema.cpp) is the one place of the defaults; tests and benchmarks set the fields
// themselves (tests/solver/recorded_config.hpp, tools/bench_plate.cpp). The fields below are
// value-initialised (zero, false, the first enumerator) only so that a forgotten one is caught
// by validate() instead of being undefined.
struct FlowConfig {
  GasModel gas;
  RoeSettings roe;
  MusclSettings muscl;
  bool second_order{};  // MUSCL reconstruction (false: first-order upwind)
  bool viscous{};       // Navier-Stokes (false: Euler; walls become slip walls)
  double cfl{};         // pseudo-time CFL number of the local time steps
  // Weight w of the viscous spectral radius in the local time steps,
  // dtau = CFL V / (lambda_inviscid + w lambda_viscous): a viscous von Neumann number CFL / w.
  // The thin-layer viscous Jacobians are implicit, so the viscous part need not limit dtau as
  // much as the convective one (Re 100 cavity: 500 -> 350 iterations to 5 decades at w = 0.5;
  // w = 0 stalls it). The converged solution does not depend on it.
  double viscous_time_step_weight{};
  // CFL ramp: the first cfl_ramp pseudo-iterations of a run go linearly from cfl_start to cfl
  // (an impulsive start on stretched wall grids needs small steps; 0: no ramp).
  double cfl_start{};
  long cfl_ramp{};
  // Weiss-Smith floor Ur >= eps U_inf (U_inf = 1).
  double ur_epsilon{};
  // Stagnation floor Ur >= K sqrt(2 |p - p_inf| / rho) (K = ur_stagnation; 0: off) in every Ur
  // (residual, Jacobians, N, local time steps, far field). By Bernoulli 2 (p0 - p)/rho = |u|^2, so
  // it is ~U_inf where the flow stagnates (|u| -> 0, p -> p0) and below |u| where |u| ~ U_inf: a
  // local form of Turkel's global cut-off Ur^2 >= K U_inf^2 (Ann. Rev. Fluid Mech. 31, 1999). With
  // eps = 1e-3 the AF-ADI diverges at stagnation points without it (tests/solver_flow: the
  // cylinder and the flat plate).
  double ur_stagnation{};
  DissipationFloors dissipation_floors{};
  // Length L of the unsteady floor Ur >= L/(pi dt) of the pseudo-time iteration only (N and the
  // local time steps; solver/residual.hpp, pseudo_time_ur_floor), in reference lengths. 1: the
  // domain's length of Venkateswaran & Merkle (1995), whose lowest-wavenumber modes the floor
  // conditions. It does not change the converged solution: the far field (FarFieldUr::Pseudo)
  // and the Roe dissipation (DissipationFloors::Preconditioner) keep face_ur_floor with L = 1.
  double unsteady_floor_length{};
  FarFieldUr far_field_ur{};
  // Order of the three factors of the block AF-ADI (directions 0 = i, 1 = j, 2 = k; the first
  // factor is solved first). The factorisation error, and so the pseudo-time iteration's
  // stability, depend on it; the converged solution does not. {0, 2, 1} (the wall-normal j
  // factor last) removes a CFL-20 instability of the 3D flat-plate benchmark. The diagonal
  // operator always sweeps i, j, k.
  std::array<int, 3> sweep_order{};
  // Dual time stepping: BDF2 in physical time (BDF1 on the first step), dt non-dimensional.
  bool unsteady{};
  double dt{};
  // Boundary data.
  Vec5 q_inf = Vec5::Zero();  // free-stream primitive state (far field, inlet velocity)
  double outlet_pressure{};   // static pressure of pressure outlets
  // Walls of these families slide with the given velocity (added to the grid velocity), e.g.
  // the lid of a driven cavity.
  std::vector<std::pair<std::string, Vec3>> wall_velocity;
  // Walls of these families are isothermal at the given temperature (others are adiabatic).
  std::vector<std::pair<std::string, double>> wall_temperature;
  double default_wall_temperature{};  // other walls: > 0 isothermal, 0 adiabatic
  // Implicit operator: thin-layer viscous Jacobians in the AF-ADI factors.
  bool implicit_viscous{};
  ImplicitOperator implicit{};
  // Impermeable walls: the mass component of the Roe flux through no-slip wall faces (Wall,
  // WallIsothermal) is set to its exact value, zero (walls slide tangentially with their grid).
  // The flux between the interior state and an isothermal ghost (T_g = 2 T_w - T_i, p_g = p_i)
  // carries mass wherever T_i != T_w and the face's normal velocity does not vanish, since
  // rho_g != rho_i; in a closed domain the steady equations then have no solution and the
  // residual stalls at that leak (Re 100 cavity: 1.150e-4, 5.75 decades). false: the plain
  // ghost-state flux; on the plunging flexible wing (moving walls) the exact zero costs 20 %
  // more pseudo-iterations for the same loads.
  bool impermeable_walls{};
  // Anderson acceleration of the pseudo-time iteration (solver/anderson.hpp): the number m of
  // previous updates mixed into each new one; 0 = off (the plain AF-ADI update).
  int anderson_depth{};
  ResidualNorm residual_norm{};
};

// InputError naming the field and its value when a setting is out of its range (a field left at
// zero: cfl, ur_epsilon, viscous_time_step_weight, unsteady_floor_length, a sweep order that is
// not a permutation of i, j, k, dt of an unsteady run, cfl_start of a ramp).
void validate(const FlowConfig& cfg);

}  // namespace flapwing::solver

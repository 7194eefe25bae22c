#pragma once
// Layer 2 of the flow solver: sweeps over one block through views. Each kernel takes sizes,
// metrics and arrays; ghosts must be filled before (boundary ghost states + halo exchange);
// no kernel communicates.
//   R = sum_faces F . S  -  sum_faces F_v . S  (+ physical time term),   eq. (1)
#include "mesh/field.hpp"
#include "mesh/metrics.hpp"
#include "solver/block_data.hpp"
#include "solver/flow_config.hpp"
#include "solver/viscous_flux.hpp"

namespace flapwing::solver {

struct BoundaryMap;  // solver/boundary.hpp

// Grid volume flux and face velocity of face (d, i, j, k) (zero on a grid at rest).
inline double face_vgn(const GridMotion& gm, const mesh::BlockMetrics& m, int d, int i, int j,
                       int k) {
  return gm.moving() ? gm.vgn[d][m.face_index(d, i, j, k)] : 0.0;
}

// Lower bound of the Weiss-Smith reference velocity of the pseudo-time preconditioner (N, local
// time steps; the far-field characteristics with FarFieldUr::Pseudo) at a face:
//   max(eps U_inf, sqrt(|dp|/rho), nu/dx, L/(pi dt))
// (Weiss & Smith 1995 sec. "Choice of Ur": the pressure-difference term keeps stagnation regions
// robust, where |u| -> 0 but the pressure varies by O(rho U^2), nu/dx conditions cells where
// diffusion dominates; Venkateswaran & Merkle 1995: L/(pi dt) conditions the dual-time system
// when the physical time step is small). dp: the pressure difference across the face (or the
// largest to a cell's neighbours).
double face_ur_floor(const FlowConfig& cfg, const Vec5& q, double area, double volume,
                     double dp = 0.0);
// The floor of the pseudo-time iteration alone (N and the local time steps): face_ur_floor with
// L = FlowConfig::unsteady_floor_length in L/(pi dt); equal to face_ur_floor with the default
// L = 1. It does not enter the residual, so the converged solution does not depend on it.
double pseudo_time_ur_floor(const FlowConfig& cfg, const Vec5& q, double area, double volume,
                            double dp = 0.0);
// Floor of the Ur of the far-field characteristics (ghost states and their Jacobians), by
// FlowConfig::far_field_ur: dissipation_ur_floor without a pressure jump (Dissipation, default:
// the Ur of the Roe dissipation of the boundary face that sees the ghost state) or
// face_ur_floor (Pseudo: with the unsteady floor L/(pi dt)).
double boundary_ur_floor(const FlowConfig& cfg, const Vec5& q, double area, double volume);
// Lower bound of Ur in the Roe dissipation Gamma |Gamma^-1 A| (and in its Jacobian), by
// FlowConfig::dissipation_floors:
//  - Steady (default): max(eps U_inf, sqrt(|dp|/rho), nu/dx), the Weiss-Smith Ur (WS95);
//    the unsteady floor L/(pi dt) stays in the pseudo-time preconditioner only. In the
//    dissipation it is 7.4 U_inf on the Heathcote case at 40 steps per period (|u| ~ U_inf) and
//    multiplies the velocity dissipation (coarse wing, first period: mean CT 0.174 -> 0.203).
//  - Inviscid: max(eps U_inf, sqrt(|dp|/rho)); nu/dx grows like 1/h and makes the pressure
//    dissipation of O(h^2) MUSCL jumps O(h) (MMS, Re 20, 16/32: pressure order 1.38 -> 1.70),
//    but the pseudo-time convergence of viscous-dominated cells slows (cavity Re 100: 4.4
//    instead of 5 decades in 2000 iterations) and the Stokes plate diverges.
//  - Preconditioner: face_ur_floor (one Ur for both).
double dissipation_ur_floor(const FlowConfig& cfg, const Vec5& q, double area, double volume,
                            double dp);

// Largest |p_neighbour - p| over the six face neighbours of cell (i, j, k) (ghosts filled).
double cell_pressure_jump(const mesh::CellView& q, int i, int j, int k);

// res = 0 on the interior, then adds the Roe fluxes (MUSCL states) of every face.
void inviscid_residual(const FlowConfig& cfg, const mesh::BlockMetrics& m, const GridMotion& gm,
                       const mesh::CellView& q, const mesh::CellView& res);

// The residual of a block in one sweep over the faces: inviscid_residual, then if cfg.viscous
// viscous_residual (F - F_v per face: the same residual to round-off; grad must hold the cell
// gradients with ghosts filled), then time_residual (added plane by plane once a plane's faces
// are done: the same sums). With cfg.impermeable_walls and the block's boundary map, the mass
// flux of its wall faces is zero (FlowConfig::impermeable_walls).
void block_residual(const FlowConfig& cfg, TimeLevels levels, const mesh::BlockMetrics& m,
                    const GridMotion& gm, const mesh::CellView& q, const mesh::CellView& grad,
                    const mesh::CellView& vw_n, const mesh::CellView& vw_nm1,
                    const mesh::CellView& res, const BoundaryMap* bmap = nullptr);

// Green-Gauss gradients of (u, v, w, T) on the interior cells (face values: two-cell averages).
void cell_gradients(const mesh::BlockMetrics& m, const mesh::CellView& q,
                    const mesh::CellView& grad);

// Gradient of (u, v, w, T) at the face between cells cl and cr (cell offsets): the mean of the
// two cell gradients with its component along the line of centres replaced by the difference.
PrimitiveGradient face_gradient(const mesh::BlockMetrics& m, const mesh::CellView& q,
                                const mesh::CellView& grad, long cl, long cr);

// Subtracts the viscous fluxes: face gradient = mean of the two cell gradients with the
// difference across the face replacing its component along the line of centres.
void viscous_residual(const FlowConfig& cfg, const mesh::BlockMetrics& m, const mesh::CellView& q,
                      const mesh::CellView& grad, const mesh::CellView& res);

// Adds the physical time derivative of V W (BDF1 or BDF2; eq. (1) first term).
void time_residual(const FlowConfig& cfg, TimeLevels levels, const mesh::BlockMetrics& m,
                   const mesh::CellView& q, const mesh::CellView& vw_n,
                   const mesh::CellView& vw_nm1, const mesh::CellView& res);

// V W of every interior cell (a physical time level).
void volume_times_conservative(const FlowConfig& cfg, const mesh::BlockMetrics& m,
                               const mesh::CellView& q, const mesh::CellView& vw);

// Local pseudo time steps dtau = CFL V / sum_d (|S_d| (|u'| + c') + w viscous radius),
// w = FlowConfig::viscous_time_step_weight.
void local_time_steps(const FlowConfig& cfg, const mesh::BlockMetrics& m, const GridMotion& gm,
                      const mesh::CellView& q, const mesh::CellView& dtau);

}  // namespace flapwing::solver

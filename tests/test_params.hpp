#pragma once
// Diagnosis parameters of the test programs, given on their command line (tests/test_main.cpp
// registers the option):
//   build/tests/solver_flow/flow_mms "[.long]" --param MMS_KAPPA=-1 --param MMS_GRIDS=32,64
//   build/tests/solver_flow/flow_cavity --param verbose          (a bare name means "1")
// Without parameters every case runs as recorded, which is what CTest runs. A parameter changes
// what a case computes (to locate a problem or to measure a variant), not what it checks, so a
// run with parameters is a diagnosis, not a test result. The names in use:
//
//   verbose               all flow cases: residual histories and tables (c_f, C_p)
//   flow_flat_plate       PLATE_H (far-field height, 0.5), PLATE_CFL, PLATE_NOPREC (plain Roe),
//                         PLATE_EPS (ur_epsilon), PLATE_STAG (ur_stagnation), PLATE_RAMP
//                         (iterations of a CFL ramp from 1), PLATE_ITER (iteration cap)
//   flow_diagonal_adi     CAV_IMPERMEABLE (0/1), PLATE_ITER, PLATE_DROP (decades)
//   flow_cavity           CAV_CFL, CAV_LIMITER (vanalbada, minmod, none), CAV_FIRST (first
//                         order), CAV_FIX, CAV_FIXC (entropy fixes), CAV_EPS, CAV_IMPERMEABLE,
//                         CAV_ANDERSON (depth), CAV_ADIABATIC (adiabatic walls), CAV_MAXIT,
//                         CAV_DROP, CAV_LOCATE (print the cells of the largest residuals)
//   flow_cylinder_mach    CYL_DEPTH (slab depth), CYL_STAG, CYL_FIRST, CYL_RAMP (as PLATE_RAMP),
//                         CYL_EPS, CYL_NOPREC, CYL_DIAG (diagonal operator), CYL_SWEEP (e.g. 102 =
//                         j i k),
//                         CYL_ITER, CYL_EFIX, CYL_EFIXC, CYL_LIM (limiter index), CYL_CFL,
//                         CYL_HISTORY (print every n-th residual), CYL_MODES ("i0,i1,j0,n": the
//                         iteration map of those cells, tests/solver_flow/iteration_map.hpp),
//                         CYL_MODES_CFL, CYL_DROP
//   flow_mms              MMS_BC (dirichlet, characteristic, charp), MMS_NOROT (no rotated
//                         block), MMS_AMP (grid bump amplitude), MMS_LINEAR_BUMP, MMS_BUMP_CUBED,
//                         MMS_RE, MMS_KAPPA, MMS_CFL, MMS_ITER, MMS_NOPREC, MMS_UR_EPS, MMS_DISS
//                         (steady, inviscid, precond), MMS_POUT (free outflow pressure),
//                         MMS_TAU_REGION / MMS_TAU_EQ (add the truncation error of a region and
//                         equations to the source), MMS_MASS_SOURCE, MMS_TRUNC_LAYERS,
//                         MMS_ERR_LAYERS (errors by distance from the boundary), MMS_GRIDS
//                         (e.g. 32,64), MMS_TRUNC_N (grid of the truncation check)
#include <cstdlib>

namespace flapwing::test {

// The value of --param NAME=VALUE ("1" for a bare --param NAME); nullptr when not given.
const char* param(const char* name);

// The parameter as a number, or fallback when not given.
inline double param_or(const char* name, double fallback) {
  const char* v = param(name);
  return v ? std::atof(v) : fallback;
}

}  // namespace flapwing::test

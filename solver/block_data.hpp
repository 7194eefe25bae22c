#pragma once
// Per-block arrays of the flow solver (layer 2 works on views of these).
#include <vector>

#include "mesh/deform_gcl.hpp"
#include "mesh/field.hpp"
#include "mesh/metrics.hpp"

namespace flapwing::solver {

inline constexpr int kNumGradients = 12;  // grad u, grad v, grad w, grad T (x, y, z each)

// Grid motion of a block (face grid fluxes and boundary face velocities): mesh/deform_gcl.hpp.
using GridMotion = mesh::GridMotion;

// q and grad have ghost layers (stencils read them); the others are interior-only (no ghosts:
// a third less memory on small pieces).
struct BlockFlow {
  mesh::CellField q;             // primitive (p, u, v, w, T), 2 ghost layers
  mesh::CellField grad;          // cell gradients of u, v, w, T (for viscous fluxes), ghosts filled
  mesh::CellField res;           // residual R (steady + physical time term)
  mesh::CellField dq;            // pseudo-time update
  mesh::CellField vw_n, vw_nm1;  // V W at physical time levels n and n-1 (BDF2)
  mesh::CellField dtau;          // local pseudo time step
  explicit BlockFlow(const mesh::Ijk& cells)
      : q(cells, 5),
        grad(cells, kNumGradients),
        res(cells, 5, 0.0, 0),
        dq(cells, 5, 0.0, 0),
        vw_n(cells, 5, 0.0, 0),
        vw_nm1(cells, 5, 0.0, 0),
        dtau(cells, 1, 0.0, 0) {}
};

// Time levels available for the physical time derivative.
enum class TimeLevels { Steady, Bdf1, Bdf2 };

}  // namespace flapwing::solver

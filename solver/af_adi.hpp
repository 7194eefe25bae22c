#pragma once
// Approximate factorisation - alternating direction implicit (AF-ADI) solve of one pseudo-time
// iteration of the preconditioned dual-time system (Cho et al. 2016 sec. 2, after Yoo & Lee
// 2012; Pulliam & Chaussee 1981 for the factorisation):
//   (N + d_i A) N^-1 (N + d_j B) N^-1 (N + d_k C) dQ = -R,
//   N = Gamma V / dtau + a0 V / dt (dW/dQ),  a0 = 3/2 (BDF2), 1 (BDF1), 0 (steady),
// with d_i A the first-order upwind flux Jacobians A+/A- of the faces (solver/flux_jacobian.hpp)
// plus thin-layer viscous Jacobians. Each factor is a block-tridiagonal (5x5) system along the
// grid lines of one direction; every line is copied into contiguous buffers for the solve.
// Physical boundaries enter through the ghost-state Jacobians; interfaces are explicit (the
// neighbour's update is taken as zero), so lines end at block and piece boundaries.
// FlowConfig::implicit = Diagonal solves the same factors in characteristic variables instead
// (solver/diagonal_adi.hpp, Pulliam & Chaussee 1981): scalar tridiagonal systems for the shear
// and entropy waves and 2x2 block tridiagonal systems for the acoustic pair.
#include "mesh/block.hpp"
#include "mesh/field.hpp"
#include "mesh/metrics.hpp"
#include "solver/block_data.hpp"
#include "solver/boundary.hpp"
#include "solver/flow_config.hpp"

namespace flapwing::solver {

struct AfAdiWork;  // line buffers, allocated once per block size

class AfAdi {
 public:
  AfAdi();
  ~AfAdi();
  AfAdi(AfAdi&&) noexcept;
  AfAdi& operator=(AfAdi&&) noexcept;
  // Solves for dq (interior) given res; q, dtau and metrics of the block.
  void solve(const FlowConfig& cfg, TimeLevels levels, const mesh::BlockMetrics& m,
             const GridMotion& gm, const BoundaryMap& bmap, const mesh::CellView& q,
             const mesh::CellView& dtau, const mesh::CellView& res, const mesh::CellView& dq);

 private:
  AfAdiWork* work_;
};

}  // namespace flapwing::solver

#pragma once
// The benchmark flat plate of the flow solver, shared by flapwing-bench-flow, flapwing-conv-study
// and the pseudo-time convergence test (tests/solver_flow/test_pseudo_convergence.cpp): a box [0,
// 1] x [0, 1] x [0, 0.5] of 32 x 96 x 64 cells (33 x 97 x 65 points, 196,608 cells), the no-slip
// plate on y = 0 from x = 0 (or behind a symmetry lead-in), far field on the x and y faces,
// symmetry planes at z = 0 and z = 0.5, first wall spacing 2e-4 with geometric stretching; Re = 1e5
// per unit length, M = 0.02, preconditioned, dual time stepping with dt = 0.01 on a grid whose
// interior nodes wiggle sinusoidally.
#include <vector>

#include "mesh/block.hpp"
#include "solver/flow_config.hpp"
#include "solver/flow_solver.hpp"

namespace flapwing::bench {

struct PlateGrid {
  int scale = 1;              // divide the cell counts (and multiply the wall spacing) by this
  int cells_k = 64;           // spanwise cells at full size
  mesh::Ijk blocks{1, 1, 1};  // split into blocks (mesh::BoxGridSpec::blocks)
  double lead_in = 0.0;       // symmetry strip of this length ahead of the plate on y = 0
};

// Geometric ratio r with first spacing h0 over n cells of total length L.
double stretch_ratio(double h0, double L, int n);

// The zones of the plate (one zone; with a lead-in its y = 0 face has two patches).
mesh::MultiBlock plate_zones(const PlateGrid& g);
int lead_in_cells(const PlateGrid& g);  // i cells of the lead-in
double first_spacing(const PlateGrid& g);

// The recorded configuration: M 0.02, Re 1e5, eps = 1e-3 (every recorded figure), CFL 20,
// unsteady with dt = 0.01, free stream along x, i-j-k factors, unsteady floor length 1, no
// Anderson mixing (every field set here: FlowConfig has no defaults).
solver::FlowConfig plate_config();

// The benchmark's deformation amplitude (flapwing-bench-flow --wiggle).
inline constexpr double kWiggleAmplitude = 1e-3;
// The grid deformation: x = x0 + amp sin(pi x) sin(pi y) sin(pi z / 0.5) (1, y, 1).
void wiggle(std::vector<double>& x, const std::vector<double>& x0, double amp);
// The amplitude of step s of the benchmark, amp sin(s / 2).
double wiggle_amplitude(double amp, int step);

// Calls fn(piece, i, j, k, e, |R_e / V|) for every equation e of every interior cell of the
// local pieces (the residual the last iteration started from).
template <class Fn>
void for_each_scaled_residual(const solver::FlowSolver& flow,
                              const std::vector<mesh::BlockMetrics>& metrics, Fn&& fn) {
  for (std::size_t l = 0; l < flow.blocks().size(); ++l) {
    const mesh::Ijk& n = metrics[l].cells;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          for (int e = 0; e < 5; ++e)
            fn(l, i, j, k, e,
               std::abs(flow.blocks()[l].res(i, j, k)[e]) / metrics[l].volume(i, j, k, 0));
  }
}

}  // namespace flapwing::bench

#pragma once
// Derived cell fields for post-processing (output.fields): vorticity, Q-criterion, pressure
// coefficient and Mach number of every interior cell of a block, from the primitive state and
// the grid metrics. A pure block sweep: q must have its ghost layers filled (boundary states
// and halos), as for a residual evaluation.
#include <string>
#include <vector>

#include "mesh/field.hpp"
#include "mesh/metrics.hpp"
#include "solver/gas_model.hpp"
#include "solver/types.hpp"

namespace flapwing::solver {

// Which groups of fields to compute (the choices of output.fields).
struct OutputFieldSet {
  bool vorticity = false;             // VorticityX, VorticityY, VorticityZ, VorticitySpan
  bool q_criterion = false;           // QCriterion
  bool pressure_coefficient = false;  // CoefPressure
  bool mach = false;                  // Mach
  bool empty() const { return !(vorticity || q_criterion || pressure_coefficient || mach); }
  // From the words of output.fields ("vorticity", "q_criterion", "pressure_coefficient",
  // "mach"); an unknown word is an InputError naming it.
  static OutputFieldSet parse(const std::vector<std::string>& words);
};

// Field names in output order (CGNS SIDS names where SIDS has one).
std::vector<std::string> output_field_names(const OutputFieldSet& set);

// Scales from the non-dimensional solver to the output units.
struct OutputScales {
  double rate = 1.0;         // U / L, 1/s: vorticity in 1/s, Q in 1/s^2
  Vec3 span{0.0, 1.0, 0.0};  // unit vector of VorticitySpan
};

// Fills out (interior cells, nvar = output_field_names(set).size()) for one block.
//   velocity gradient G = grad u by Green-Gauss with two-cell face averages (cell_gradients);
//   vorticity w = curl u; Q = (|W|^2 - |S|^2) / 2 with S, W the symmetric and antisymmetric
//   parts of G (Hunt, Wray & Moin 1988, CTR-S88 p. 193); C_p = (p - p_inf) / (rho U^2 / 2);
//   Mach = |u| / c.
void output_fields(const GasModel& gas, const mesh::BlockMetrics& m, const mesh::CellView& q,
                   const OutputFieldSet& set, const OutputScales& scales,
                   const mesh::CellView& out);

}  // namespace flapwing::solver

// The settings schema: every key flapwing reads, its type, default, range and unit.
// Later modules add their sections here.
#include <limits>

#include "io/settings.hpp"

namespace flapwing::io {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

const std::vector<KeySpec>& settings_schema() {
  using T = KeyType;
  static const std::vector<KeySpec> schema = {
      {"case.title", T::String, "\"\"", -kInf, kInf, {}, "free text shown in logs and outputs"},
      // Flow conditions (non-dimensional by the free stream; dimensional values convert loads).
      {"flow.mach", T::Real, "0.05", 1e-4, 0.95, {}, "free-stream Mach number"},
      {"flow.reynolds", T::Real, "1.0e4", 1e-3, 1e9, {}, "Reynolds number U L / nu"},
      {"flow.prandtl", T::Real, "0.72", 1e-3, 1e3, {}, "Prandtl number"},
      {"flow.gamma", T::Real, "1.4", 1.01, 2.0, {}, "ratio of specific heats"},
      {"flow.viscosity", T::String, "\"constant\"", -kInf, kInf,
       {"constant", "sutherland", "inviscid"}, "viscosity law"},
      {"flow.sutherland_ratio", T::Real, "0.3831", 0.0, 10.0, {},
       "Sutherland constant over free-stream temperature S / T_inf (110.4 K / 288.15 K)"},
      {"flow.angle_of_attack", T::Real, "0.0", -90.0, 90.0, {},
       "free-stream angle in the x-z plane, degrees"},
      {"flow.sideslip", T::Real, "0.0", -90.0, 90.0, {},
       "free-stream angle in the x-y plane, degrees"},
      {"flow.length", T::Real, "1.0", 1e-9, 1e9, {},
       "reference length L in grid units (grid coordinates are metres)"},
      {"flow.velocity", T::Real, "1.0", 1e-9, 1e9, {}, "free-stream speed U, m/s"},
      {"flow.density", T::Real, "1.0", 1e-9, 1e9, {}, "free-stream density rho, kg/m^3"},
      // Output.
      {"output.directory", T::String, "\".\"", -kInf, kInf, {}, "where outputs are written"},
      {"output.prefix", T::String, "\"flapwing\"", -kInf, kInf, {}, "file name prefix"},
      {"output.checkpoint_keep", T::Integer, "3", 1, 1000, {}, "checkpoints kept on disk"},
      // Partition.
      {"partition.min_pieces", T::Integer, "0", 0, 1e6, {},
       "cut zones into at least this many pieces (0: as the rank count needs); fix it to get "
       "identical results on any rank count"},
      {"partition.max_imbalance", T::Real, "0.10", 0.0, 10.0, {},
       "allowed load imbalance, max / mean - 1"},
      {"partition.min_cells", T::Integer, "4", 2, 1e6, {},
       "a cut never leaves fewer cells than this in the cut direction"},
  };
  return schema;
}

}  // namespace flapwing::io

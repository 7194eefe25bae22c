#include "tools/bench_plate.hpp"

#include <algorithm>
#include <cmath>

#include "mesh/box_grid.hpp"

namespace flapwing::bench {

double stretch_ratio(double h0, double L, int n) {
  double lo = 1.0 + 1e-12, hi = 2.0;
  for (int it = 0; it < 200; ++it) {
    const double r = 0.5 * (lo + hi);
    (L * (r - 1.0) / (std::pow(r, n) - 1.0) > h0 ? lo : hi) = r;
  }
  return 0.5 * (lo + hi);
}

namespace {
mesh::BoxGridSpec plate_spec(const PlateGrid& g) {
  mesh::BoxGridSpec spec;
  spec.lo = {0.0, 0.0, 0.0};
  spec.hi = {1.0, 1.0, 0.5};
  spec.cells = {32 / g.scale, 96 / g.scale, std::max(1, g.cells_k / g.scale)};
  spec.blocks = g.blocks;
  spec.stretch = {1.0, stretch_ratio(2e-4 * g.scale, 1.0, spec.cells[1]), 1.0};
  for (auto& bc : spec.bc) bc = {mesh::BcKind::Farfield, "farfield"};
  spec.bc[2] = {mesh::BcKind::Wall, "plate"};
  spec.bc[4] = spec.bc[5] = {mesh::BcKind::Symmetry, "side"};
  return spec;
}
}  // namespace

int lead_in_cells(const PlateGrid& g) {
  const mesh::BoxGridSpec spec = plate_spec(g);
  return int(std::lround(g.lead_in * spec.cells[0] / (spec.hi[0] - spec.lo[0])));
}

double first_spacing(const PlateGrid& g) {
  const mesh::BoxGridSpec spec = plate_spec(g);
  const double r = spec.stretch[1];
  return spec.hi[1] * (r - 1) / (std::pow(r, spec.cells[1]) - 1);
}

mesh::MultiBlock plate_zones(const PlateGrid& g) {
  const mesh::BoxGridSpec spec = plate_spec(g);
  mesh::MultiBlock zones = mesh::make_box_grid(spec);
  // Optional lead-in: the j = 0 face split as tests/solver_flow/test_flat_plate.cpp does, a
  // symmetry strip over the first n_lead i cells and the plate behind it (uniform x spacing).
  const int n_lead = lead_in_cells(g);
  if (n_lead > 0) {
    auto& blk = zones.blocks[0];
    for (auto& p : blk.patches)
      if (p.face == mesh::Face::JMin) p.range.lo[0] = n_lead;
    blk.patches.push_back({"lead-in",
                           "side",
                           mesh::BcKind::Symmetry,
                           mesh::Face::JMin,
                           {{0, 0, 0}, {n_lead, 0, spec.cells[2]}}});
  }
  return zones;
}

solver::FlowConfig plate_config() {
  solver::FlowConfig cfg;
  cfg.gas.mach = 0.02;
  cfg.gas.reynolds = 1e5;
  cfg.second_order = cfg.viscous = cfg.implicit_viscous = true;
  cfg.impermeable_walls = false;
  // The recorded pseudo-time iteration: CFL 20 from the first iteration, the viscous radius at
  // half weight, the unsteady floor's length 1, no Anderson mixing, i-j-k factors.
  cfg.cfl = 20.0;
  cfg.cfl_start = 0.0;
  cfg.cfl_ramp = 0;
  cfg.viscous_time_step_weight = 0.5;
  cfg.unsteady_floor_length = 1.0;
  cfg.anderson_depth = 0;
  cfg.sweep_order = {0, 1, 2};
  cfg.implicit = solver::ImplicitOperator::Block;
  cfg.residual_norm = solver::ResidualNorm::Plain;
  // Ur floors: eps = 1e-3 (every recorded figure), no stagnation floor, the steady floors in
  // the Roe dissipation and in the far field.
  cfg.ur_epsilon = 1e-3;
  cfg.ur_stagnation = 0.0;
  cfg.dissipation_floors = solver::DissipationFloors::Steady;
  cfg.far_field_ur = solver::FarFieldUr::Dissipation;
  cfg.unsteady = true;
  cfg.dt = 0.01;
  cfg.q_inf = solver::free_stream(cfg.gas, solver::Vec3(1, 0, 0));
  return cfg;
}

void wiggle(std::vector<double>& x, const std::vector<double>& x0, double amp) {
  for (std::size_t n = 0; n < x.size(); n += 3) {
    const double sx = x0[n], sy = x0[n + 1], sz = x0[n + 2] / 0.5;
    const double bump = std::sin(M_PI * sx) * std::sin(M_PI * sy) * std::sin(M_PI * sz);
    x[n] = x0[n] + amp * bump;
    x[n + 1] = x0[n + 1] + amp * bump * sy;
    x[n + 2] = x0[n + 2] + amp * bump;
  }
}

double wiggle_amplitude(double amp, int step) {
  return amp * std::sin(0.5 * step);
}

}  // namespace flapwing::bench

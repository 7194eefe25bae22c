// Pseudo-time convergence study on the benchmark flat plate (tools/bench_flow.cpp:
// Re = 1e5 per unit length, M = 0.02, first wall spacing 2e-4 x scale; here on a grid at rest,
// optionally split into blocks): prints the residual norms of every pseudo-iteration per
// equation and the cell of the largest |R/V|, the drop per iteration and the iterations to two
// decades, with switches for the numerics that set the rate (CFL, physical time step,
// preconditioning, MUSCL, implicit viscous terms, block interfaces).
//   build/tools/flapwing-conv-study --scale 2 --cfl 20 --verbose 5 [--bi 2] [--steady] ...
#include <CLI/CLI.hpp>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "mesh/comm.hpp"
#include "mesh/halo.hpp"
#include "mesh/partition.hpp"
#include "solver/flow_solver.hpp"
#include "solver/inviscid_flux.hpp"
#include "solver/residual_kernels.hpp"
#include "tools/bench_plate.hpp"

using namespace flapwing;

namespace {

struct Options {
  int steps = 2, iterations = 30, scale = 2, verbose = 0;
  mesh::Ijk blocks{1, 1, 1};
  double cfl = 20.0, dt = 0.01, mach = 0.02, ur_epsilon = 1e-3;
  bool steady = false, no_precondition = false, first_order = false, euler = false,
       no_implicit_viscous = false;
  std::string implicit = "block";
  double floor_length = 1.0;
  std::string far_field_ur = "dissipation";
  bool mass_faces = false;
};

mesh::MultiBlock plate_grid(const Options& o) {
  bench::PlateGrid g;
  g.scale = o.scale;
  g.blocks = o.blocks;
  return bench::plate_zones(g);
}

solver::FlowConfig plate_config(const Options& o) {
  solver::FlowConfig cfg = bench::plate_config();
  cfg.gas.mach = o.mach;
  cfg.cfl = o.cfl;
  cfg.ur_epsilon = o.ur_epsilon;
  cfg.implicit = o.implicit == "diagonal" ? solver::ImplicitOperator::Diagonal
                                          : solver::ImplicitOperator::Block;
  cfg.unsteady = !o.steady;
  cfg.dt = o.dt;
  cfg.unsteady_floor_length = o.floor_length;
  cfg.far_field_ur = o.far_field_ur == "dissipation" ? solver::FarFieldUr::Dissipation
                                                     : solver::FarFieldUr::Pseudo;
  cfg.roe.precondition = !o.no_precondition;
  cfg.second_order = !o.first_order;
  cfg.viscous = !o.euler;
  cfg.implicit_viscous = !o.no_implicit_viscous;
  cfg.q_inf = solver::free_stream(cfg.gas, solver::Vec3(1, 0, 0));
  return cfg;
}

// The local cell with the largest |R_e / V| over all equations.
std::string largest_residual(const solver::FlowSolver& flow,
                             const std::vector<mesh::BlockMetrics>& metrics) {
  double best = 0.0;
  std::ostringstream o;
  bench::for_each_scaled_residual(flow, metrics,
                                  [&](std::size_t l, int i, int j, int k, int e, double r) {
                                    if (r <= best) return;
                                    best = r;
                                    o.str("");
                                    o << "max |R/V| " << r << " piece " << l << " cell (" << i
                                      << ", " << j << ", " << k << ") equation " << e;
                                  });
  return o.str();
}

// The mass fluxes (first-order Roe: central part and dissipation) of the six faces of the cell
// with the largest |R_mass / V| (diagnostic of where the mass residual comes from).
std::string mass_faces(solver::FlowSolver& flow, const std::vector<mesh::BlockMetrics>& metrics,
                       const solver::FlowConfig& cfg) {
  flow.residual();  // ghosts and residual of the current state
  double best = -1.0;
  std::size_t bl = 0;
  mesh::Ijk at{};
  for (std::size_t l = 0; l < flow.blocks().size(); ++l) {
    const mesh::Ijk& n = metrics[l].cells;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const double r =
              std::abs(flow.blocks()[l].res(i, j, k)[0]) / metrics[l].volume(i, j, k, 0);
          if (r > best) best = r, bl = l, at = {i, j, k};
        }
  }
  const mesh::BlockMetrics& m = metrics[bl];
  const mesh::CellView q = const_cast<solver::BlockFlow&>(flow.blocks()[bl]).q.view();
  const solver::kernels::Constants kc(cfg);
  std::ostringstream o;
  o << "mass R/V " << best << " at (" << at[0] << "," << at[1] << "," << at[2] << ") V "
    << m.volume(at[0], at[1], at[2], 0) << "; faces (central, dissipation)/V:";
  for (int d = 0; d < 3; ++d)
    for (int hi = 0; hi < 2; ++hi) {
      mesh::Ijk f = at;
      f[d] += hi;
      const long cr = q.cell(f[0], f[1], f[2]), cl = cr - q.stride(d);
      const Eigen::Map<const solver::Vec5> q0(q.data + cl * 5), q1(q.data + cr * 5);
      const Eigen::Map<const solver::Vec3> S(m.face(d, f[0], f[1], f[2]));
      const double area = S.norm();
      const double floor2 = solver::kernels::ur_floor2(
          kc, cfg, 0.5 * (q0 + q1), area, 0.5 * (m.volume.raw()[cl] + m.volume.raw()[cr]),
          q1[0] - q0[0], false);
      const solver::Vec5 fr = solver::kernels::roe_flux(kc, cfg.roe, q0, q1, S, area, 0.0, floor2);
      const solver::Vec5 fc = 0.5 * (solver::inviscid_flux(cfg.gas, q0, S, 0.0) +
                                     solver::inviscid_flux(cfg.gas, q1, S, 0.0));
      const double sg = (hi ? 1.0 : -1.0) / m.volume(at[0], at[1], at[2], 0);
      o << " d" << d << (hi ? "+" : "-") << " (" << sg * fc[0] << ", " << sg * (fr[0] - fc[0])
        << ", dp " << q1[0] - q0[0] << ")";
    }
  return o.str();
}

void run_step(solver::FlowSolver& flow, const std::vector<mesh::BlockMetrics>& metrics,
              const Options& o, int step) {
  if (!o.steady) flow.start_time_step();
  double first = 0.0, last = 0.0;
  int to_two = -1;
  for (int it = 0; it < o.iterations; ++it) {
    const solver::ResidualNorms r = flow.iterate();
    if (it == 0) first = r.total();
    last = r.total();
    if (to_two < 0 && last <= 1e-2 * first) to_two = it;
    if (o.verbose > 0 && (it % o.verbose == 0 || it == o.iterations - 1)) {
      std::cout << "  it " << it << " total " << std::setprecision(4) << r.total()
                << "  mass, momentum, energy";
      for (double e : r.rms) std::cout << " " << e;
      std::cout << "  " << largest_residual(flow, metrics) << "\n";
      if (o.mass_faces) std::cout << "    " << mass_faces(flow, metrics, flow.config()) << "\n";
    }
  }
  const double drop = std::log10(first / last);
  std::cout << "step " << step << ": drop " << std::setprecision(3) << drop << " decades in "
            << o.iterations << " iterations (" << drop / (o.iterations - 1)
            << " per iteration), 2 decades after "
            << (to_two < 0 ? "more than " + std::to_string(o.iterations) : std::to_string(to_two))
            << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  mesh::MpiSession mpi(argc, argv);
  const mesh::Comm comm = mesh::Comm::world();
  CLI::App app{"flapwing pseudo-time convergence study (flat plate of the flow benchmark)"};
  Options o;
  app.add_option("--steps", o.steps, "physical time steps")->capture_default_str();
  app.add_option("--iterations", o.iterations, "pseudo-iterations per step")->capture_default_str();
  app.add_option("--cfl", o.cfl, "pseudo-time CFL")->capture_default_str();
  app.add_option("--dt", o.dt, "physical time step")->capture_default_str();
  app.add_flag("--steady", o.steady, "steady (no physical time term)");
  app.add_option("--mach", o.mach, "free-stream Mach number")->capture_default_str();
  app.add_option("--ur-epsilon", o.ur_epsilon, "Ur floor eps U_inf")->capture_default_str();
  app.add_flag("--no-precondition", o.no_precondition, "standard Roe (Ur = c)");
  app.add_option("--scale", o.scale, "divide the cell counts by this")->capture_default_str();
  app.add_option("--bi", o.blocks[0], "blocks along x (explicit interfaces)");
  app.add_option("--bj", o.blocks[1], "blocks along y (wall normal)");
  app.add_option("--verbose", o.verbose, "print every n-th iteration (0: none)");
  app.add_flag("--first-order", o.first_order, "first-order residual");
  app.add_flag("--euler", o.euler, "inviscid");
  app.add_flag("--no-implicit-viscous", o.no_implicit_viscous, "no viscous Jacobians");
  app.add_option("--floor-length", o.floor_length,
                 "length L of the pseudo-time unsteady floor Ur >= L/(pi dt)")
      ->check(CLI::PositiveNumber);
  app.add_option("--far-field-ur", o.far_field_ur,
                 "Ur of the far-field characteristics: pseudo or dissipation")
      ->check(CLI::IsMember({"pseudo", "dissipation"}))
      ->capture_default_str();
  app.add_flag("--mass-faces", o.mass_faces,
               "with --verbose: the first-order mass fluxes of the six faces of the cell with the "
               "largest mass |R/V| (at the state after the iteration)");
  app.add_option("--implicit", o.implicit, "implicit operator")
      ->check(CLI::IsMember({"block", "diagonal"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const mesh::MultiBlock zones = plate_grid(o);
  mesh::PartitionOptions po;
  po.ranks = comm.size();
  const mesh::Partition part = mesh::partition(zones, po, comm.rank());
  const mesh::HaloExchange halo(part, comm);
  std::vector<mesh::BlockMetrics> metrics;
  for (int p : part.local) metrics.push_back(mesh::compute_metrics(part.pieces.blocks[p]));
  mesh::exchange_ghost_geometry(metrics, halo);
  const solver::FlowConfig cfg = plate_config(o);
  solver::FlowSolver flow(part, halo, comm, cfg);
  flow.set_geometry(&metrics, nullptr);
  flow.set_uniform_state(cfg.q_inf);
  if (comm.is_root()) std::cout << part.summary() << "\n";
  for (int s = 1; s <= o.steps; ++s) run_step(flow, metrics, o, s);
  return 0;
}

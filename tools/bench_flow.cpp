// Benchmark of the flow solver: a 3D laminar flat plate of 33 x 97 x 65 points
// (196,608 cells), Re = 1e5 per unit length, first wall spacing 2e-4, M = 0.02, preconditioned,
// dual time stepping on a deforming grid (the interior nodes wiggle sinusoidally).
// Prints microseconds per cell and pseudo-iteration, peak memory per cell, and the pseudo-
// iterations a physical step needs for a two-decade residual drop.
//   mpirun -np 1 build/tools/flapwing-bench-flow [--steps 3] [--max-iterations 30] [--scale 1]
//   mpirun -np 2 build/tools/flapwing-bench-flow            (parallel efficiency: compare)
//   ... --sweep-order ikj --cfl 60 --floor-length 0.05 --anderson 3   (the fastest measured
//       pseudo-time settings: two decades of the scaled residual in 3 sub-iterations;
//       tools/FIGURES.md)
#include <sys/resource.h>
#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "mesh/comm.hpp"
#include "mesh/halo.hpp"
#include "mesh/moving_grid.hpp"
#include "mesh/partition.hpp"
#include "solver/flow_solver.hpp"
#include "tools/bench_plate.hpp"

using namespace flapwing;

namespace {

// "0.67 decades per iteration" (two significant digits).
std::string per_iteration(double decades) {
  std::ostringstream o;
  o << std::setprecision(2) << decades << " decades per iteration";
  return o.str();
}

// CPU time of this process (s): on a shared machine a steadier measure than wall time.
double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// "e: |R/V| (i, j, k)" of the largest |R_e / V| of every equation e on this rank's pieces
// (piece-local cell indices; the residual the last iteration started from).
std::string largest_residuals(const solver::FlowSolver& flow,
                              const std::vector<mesh::BlockMetrics>& metrics, int i_lead) {
  double best[5] = {0, 0, 0, 0, 0};
  mesh::Ijk where[5]{};
  std::size_t piece[5] = {0, 0, 0, 0, 0};
  bench::for_each_scaled_residual(flow, metrics,
                                  [&](std::size_t l, int i, int j, int k, int e, double r) {
                                    if (r <= best[e]) return;
                                    best[e] = r;
                                    where[e] = {i, j, k};
                                    piece[e] = l;
                                  });
  // Where the mass norm sits: shares of the sum of (R/V)^2 by wall-normal band and by i band
  // (i_lead: the plate's first cell; one piece along i assumed, as with 1 rank).
  const int jb[4] = {1, 4, 16, 1 << 30};
  double sj[4] = {0, 0, 0, 0}, si[3] = {0, 0, 0}, all = 0.0;
  for (std::size_t l = 0; l < flow.blocks().size(); ++l) {
    const mesh::Ijk& n = metrics[l].cells;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const double r = flow.blocks()[l].res(i, j, k)[0] / metrics[l].volume(i, j, k, 0);
          int b = 0;
          while (j >= jb[b]) ++b;
          sj[b] += r * r;
          si[i >= i_lead && i < i_lead + 2 ? 0 : (i >= n[0] - 2 ? 2 : 1)] += r * r;
          all += r * r;
        }
  }
  std::ostringstream o;
  o << std::setprecision(2) << " mass share j 0 / 1-3 / 4-15 / 16+: " << sj[0] / all << " "
    << sj[1] / all << " " << sj[2] / all << " " << sj[3] / all
    << "; i in the plate's first 2 / others / last 2: " << si[0] / all << " " << si[1] / all << " "
    << si[2] / all << ";";
  for (int e = 0; e < 5; ++e)
    o << " " << e << ": " << std::setprecision(3) << best[e] << " (" << where[e][0] << ", "
      << where[e][1] << ", " << where[e][2] << ")" << (piece[e] ? " piece " : "")
      << (piece[e] ? std::to_string(piece[e]) : "");
  return o.str();
}

// Peak resident memory of this process so far (getrusage's ru_maxrss, KiB on Linux).
double peak_rss_bytes() {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) * 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  mesh::MpiSession mpi(argc, argv);
  const mesh::Comm comm = mesh::Comm::world();
  CLI::App app{"flapwing flow-solver benchmark (3D laminar flat plate, deforming grid)"};
  int steps = 3, max_it = 30, scale = 1, warmup = 0, anderson = 0;
  double cfl = 20.0;
  bool history = false, locate = false;
  std::string implicit = "block";
  double floor_length = 1.0;
  double dt = 0.01;
  app.add_option("--dt", dt, "physical time step (0.01 as recorded)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--steps", steps, "physical time steps")->capture_default_str();
  app.add_option("--max-iterations", max_it, "pseudo iterations per step")->capture_default_str();
  app.add_option("--cfl", cfl, "pseudo-time CFL")->capture_default_str();
  app.add_option("--warmup", warmup, "untimed steady iterations first (a developed flow)")
      ->capture_default_str();
  app.add_option("--scale", scale, "divide the cell counts by this (quick runs)")
      ->capture_default_str();
  app.add_flag("--history", history,
               "print every pseudo-iteration's residual norm to 17 digits (to compare builds)");
  app.add_flag("--locate", locate,
               "with --history: the largest |R/V| per equation and its cell (rank 0's pieces)");
  app.add_option("--implicit", implicit,
                 "implicit operator: block (5x5 block AF-ADI) or diagonal (scalar-diagonal AF-ADI)")
      ->check(CLI::IsMember({"block", "diagonal"}))
      ->capture_default_str();
  std::string far_field_ur = "dissipation";
  app.add_option("--far-field-ur", far_field_ur,
                 "Ur of the far-field characteristics: dissipation or pseudo (before)")
      ->check(CLI::IsMember({"pseudo", "dissipation"}))
      ->capture_default_str();
  app.add_option("--floor-length", floor_length,
                 "length L of the pseudo-time unsteady floor Ur >= L/(pi dt)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  double lead_in = 0.0;
  app.add_option("--lead-in", lead_in,
                 "symmetry strip of this length ahead of the plate on y = 0 (the plate then starts "
                 "at x = lead-in, not at the inflow far field; 0: the benchmark as recorded)")
      ->check(CLI::Range(0.0, 0.9))
      ->capture_default_str();
  // Diagnostics of the mass stall (these change the converged solution): the residual's order and
  // the MUSCL limiter.
  std::string sweep_order = "ijk";
  app.add_option("--sweep-order", sweep_order,
                 "order of the block AF-ADI factors (FlowConfig::sweep_order): ijk as recorded, "
                 "ikj (wall-normal last) etc.")
      ->check(CLI::IsMember({"ijk", "ikj", "jik", "jki", "kij", "kji"}))
      ->capture_default_str();
  int cells_k = 64;
  app.add_option("--anderson", anderson, "Anderson acceleration depth (0: off)")
      ->capture_default_str();
  app.add_option("--cells-k", cells_k, "spanwise cells at full size (diagnostic; 64 as recorded)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  double wiggle_amp = bench::kWiggleAmplitude;
  app.add_option("--wiggle", wiggle_amp, "amplitude of the grid deformation (0: grid at rest)")
      ->capture_default_str();
  bool first_order = false;
  std::string limiter = "van-albada";
  double va_eps2 = 0.0;
  app.add_flag("--first-order", first_order, "first-order upwind residual (diagnostic)");
  app.add_option("--limiter", limiter, "MUSCL limiter (diagnostic): van-albada, minmod or none")
      ->check(CLI::IsMember({"van-albada", "minmod", "none"}))
      ->capture_default_str();
  app.add_option("--van-albada-eps2", va_eps2, "van Albada's eps^2 (diagnostic; 0: strict TVD)")
      ->capture_default_str();
  bool impermeable = false;
  double ur_epsilon = 1e-3;
  app.add_option("--ur-epsilon", ur_epsilon,
                 "Weiss-Smith floor Ur >= eps U_inf (1e-3 as recorded; the program's default is 1)")
      ->capture_default_str();
  app.add_flag("--impermeable-walls", impermeable,
               "zero the wall faces' mass flux (numerics.impermeable_walls; off as recorded)");
  CLI11_PARSE(app, argc, argv);
  // The process's footprint before any grid or flow array exists (program, libraries, MPI):
  // the peak memory minus it, per cell, is what the solver itself needs.
  const double rss_start = peak_rss_bytes();

  bench::PlateGrid plate;
  plate.scale = scale;
  plate.cells_k = cells_k;
  plate.lead_in = lead_in;
  mesh::MultiBlock zones = bench::plate_zones(plate);
  const int n_lead = bench::lead_in_cells(plate);
  mesh::PartitionOptions po;
  po.ranks = comm.size();
  mesh::Partition part = mesh::partition(zones, po, comm.rank());
  // The whole grid is on every rank until here; the pieces keep their own nodes, so the peak
  // memory per cell is that of a rank's share (on 2 ranks the zone was 48 bytes per local cell).
  const long cells = zones.num_cells();
  const mesh::Ijk plate_cells = zones.blocks[0].cells;
  zones = mesh::MultiBlock{};
  mesh::HaloExchange halo(part, comm);
  mesh::MovingGrid grid(part, halo);  // metrics now, grid motion from the first step on
  const std::vector<mesh::BlockMetrics>& metrics = grid.metrics();

  solver::FlowConfig cfg = bench::plate_config();
  cfg.cfl = cfl;
  cfg.ur_epsilon = ur_epsilon;  // 1e-3 in every recorded figure
  cfg.implicit =
      implicit == "diagonal" ? solver::ImplicitOperator::Diagonal : solver::ImplicitOperator::Block;
  cfg.second_order = !first_order;
  for (int a = 0; a < 3; ++a) cfg.sweep_order[a] = sweep_order[a] - 'i';
  cfg.muscl.limiter = limiter == "none"     ? solver::Limiter::None
                      : limiter == "minmod" ? solver::Limiter::Minmod
                                            : solver::Limiter::VanAlbada;
  cfg.muscl.van_albada_eps2 = va_eps2;
  cfg.dt = dt;
  cfg.anderson_depth = anderson;
  cfg.impermeable_walls = impermeable;
  cfg.unsteady_floor_length = floor_length;
  cfg.far_field_ur =
      far_field_ur == "dissipation" ? solver::FarFieldUr::Dissipation : solver::FarFieldUr::Pseudo;
  solver::FlowSolver flow(part, halo, comm, cfg);
  flow.set_geometry(grid);
  flow.set_uniform_state(cfg.q_inf);
  std::vector<std::vector<double>> x0, x;
  for (int p : part.local) x0.push_back(part.pieces.blocks[p].xyz);
  x = x0;

  // The norm with each equation over its free-stream flux scale (rho U, rho U^2, rho U H,
  // H_inf = c_p T_inf + U^2/2 = 6250.5 at M 0.02; solver::ResidualNorm::Scaled): the energy
  // residual is about H times the mass residual at low Mach and dominates the plain total.
  const double h_inf = cfg.gas.cp() * cfg.q_inf[solver::kT] + 0.5;
  auto scaled = [h_inf](solver::ResidualNorms r) {
    r.weight = {1.0, 1.0, 1.0, 1.0, 1.0 / h_inf};
    return r.total();
  };
  if (comm.is_root())
    std::cout << "flat plate " << plate_cells[0] + 1 << " x " << plate_cells[1] + 1 << " x "
              << plate_cells[2] + 1 << " points, " << cells << " cells, " << comm.size()
              << " ranks (" << part.summary() << "), first spacing " << bench::first_spacing(plate)
              << (n_lead > 0 ? ", symmetry lead-in of " + std::to_string(n_lead) + " i cells" : "")
              << "\n";
  if (warmup > 0) {
    flow.config().unsteady = false;
    const auto rep = flow.solve(warmup, 99.0);
    flow.config().unsteady = true;
    if (comm.is_root())
      std::cout << "warm-up: " << warmup << " steady iterations, drop " << std::setprecision(3)
                << rep.drop_decades() << " decades\n";
  }
  double t_iter = 0.0, t_cpu = 0.0;
  long iterations = 0;
  for (int s = 1; s <= steps; ++s) {
    flow.start_time_step();
    for (std::size_t l = 0; l < x.size(); ++l)
      bench::wiggle(x[l], x0[l], bench::wiggle_amplitude(wiggle_amp, s));
    grid.advance(x, cfg.dt);
    comm.barrier();
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    int to_two = -1, to_two_scaled = -1;
    double first = 0.0, last = 0.0;
    solver::ResidualNorms first_eq, last_eq;
    for (int it = 0; it < max_it; ++it) {
      const solver::ResidualNorms norms = flow.iterate();
      const double r = norms.total();
      if (history && comm.is_root()) {
        std::cout << "history " << s << " " << it << " " << std::setprecision(17) << r;
        for (double e : norms.rms) std::cout << " " << std::setprecision(6) << e;
        if (locate) std::cout << "  max" << largest_residuals(flow, metrics, n_lead);
        std::cout << "\n";
      }
      if (it == 0) first = r, first_eq = norms;
      last = r;
      last_eq = norms;
      if (to_two < 0 && r <= 1e-2 * first) to_two = it;
      if (to_two_scaled < 0 && scaled(norms) <= 1e-2 * scaled(first_eq)) to_two_scaled = it;
    }
    t_cpu += comm.max(cpu_seconds() - c0);
    comm.barrier();
    const double t_step =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t_iter += t_step;
    iterations += max_it;
    if (comm.is_root())
      std::cout << "step " << s << ": " << max_it << " pseudo-iterations, drop "
                << std::setprecision(3) << std::log10(first / last) << " decades ("
                << std::log10(first / last) / (max_it - 1) << " per iteration), 2 decades after "
                << (to_two < 0 ? std::string("more than ") + std::to_string(max_it)
                               : std::to_string(to_two))
                << " iterations, " << 1e6 * t_step / (double(cells) * max_it)
                << " us per cell-iteration (wall)\n";
    // Per equation (mass, x/y/z-momentum, energy): decades per iteration as above.
    if (comm.is_root()) {
      std::cout << "step " << s << " per equation (mass, mom x, mom y, mom z, energy):";
      for (int e = 0; e < 5; ++e) {
        const double a = first_eq.rms[e], b = last_eq.rms[e];
        std::cout << " " << std::setprecision(3)
                  << (a > 0.0 && b > 0.0 ? std::log10(a / b) / (max_it - 1) : 0.0);
      }
      std::cout << " decades per iteration; last";
      for (double e : last_eq.rms) std::cout << " " << std::setprecision(3) << e;
      // The norm with each equation over its free-stream flux scale (rho U, rho U^2, rho U H,
      // H_inf = c_p T_inf + U^2/2 = 6250.5 at M 0.02): the energy residual is about H times the
      // mass residual at low Mach and dominates the plain total.
      std::cout << "; scaled total "
                << std::log10(scaled(first_eq) / scaled(last_eq)) / (max_it - 1)
                << " decades per iteration, last " << scaled(last_eq) << ", 2 decades after "
                << (to_two_scaled < 0 ? std::string("more than ") + std::to_string(max_it)
                                      : std::to_string(to_two_scaled))
                << " iterations"
                << (to_two_scaled > 0 ? " (" + per_iteration(2.0 / to_two_scaled) + ")"
                                      : std::string())
                << "\n";
    }
  }
  const double rss_self = peak_rss_bytes();
  const double rss = comm.max(rss_self), rss_solver = comm.max(rss_self - rss_start),
               rss_base = comm.max(rss_start);
  long local = 0;
  for (int p : part.local) local += part.pieces.blocks[p].num_cells();
  const long max_local = comm.max(local);
  if (comm.is_root())
    std::cout << "RESULT ranks " << comm.size() << ": " << std::setprecision(4)
              << 1e6 * t_iter / (double(cells) * iterations) << " us per cell-iteration (wall), "
              << 1e6 * t_iter * comm.size() / (double(cells) * iterations)
              << " us per cell-iteration x ranks, "
              << 1e6 * t_cpu * comm.size() / (double(cells) * iterations)
              << " us CPU per cell-iteration x ranks (max over ranks), peak memory "
              << rss / double(max_local) << " bytes per cell (max over ranks), "
              << rss_solver / double(max_local)
              << " bytes per cell above the start-up footprint of " << std::setprecision(3)
              << 1e-6 * rss_base << " MB\n";
  return 0;
}

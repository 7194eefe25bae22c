#include "coupling/run.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "coupling/flow_setup.hpp"
#include "coupling/history.hpp"
#include "coupling/outputs.hpp"
#include "coupling/state.hpp"
#include "flapwing_version.hpp"
#include "mesh/error.hpp"
#include "solver/loads.hpp"

namespace flapwing::coupling {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void print_header(const RunOptions& opt, const CaseSetup& setup, const GridSummary& g,
                  const mesh::Comm& comm, std::ostream& log) {
  log << "flapwing " << FLAPWING_VERSION << ": " << opt.input;
  if (!setup.settings.text("case.title").empty())
    log << " (" << setup.settings.text("case.title") << ")";
  log << "\n  zones " << setup.file.grid.blocks.size() << ", cells " << g.cells << ", ranks "
      << comm.size() << "\n  partition: " << setup.part.summary() << "\n  cell volumes "
      << std::setprecision(4) << g.min_volume << " .. " << g.max_volume
      << " (non-dimensional), halo ghost cells " << g.ghost_cells << "\n";
}

// Output at step `step` of `last` with interval `every` (0: first and last only).
bool due(long step, long first, long last, long every) {
  if (step == first || step == last) return true;
  return every > 0 && step % every == 0;
}

void run_case(const RunOptions& opt, const mesh::Comm& comm, std::ostream& log) {
  const auto t0 = Clock::now();
  const bool root = comm.is_root();
  CaseSetup setup = setup_case(opt, comm);
  const io::Settings& s = setup.settings;
  const GridSummary grid = summarise_grid(setup, comm);  // collective
  if (root) print_header(opt, setup, grid, comm, log);
  if (opt.check_only) {
    if (root) log << "  case checked: OK\n";
    return;
  }
  const solver::FlowConfig cfg = flow_config(s);
  cfg.gas.validate();
  solver::FlowSolver flow(setup.part, *setup.halo, comm, cfg);
  for (const auto& z : setup.file.grid.blocks) flow.zone_names.push_back(z.name);
  flow.set_geometry(&setup.metrics, nullptr);
  flow.set_uniform_state(cfg.q_inf);
  State st;
  st.flow = &flow;
  if (!opt.restart.empty()) {
    restore_checkpoint(opt.restart, setup, st);
    if (root)
      log << "  restarted from " << opt.restart << " at step " << st.step << ", t = " << st.time
          << " s\n";
  }
  const bool unsteady = cfg.unsteady;
  const long first = st.step;
  const long last = unsteady ? s.integer("time.steps") : std::max<long>(first + 1, 1);
  const Scales sc = scales(s);
  Outputs out(setup, comm, !opt.restart.empty());
  History history(out.history_path(), opt.restart.empty() ? -1 : st.step, comm);
  const solver::Vec3 about = [&]() -> solver::Vec3 {
    const auto c = s.vec3("loads.moment_centre");
    return solver::Vec3(c[0], c[1], c[2]) / sc.length;
  }();
  const double coef = 1.0 / (0.5 * s.real("loads.reference_area") / (sc.length * sc.length));
  if (st.step == first) {
    flow.residual();  // fills ghosts for the surface output
    out.write(setup, st, true, true, last == first);
  }
  const auto t_loop = Clock::now();
  long cell_iterations = 0;
  for (long step = first + 1; step <= last; ++step) {
    const auto t_step = Clock::now();
    if (unsteady) flow.start_time_step();
    const solver::PseudoReport rep =
        flow.solve(int(s.integer("pseudo.max_iterations")), s.real("pseudo.drop"));
    flow.residual();  // the state's own residual, ghosts and gradients for the loads
    const auto loads = solver::integrate_loads(
        solver::wall_face_loads(flow, setup.part, setup.metrics), about, comm);
    st.step = step;
    if (unsteady) st.time += s.real("time.dt");
    cell_iterations += long(rep.iterations) * setup.part.pieces.num_cells();
    HistoryRow row{st.step, st.time, rep.iterations, rep.first.total(), rep.last.total(),
                   rep.drop_decades(), coef * loads.total(), coef * loads.moment,
                   seconds_since(t0)};
    history.append(row);
    if (root) {
      const double per = seconds_since(t_loop) / double(step - first);
      log << "  step " << step << "/" << last;
      if (unsteady) log << "  t " << std::setprecision(5) << st.time << " s";
      log << "  it " << rep.iterations << "  cfl " << std::setprecision(3) << flow.current_cfl()
          << "  drop " << std::setprecision(3)
          << rep.drop_decades() << "  C_F (" << std::setprecision(4) << row.force[0] << ", "
          << row.force[1] << ", " << row.force[2] << ")  " << std::setprecision(3)
          << seconds_since(t_step) << " s";
      if (step < last) log << "  ETA " << std::setprecision(3) << per * double(last - step) << " s";
      log << "\n";
    }
    out.write(setup, st, due(st.step, first, last, s.integer("output.volume_interval")),
              due(st.step, first, last, s.integer("output.surface_interval")),
              due(st.step, first, last, s.integer("output.checkpoint_interval")));
  }
  if (root) {
    const double t_iter = seconds_since(t_loop);
    log << "  wrote " << out.volume_path() << ", " << out.surface_path() << ", "
        << out.history_path() << "\n  done in " << std::setprecision(3) << seconds_since(t0)
        << " s";
    if (cell_iterations > 0)
      log << " (" << std::setprecision(3) << 1e6 * t_iter * comm.size() / double(cell_iterations)
          << " us per cell and pseudo-iteration, x ranks)";
    log << "\n";
  }
}

}  // namespace

int run(const RunOptions& opt, const mesh::Comm& comm, std::ostream& log) {
  std::string msg;
  try {
    run_case(opt, comm, log);
  } catch (const InputError& e) {
    msg = std::string("error: ") + e.what();
  } catch (const RunError& e) {
    msg = std::string("run stopped: ") + e.what() +
          "\n  (the last checkpoint written, if any, is kept)";
  }
  const std::string first = comm.first_message(msg, !msg.empty());
  if (first.empty()) return 0;
  if (comm.is_root()) std::cerr << "flapwing: " << first << "\n";
  return 1;
}

}  // namespace flapwing::coupling

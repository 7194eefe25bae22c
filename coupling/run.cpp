#include "coupling/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "coupling/flow_setup.hpp"
#include "coupling/history.hpp"
#include "coupling/output_schedule.hpp"
#include "coupling/outputs.hpp"
#include "coupling/periodic.hpp"
#include "coupling/profile_report.hpp"
#include "coupling/state.hpp"
#include "coupling/stop.hpp"
#include "coupling/wing_coupling.hpp"
#include "flapwing_version.hpp"
#include "mesh/error.hpp"
#include "mesh/fault.hpp"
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

// output.phases needs a periodic motion to take t/T from.
void check_phase_settings(const io::Settings& s, bool unsteady) {
  if (s.reals("output.phases").empty()) return;
  const double f = s.real("motion.frequency");
  if (!unsteady || f <= 0.0)
    throw InputError("settings: 'output.phases' needs an unsteady run (time.mode = \"" +
                     s.text("time.mode") +
                     "\") with a motion (motion.frequency = " + std::to_string(f) + ")");
}

// Steps of output.phases in (first, last], ascending; logs which step stands for each phase.
std::vector<long> phase_output_steps(const io::Settings& s, long first, long last,
                                     std::ostream* log) {
  const std::vector<double> phases = s.reals("output.phases");
  if (phases.empty()) return {};
  const auto outputs = phase_outputs(phases, s.text("output.phase_periods") == "last",
                                     s.real("motion.frequency"), time_step(s), first, last);
  if (log)
    *log << "  phase outputs (output.phases): "
         << (outputs.empty() ? "none in this run" : describe(outputs)) << "\n";
  std::vector<long> steps;
  for (const auto& o : outputs) steps.push_back(o.step);
  return steps;
}

void print_progress(std::ostream& log, const HistoryRow& row, long last, bool unsteady,
                    bool flexible, double cfl, double step_seconds, double eta) {
  log << "  step " << row.step << "/" << last;
  if (unsteady) log << "  t " << std::setprecision(5) << row.time << " s";
  if (row.t_over_T != 0.0)
    log << "  t/T " << std::fixed << std::setprecision(3) << row.t_over_T << std::defaultfloat;
  if (flexible)
    log << "  sub " << row.subiterations << "  res " << std::setprecision(2)
        << row.interface_residual;
  log << "  it " << row.pseudo_iterations << "  cfl " << std::setprecision(3) << cfl << "  drop "
      << std::setprecision(3) << row.fluid_drop << "  CL " << std::setprecision(4) << row.lift
      << "  CT " << row.thrust;
  if (row.t_over_T != 0.0) log << "  tip " << std::setprecision(4) << row.tip_ratio;
  log << "  " << std::setprecision(3) << step_seconds << " s";
  if (eta > 0.0) log << "  ETA " << std::setprecision(3) << eta << " s";
  if (!row.converged && flexible) log << "  NOT CONVERGED";
  log << "\n";
}

// The log line of a completed period and the periods file (rank 0; an error there stops every
// rank through the agreement of mesh::on_root).
void report_period(const PeriodSummary& p, const PeriodicMonitor& monitor, double tolerance,
                   const std::string& path, const mesh::Comm& comm, std::ostream& log) {
  mesh::on_root(comm, [&] {
    log << "  period " << p.period << ": mean CT " << std::setprecision(4) << p.mean_thrust
        << ", mean CL " << p.mean_lift << ", tip amplitude " << p.tip_amplitude()
        << " z0 (peak to peak " << p.tip_peak_to_peak() << ")";
    if (std::isfinite(p.change))
      log << ", change " << std::setprecision(3) << 100.0 * p.change << " %";
    log << "\n";
    write_periods_csv(path, monitor.periods(), tolerance);
  });
}

// Returns the exit code: 0, or that of an early stop (coupling/stop.hpp).
int run_case(const RunOptions& opt, const mesh::Comm& comm, std::ostream& log) {
  const auto t0 = Clock::now();
  const bool root = comm.is_root();
  const std::unique_ptr<CaseSetup> owned_setup = setup_case(opt, comm);
  CaseSetup& setup = *owned_setup;
  const io::Settings& s = setup.settings;
  const GridSummary grid = summarise_grid(setup, comm);  // collective
  if (root) print_header(opt, setup, grid, comm, log);
  const solver::FlowConfig cfg = flow_config(s);
  cfg.gas.validate();
  solver::FlowSolver flow(setup.part, *setup.halo, comm, cfg);
  for (const auto& z : setup.file.grid.blocks) flow.zone_names.push_back(z.name);
  flow.set_geometry(*setup.grid);
  WingCoupling wing(setup, flow, comm);  // checks the motion, structure and coupling settings
  check_phase_settings(s, cfg.unsteady);
  if (opt.check_only) {
    if (root) log << "  case checked: OK\n";
    return 0;
  }
  flow.set_uniform_state(cfg.q_inf);
  State st;
  st.flow = &flow;
  st.wing = &wing;
  const double f = s.real("motion.frequency");
  const double z0 = s.real("motion.plunge_amplitude");
  const bool unsteady = cfg.unsteady;
  PeriodicMonitor periodic;
  const bool periods = unsteady && wing.moving() && f > 0.0;
  if (periods) st.periodic = &periodic;
  if (!opt.restart.empty()) {
    restore_checkpoint(opt.restart, setup, st, comm);
    if (root)
      log << "  restarted from " << opt.restart << " at step " << st.step << ", t = " << st.time
          << " s\n";
    if (root && wing.started_from_rigid())
      log << "  the checkpoint holds a rigid wing: the beam starts undeformed, moving with its "
             "root\n";
  } else {
    wing.start(st.time);
  }
  if (root && wing.moving())
    log << "  " << (wing.flexible() ? "flexible" : "rigid") << " wing, f = " << f
        << " Hz, k = " << M_PI * f * s.real("flow.length") / s.real("flow.velocity") << ", "
        << std::setprecision(4) << 1.0 / (f * time_step(s)) << " steps per period"
        << (wing.flexible() ? ", accelerator " + s.text("coupling.accelerator") : "") << "\n";
  const long first = st.step;
  const long last = unsteady ? last_step(s) : std::max<long>(first + 1, 1);
  if (unsteady && first >= last)
    throw InputError("the run would do nothing: it starts at step " + std::to_string(first) +
                     " and ends at step " + std::to_string(last) +
                     " (raise time.steps or time.periods)");
  const double periodic_tol = s.real("time.periodic_tolerance");
  const std::vector<long> phase_steps = phase_output_steps(s, first, last, root ? &log : nullptr);
  // Signals are caught from before the first file a run writes (a signal then stops the run
  // after its first step, with a checkpoint).
  StopControl stop(s.real("run.wall_time"), t0);
  Outputs out(setup, comm, !opt.restart.empty());
  History history(out.history_path(), opt.restart.empty() ? -1 : st.step, comm);
  setup.release_zone_coordinates();  // the outputs wrote their first grid
  const double coef = 1.0 / (0.5 * s.real("loads.reference_area") /
                             (s.real("flow.length") * s.real("flow.length")));
  // Thrust against the free stream; lift normal to it and to the span (+y).
  const solver::Vec3 e_drag = solver::velocity(cfg.q_inf).normalized();
  const solver::Vec3 e_lift = e_drag.cross(solver::Vec3::UnitY()).normalized();
  if (st.step == first) {
    flow.residual();  // fills ghosts for the surface output
    out.write(setup, st, true, true, last == first);
    out.index_beam(wing.write_beam(out.base(), st.step, st.time), st.time);
  }
  const auto t_loop = Clock::now();
  mesh::Profile::instance().reset();
  ProfileReport profile(comm);
  const bool profile_steps = s.flag("output.profile");
  // The settings the time loop reads, typed once.
  const double length = s.real("flow.length");
  const long volume_every = s.integer("output.volume_interval");
  const long surface_every = s.integer("output.surface_interval");
  const long checkpoint_every = s.integer("output.checkpoint_interval");
  long cell_iterations = 0, unconverged = 0;
  const double dt = unsteady ? time_step(s) : 0.0;
  for (long step = first + 1; step <= last; ++step) {
    const auto t_step = Clock::now();
    // A fault outside every agreement point: Comm::agree's deadline has to stop the run.
    if (fault_injected("step"))
      throw RunError("step " + std::to_string(step) + ": injected fault on this rank alone");
    if (unsteady) flow.start_time_step();
    const CoupledStep cs = wing.step(st.time, dt, root ? &log : nullptr);
    st.step = step;
    if (unsteady) st.time = dt * double(step);
    cell_iterations += long(cs.pseudo_iterations) * setup.part.pieces.num_cells();
    const solver::Vec3 cf = coef * cs.loads.total();
    HistoryRow row{st.step,
                   st.time,
                   st.time * f,
                   cf.dot(e_lift),
                   -cf.dot(e_drag),
                   cf,
                   coef * cs.loads.moment,
                   z0 > 0.0 ? cs.tip_z / z0 : cs.tip_z / length,
                   cs.tip_twist * 180.0 / M_PI,
                   cs.subiterations,
                   cs.pseudo_iterations,
                   cs.interface_residual,
                   cs.fluid_drop,
                   cs.converged,
                   cs.residual_first,
                   cs.residual_last,
                   seconds_since(t0)};
    if (wing.flexible() && !cs.converged) ++unconverged;
    const mesh::ProfileScope output_scope(mesh::Phase::Output);
    history.append(row);
    if (root) {
      const double per = seconds_since(t_loop) / double(step - first);
      print_progress(log, row, last, unsteady, wing.flexible(), flow.current_cfl(),
                     seconds_since(t_step), step < last ? per * double(last - step) : 0.0);
    }
    bool periodic_state = false;
    if (periods)
      if (const auto done = periodic.add(row.t_over_T, row.thrust, row.lift, row.tip_ratio)) {
        report_period(*done, periodic, periodic_tol, out.base() + ".periods.csv", comm, log);
        periodic_state = periodic_tol > 0.0 && done->change <= periodic_tol;
      }
    const long end = periodic_state ? st.step : last;
    const bool phase = std::binary_search(phase_steps.begin(), phase_steps.end(), st.step);
    const bool surface = phase || due(st.step, first, end, surface_every);
    const bool checkpoint = due(st.step, first, end, checkpoint_every);
    std::string written =
        out.write(setup, st, phase || due(st.step, first, end, volume_every), surface, checkpoint);
    if (surface) out.index_beam(wing.write_beam(out.base(), st.step, st.time), st.time);
    if (root && profile_steps) profile.print_step(log);
    if (periodic_state) {
      if (root)
        log << "  periodic state after period " << periodic.periods().back().period
            << ": mean C_T and tip amplitude changed by less than time.periodic_tolerance = "
            << periodic_tol << "; the run stops at step " << st.step << "\n";
      break;
    }
    if (step < last && stop.should_stop(seconds_since(t_step), comm)) {
      if (!checkpoint) written = out.write(setup, st, false, false, true);
      if (root)
        log << "  stopped after step " << step << " of " << last << ": " << stop.reason()
            << "\n  checkpoint " << written << " written; continue with --restart " << written
            << "\n";
      return stop.exit_code();
    }
  }
  const double t_iter = seconds_since(t_loop);
  profile.print_summary(log, t_iter, cell_iterations, setup.part.pieces.num_cells());  // collective
  if (root) {
    log << "  wrote " << out.volume_path() << ", " << out.surface_path() << ", "
        << out.history_path() << (wing.flexible() ? ", " + out.beam_index_path() : "") << "\n";
    if (unconverged > 0)
      log << "  WARNING: " << unconverged << " step(s) did not converge in "
          << s.integer("coupling.max_subiterations") << " sub-iterations (history column "
          << "'converged' = 0)\n";
    log << "  done in " << std::setprecision(3) << seconds_since(t0) << " s";
    if (cell_iterations > 0)
      log << " (" << std::setprecision(3) << 1e6 * t_iter * comm.size() / double(cell_iterations)
          << " us per cell and pseudo-iteration, x ranks)";
    log << "\n";
  }
  return 0;
}

}  // namespace

int run(const RunOptions& opt, const mesh::Comm& comm, std::ostream& log) {
  // Errors thrown by mesh::together() are agreed already (every rank has them); any other
  // error is agreed here, which ends all ranks even when this one left the others waiting in a
  // collective (Comm::agree).
  mesh::Comm::Outcome mine, all;
  bool agreed = false;
  int code = 0;
  try {
    code = run_case(opt, comm, log);
  } catch (const InputError& e) {
    mine = {mesh::Comm::Failure::Input, e.what()};
    agreed = dynamic_cast<const AgreedError*>(&e) != nullptr;
  } catch (const std::exception& e) {
    mine = {mesh::Comm::Failure::Run, e.what()};
    agreed = dynamic_cast<const AgreedError*>(&e) != nullptr;
  }
  all = agreed ? mine : comm.agree(mine);
  if (all.kind == mesh::Comm::Failure::None) return code;
  if (comm.is_root())
    std::cerr << "flapwing: "
              << (all.kind == mesh::Comm::Failure::Input
                      ? "error: " + all.message
                      : "run stopped: " + all.message +
                            "\n  (the last checkpoint written, if any, is kept)")
              << "\n";
  return 1;
}

}  // namespace flapwing::coupling

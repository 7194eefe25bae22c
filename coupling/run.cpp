#include "coupling/run.hpp"

#include <chrono>
#include <iomanip>
#include <iostream>

#include "coupling/outputs.hpp"
#include "coupling/state.hpp"
#include "flapwing_version.hpp"
#include "mesh/error.hpp"

namespace flapwing::coupling {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void run_case(const RunOptions& opt, const mesh::Comm& comm, std::ostream& log) {
  const auto t0 = Clock::now();
  const bool root = comm.is_root();
  CaseSetup setup = setup_case(opt, comm);
  const GridSummary g = summarise_grid(setup, comm);
  if (root) {
    log << "flapwing " << FLAPWING_VERSION << ": " << opt.input;
    if (!setup.settings.text("case.title").empty()) log << " (" << setup.settings.text("case.title") << ")";
    log << "\n  zones " << setup.file.grid.blocks.size() << ", cells " << g.cells
        << ", ranks " << comm.size() << "\n  partition: " << setup.part.summary()
        << "\n  cell volumes " << std::setprecision(4) << g.min_volume << " .. " << g.max_volume
        << ", halo ghost cells " << g.ghost_cells << "\n";
  }
  if (opt.check_only) {
    if (root) log << "  case checked: OK\n";
    return;
  }
  State st = initial_state(setup);
  if (!opt.restart.empty()) {
    restore_checkpoint(opt.restart, setup, st);
    if (root) log << "  restarted from " << opt.restart << " at step " << st.step << ", t = "
                  << st.time << "\n";
  }
  const auto te = Clock::now();
  setup.halo->exchange(st.q);
  const double t_halo = seconds_since(te);
  Outputs out(setup, comm);
  out.write_volume(setup, st);
  out.write_surface(setup, st);
  const std::string ckpt = out.write_checkpoint(setup, st);
  if (root)
    log << "  halo exchange " << std::setprecision(3) << 1e3 * t_halo << " ms\n  wrote "
        << out.volume_path() << ", " << out.surface_path() << ", " << ckpt << "\n  done in "
        << seconds_since(t0) << " s\n";
}

}  // namespace

int run(const RunOptions& opt, const mesh::Comm& comm, std::ostream& log) {
  std::string msg;
  try {
    run_case(opt, comm, log);
  } catch (const InputError& e) {
    msg = std::string("error: ") + e.what();
  } catch (const RunError& e) {
    msg = std::string("run stopped: ") + e.what();
  }
  // All ranks usually fail alike; print once, from the lowest failing rank.
  const std::string first = comm.first_message(msg, !msg.empty());
  if (first.empty()) return 0;
  if (comm.is_root()) std::cerr << "flapwing: " << first << "\n";
  return 1;
}

}  // namespace flapwing::coupling

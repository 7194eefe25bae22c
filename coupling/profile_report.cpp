#include "coupling/profile_report.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <iomanip>

namespace flapwing::coupling {

double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * double(u.ru_maxrss);  // kilobytes on Linux
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

ProfileReport::ProfileReport(const mesh::Comm& comm) : comm_(comm), cpu0_(cpu_seconds()) {
  last_ = mesh::Profile::instance().seconds();
}

void ProfileReport::print_step(std::ostream& log) {
  const auto now = mesh::Profile::instance().seconds();
  log << "    phases (s):";
  for (int p = 0; p < mesh::kPhases; ++p) {
    const double d = now[p] - last_[p];
    if (d >= 5e-4)
      log << " " << mesh::phase_name(mesh::Phase(p)) << " " << std::fixed << std::setprecision(3)
          << d << std::defaultfloat;
  }
  log << "\n";
  last_ = now;
}

void ProfileReport::print_summary(std::ostream& log, double loop_seconds, long cell_iterations,
                                  long cells) const {
  const auto mine = mesh::Profile::instance().seconds();
  std::array<double, mesh::kPhases> slowest{};
  for (int p = 0; p < mesh::kPhases; ++p) slowest[p] = comm_.max(mine[p]);
  const double rss = comm_.sum(peak_rss_bytes());
  const double root_rss = peak_rss_bytes();  // the writer of the outputs
  const double cpu = comm_.sum(cpu_seconds() - cpu0_);
  if (!comm_.is_root()) return;
  const double per = cell_iterations > 0 ? 1e6 * comm_.size() / double(cell_iterations) : 0.0;
  log << "  time per phase (slowest rank), time loop " << std::fixed << std::setprecision(1)
      << loop_seconds << " s:\n";
  double listed = 0.0;
  auto row = [&](const char* name, double s) {
    log << "    " << std::left << std::setw(18) << name << std::right << std::setw(9)
        << std::setprecision(2) << s << " s " << std::setw(6) << std::setprecision(1)
        << (loop_seconds > 0.0 ? 100.0 * s / loop_seconds : 0.0) << " %";
    if (per > 0.0) log << std::setw(9) << std::setprecision(3) << s * per << " us/cell-it";
    log << "\n";
  };
  std::array<int, mesh::kPhases> order{};
  for (int p = 0; p < mesh::kPhases; ++p) order[p] = p;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return slowest[a] > slowest[b]; });
  for (int p : order) {
    if (slowest[p] <= 0.0) continue;
    row(mesh::phase_name(mesh::Phase(p)), slowest[p]);
    listed += slowest[p];
  }
  row("other", std::max(0.0, loop_seconds - listed));
  if (cell_iterations > 0)  // CPU time does not count the time a loaded machine gives to others
    log << "  CPU time of the loop " << std::setprecision(1) << cpu << " s on all ranks, "
        << std::setprecision(3) << 1e6 * cpu / double(cell_iterations)
        << " us CPU per cell and pseudo-iteration x ranks\n";
  log << "  peak memory " << std::setprecision(1) << rss / 1048576.0 << " MB on all ranks ("
      << root_rss / 1048576.0 << " MB on rank 0), " << std::setprecision(0)
      << rss / double(std::max(cells, 1L)) << " B per cell\n"
      << std::defaultfloat;
}

}  // namespace flapwing::coupling

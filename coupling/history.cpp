#include "coupling/history.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <string>
#include <vector>

#include "mesh/error.hpp"
#include "mesh/fault.hpp"

namespace flapwing::coupling {

namespace {

// What the operating system says about opening `path` for writing (errno of the failed open).
std::string os_error(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return "it is a directory";
  return errno != 0 ? std::strerror(errno) : "unknown reason";
}

}  // namespace

History::History(const std::string& path, long restart_step, const mesh::Comm& comm) : comm_(comm) {
  mesh::on_root(comm_, [&] { open(path, restart_step); });
}

void History::open(const std::string& path, long restart_step) {
  path_ = path;
  std::vector<std::string> kept;  // rows of steps up to the restart step
  if (restart_step >= 0 && std::filesystem::exists(path)) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      char* end = nullptr;
      const long step = std::strtol(line.c_str(), &end, 10);
      if (end == line.c_str() || *end != ',')
        throw InputError(path + ": not a flapwing history file (row '" + line.substr(0, 40) +
                         "'); move it away or choose another output.prefix");
      if (step <= restart_step) kept.push_back(line);
    }
  }
  // The kept rows go to a new file that replaces the old one at once: a run killed here keeps
  // the old history.
  const std::string tmp = path + ".tmp";
  std::ofstream out(tmp, std::ios::trunc);
  if (!out) throw InputError(path + ": cannot write the history file (" + os_error(tmp) + ")");
  out << "step,time_s,t_over_T,CL,CT,CFx,CFy,CFz,CMx,CMy,CMz,tip_z_ratio,tip_twist_deg,"
         "subiterations,pseudo_iterations,interface_residual,fluid_drop_decades,converged,"
         "residual_first,residual_last,wall_time_s\n";
  for (const std::string& l : kept) out << l << "\n";
  out.close();
  if (!out || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write the history file (" + why + ")");
  }
  out_.open(path, std::ios::app);
  if (!out_) throw InputError(path + ": cannot write the history file (" + os_error(path) + ")");
}

void History::append(const HistoryRow& r) {
  mesh::on_root(comm_, [&] { write_row(r); });
}

void History::write_row(const HistoryRow& r) {
  out_ << r.step << "," << std::setprecision(17) << r.time << "," << r.t_over_T << "," << r.lift
       << "," << r.thrust;
  for (int c = 0; c < 3; ++c) out_ << "," << r.force[c];
  for (int c = 0; c < 3; ++c) out_ << "," << r.moment[c];
  out_ << "," << r.tip_ratio << "," << r.tip_twist << "," << r.subiterations << ","
       << r.pseudo_iterations << "," << r.interface_residual << "," << r.fluid_drop << ","
       << (r.converged ? 1 : 0) << "," << r.residual_first << "," << r.residual_last << ","
       << std::setprecision(6) << r.wall_time << "\n";
  out_.flush();
  if (fault_injected("history")) {
    out_.setstate(std::ios::badbit);
    errno = ENOSPC;
  }
  if (!out_)
    throw InputError(path_ + ": cannot write the history file (" + std::strerror(errno) + ")");
}

}  // namespace flapwing::coupling

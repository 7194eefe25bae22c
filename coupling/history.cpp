#include "coupling/history.hpp"

#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <string>
#include <vector>

#include "mesh/error.hpp"

namespace flapwing::coupling {

History::History(const std::string& path, long restart_step, const mesh::Comm& comm)
    : root_(comm.is_root()) {
  if (!root_) return;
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
  out_.open(path, std::ios::trunc);
  if (!out_) throw InputError(path + ": cannot write the history file");
  out_ << "step,time_s,t_over_T,CL,CT,CFx,CFy,CFz,CMx,CMy,CMz,tip_z_ratio,tip_twist_deg,"
          "subiterations,pseudo_iterations,interface_residual,fluid_drop_decades,converged,"
          "residual_first,residual_last,wall_time_s\n";
  for (const std::string& l : kept) out_ << l << "\n";
  out_.flush();
}

void History::append(const HistoryRow& r) {
  if (!root_) return;
  out_ << r.step << "," << std::setprecision(17) << r.time << "," << r.t_over_T << "," << r.lift
       << "," << r.thrust;
  for (int c = 0; c < 3; ++c) out_ << "," << r.force[c];
  for (int c = 0; c < 3; ++c) out_ << "," << r.moment[c];
  out_ << "," << r.tip_ratio << "," << r.tip_twist << "," << r.subiterations << ","
       << r.pseudo_iterations << "," << r.interface_residual << "," << r.fluid_drop << ","
       << (r.converged ? 1 : 0) << "," << r.residual_first << "," << r.residual_last << ","
       << std::setprecision(6) << r.wall_time << "\n";
  out_.flush();
}

}  // namespace flapwing::coupling

#include "coupling/history.hpp"

#include <filesystem>
#include <iomanip>

#include "mesh/error.hpp"

namespace flapwing::coupling {

History::History(const std::string& path, bool append, const mesh::Comm& comm)
    : root_(comm.is_root()) {
  if (!root_) return;
  const bool exists = std::filesystem::exists(path);
  out_.open(path, append ? std::ios::app : std::ios::trunc);
  if (!out_) throw InputError(path + ": cannot write the history file");
  if (!append || !exists)
    out_ << "step,time_s,pseudo_iterations,residual_first,residual_last,drop_decades,"
            "CFx,CFy,CFz,CMx,CMy,CMz,wall_time_s\n";
}

void History::append(const HistoryRow& r) {
  if (!root_) return;
  out_ << r.step << "," << std::setprecision(17) << r.time << "," << r.pseudo_iterations << ","
       << r.residual_first << "," << r.residual_last << "," << r.drop << "," << r.force[0] << ","
       << r.force[1] << "," << r.force[2] << "," << r.moment[0] << "," << r.moment[1] << ","
       << r.moment[2] << "," << std::setprecision(6) << r.wall_time << "\n";
  out_.flush();
}

}  // namespace flapwing::coupling

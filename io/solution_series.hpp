#pragma once
// Private: the time-series layout shared by the volume and surface solution files.
#include <string>
#include <vector>

#include "io/cgns_file.hpp"
#include "io/solution_writer.hpp"

namespace flapwing::io::detail {

std::string grid_name(int step);      // "GridCoordinates_<step>"
std::string solution_name(int step);  // "FlowSolution_<step>"

// A zone of a solution file: its name and node counts per index direction (2 or 3).
struct SeriesZone {
  std::string name;
  std::vector<int> nodes;
  long num_nodes() const;
  long num_cells() const;
};

// Writes one output level of every zone: GridCoordinates (if still missing),
// GridCoordinates_<step> and FlowSolution_<step> (CellCenter), then rewrites BaseIterativeData
// and ZoneIterativeData. `steps` / `times` are the levels in the file so far; the new level is
// appended to them, or replaces the last one when `step` repeats it. If `step` lies before the
// last level: with `rewind` all levels from `step` on are dropped first, without it is an
// InputError naming the file. The zones' data come from `data`, zone by zone, each once (held
// one at a time); asserts matching sizes.
// `f` is the solution file, open for modification; it is flushed to disk at the end.
void write_level(const CgnsFile& f, const std::vector<SeriesZone>& zones,
                 const std::vector<std::string>& variables, std::vector<int>& steps,
                 std::vector<double>& times, int step, double time, const ZoneSource& data,
                 bool rewind);

// Continues the series of an existing solution file (open for modification): checks that its
// base and zones match (cell dimension, zone names and node counts; InputError naming the file
// and node if not), reads its levels into steps / times and replaces its settings descriptor.
void continue_series(const CgnsFile& f, int cell_dim, const std::vector<SeriesZone>& zones,
                     const std::string& settings_toml, std::vector<int>& steps,
                     std::vector<double>& times);

}  // namespace flapwing::io::detail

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
// appended to them, or replaces the last one when `step` repeats it. InputError naming the file
// if `step` lies before the last level. Asserts matching data sizes.
void write_level(const std::string& path, const std::vector<SeriesZone>& zones,
                 const std::vector<std::string>& variables, std::vector<int>& steps,
                 std::vector<double>& times, int step, double time,
                 const std::vector<ZoneSolution>& data);

}  // namespace flapwing::io::detail

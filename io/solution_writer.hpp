#pragma once
// CGNS time-series output that ParaView 5.11 opens with moving grids: per output step a
// GridCoordinates_<n> and FlowSolution_<n> under every zone, tied together by BaseIterativeData
// (TimeValues, IterationValues) and ZoneIterativeData (GridCoordinatesPointers,
// FlowSolutionPointers). A separate surface file holds the wall patches as 2D zones.
// Only the writer rank (rank 0) uses these classes; the caller gathers zone data first.
// Crash safety (io/series_file.hpp): the name of the file always shows a complete version, so a
// kill or a failed write (full disk) at any moment leaves the series as it was after the
// previous write, readable, with every earlier step. Cost: each write copies the file once;
// cgnslib keeps the node tree of the open file in memory (about 25 kB per zone and level with
// 6 variables), and reopening a series (SeriesStart::Continue) reads that tree once.
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mesh/block.hpp"

namespace flapwing::io {

namespace detail {
class SeriesFile;
}

// Cell-centred data of one zone, no ghosts, i fastest; one vector per variable.
struct ZoneSolution {
  std::vector<double> xyz;                  // node coordinates (3 per node, i fastest)
  std::vector<std::vector<double>> fields;  // fields[v][cell]
};

// The data of zone z, asked for when it is written: a writer asks for every zone once, in zone
// order, and holds one at a time (so the writing rank needs one zone's memory, not the grid's).
// After a failed write it asks no more.
using ZoneSource = std::function<ZoneSolution(std::size_t zone)>;

// The two index directions of a patch on `face`, in increasing order (e.g. j, k on imin): the
// surface zone of the patch runs along them, the first fastest.
std::array<int, 2> patch_directions(mesh::Face face);
// Node coordinates of a patch (3 per node) in that order, for SurfaceWriter::write. Face data
// of the patch go in the same order: face (p, q) of the patch at index p + q * (n0 - 1).
std::vector<double> patch_coordinates(const mesh::Block& block, const mesh::Patch& patch);

// What a writer does with an existing file at its path.
enum class SeriesStart {
  New,       // start a new file (an existing one is replaced)
  Continue,  // continue the series of the existing file (restart): it must hold the same zones;
             // the first write() drops its levels at or after that step. No file: as New.
};

class VolumeWriter {
 public:
  // `zones` gives names, sizes and BCs (zone topology as read from the case); the variable names
  // are CGNS SIDS names (Density, VelocityX, ..., Pressure, Temperature). Zones that come with
  // coordinates get them as GridCoordinates now (the file is then valid at once); otherwise
  // the first write() adds them.
  VolumeWriter(std::string path, const mesh::MultiBlock& zones, std::vector<std::string> variables,
               const std::string& settings_toml, SeriesStart start = SeriesStart::New);
  ~VolumeWriter();  // closes the file
  VolumeWriter(VolumeWriter&&) noexcept;
  VolumeWriter& operator=(VolumeWriter&&) noexcept;
  // Appends one time level: data[z] for every zone. Safe to interrupt: the file on disk is
  // complete and valid at every moment (the previous one or the new one). Writing the last
  // step again replaces that level; an earlier step is an InputError. A file has one writer at
  // a time.
  void write(int step, double time, const std::vector<ZoneSolution>& data);
  void write(int step, double time, const ZoneSource& zone_data);  // the same, zone by zone
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::string> variables_;
  std::vector<int> steps_;
  std::vector<double> times_;
  bool rewind_ = false;  // continuing a file: the first write may go back in steps
  mesh::MultiBlock zones_;
  std::unique_ptr<detail::SeriesFile> file_;  // open for modification between writes
};

// Surface output of the wall patches: one 2D structured zone (cell dimension 2, physical 3) per
// wall patch, face-centred data, same time-series layout as the volume file.
class SurfaceWriter {
 public:
  SurfaceWriter(std::string path, const mesh::MultiBlock& zones, std::vector<std::string> variables,
                const std::string& settings_toml, SeriesStart start = SeriesStart::New);
  ~SurfaceWriter();
  SurfaceWriter(SurfaceWriter&&) noexcept;
  SurfaceWriter& operator=(SurfaceWriter&&) noexcept;
  // data[p] for every wall patch in the order of wall_patches(): xyz of the patch nodes, fields
  // on patch faces. Steps as for VolumeWriter::write.
  void write(int step, double time, const std::vector<ZoneSolution>& data);
  struct WallPatch {
    int zone;
    int patch;  // index into zones.blocks[zone].patches
  };
  const std::vector<WallPatch>& wall_patches() const { return walls_; }

 private:
  std::string path_;
  std::vector<std::string> variables_;
  std::vector<int> steps_;
  std::vector<double> times_;
  bool rewind_ = false;
  std::vector<WallPatch> walls_;
  mesh::MultiBlock zones_;
  std::unique_ptr<detail::SeriesFile> file_;  // open for modification between writes
};

}  // namespace flapwing::io

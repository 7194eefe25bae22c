#pragma once
// A ParaView file-series index ("<name>.vtk.series", JSON, ParaView 5.5 and later): the files of
// a time series with their physical times, so that ParaView opens the whole series in one go
// with the right times (File > Open the .series file; any reader, also legacy VTK, which a .pvd
// collection does not take).
#include <string>
#include <vector>

namespace flapwing::io {

class FileSeriesIndex {
 public:
  // keep_before: a continued series keeps the entries of an existing index at `path` with time
  // below this value (s) and drops the rest; -infinity (a new series) starts empty.
  FileSeriesIndex(std::string path, double keep_before);
  // Adds (or replaces the entry at the same time) the data file `file` (stored relative to the
  // index's folder) at `time` (s) and rewrites the index (a temporary file, then renamed).
  void add(double time, const std::string& file);
  const std::string& path() const { return path_; }

  struct Entry {
    double time;
    std::string file;
  };
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  void write() const;
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace flapwing::io

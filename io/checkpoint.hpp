#pragma once
// HDF5 checkpoints: everything needed to continue a run bit for bit. Zone data are stored by
// zone (input-file block) so that a run restarted on any number of ranks can continue.
// Layout:  /            attributes: format (int, 1), step (int64), time (double),
//                       settings (TOML text, variable-length UTF-8 string; fixed length is read)
//          /zones/<zone name>/<field>   datasets (double), attribute "zone" = zone index
//          /global/<name>               datasets (double): beam state, accelerator history ...
//          /integers/<name>             datasets (int64)
// Files are written to "<path>.tmp" and renamed, so a crash never leaves a half-written file.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace flapwing::io {

struct Checkpoint {
  std::int64_t step = 0;
  double time = 0.0;
  std::string settings_toml;
  std::vector<std::string> zone_names;
  // zone_fields[field][zone] = values (any length; the writer stores it as a 1D dataset)
  std::map<std::string, std::vector<std::vector<double>>> zone_fields;
  std::map<std::string, std::vector<double>> global;
  std::map<std::string, std::vector<std::int64_t>> integers;
};

// Zone fields made as they are written, beside those of the Checkpoint: the writer asks for each
// (field, zone) once, in the order of the file (zone by zone, within a zone by field name, all
// fields merged) and holds one at a time; after a failure it asks no more.
struct StreamedZoneFields {
  std::vector<std::string> names;
  std::function<std::vector<double>(const std::string& field, std::size_t zone)> get;
};

void write_checkpoint(const std::string& path, const Checkpoint& c,
                      const StreamedZoneFields& streamed = {});  // atomic (tmp + rename)
Checkpoint read_checkpoint(const std::string& path);  // InputError naming file/dataset on failure

// Writes "<prefix>_<step 8 digits>.h5" and deletes all but the newest `keep` files of that
// prefix (by step; the file just written is always kept). Returns the path written.
std::string write_rotating_checkpoint(const std::string& prefix, const Checkpoint& c, int keep,
                                      const StreamedZoneFields& streamed = {});

}  // namespace flapwing::io

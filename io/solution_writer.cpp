// VolumeWriter: the time-series volume file (one 3D zone per block, BCs through families).
#include "io/solution_writer.hpp"

#include <cgnslib.h>

#include <filesystem>

#include "io/cgns_write_parts.hpp"
#include "io/series_file.hpp"
#include "io/solution_series.hpp"
#include "mesh/error.hpp"

namespace flapwing::io {

using detail::CgnsFile;

namespace {

std::vector<detail::SeriesZone> series_zones(const mesh::MultiBlock& grid) {
  std::vector<detail::SeriesZone> zones;
  for (const auto& b : grid.blocks) {
    const mesh::Ijk n = b.nodes();
    zones.push_back({b.name, {n[0], n[1], n[2]}});
  }
  return zones;
}

}  // namespace

VolumeWriter::VolumeWriter(std::string path, const mesh::MultiBlock& zones,
                           std::vector<std::string> variables, const std::string& settings_toml,
                           SeriesStart start)
    : path_(std::move(path)), variables_(std::move(variables)), zones_(zones) {
  for (auto& b : zones_.blocks) b.xyz.clear();  // only the topology is kept
  std::error_code ec;
  if (start == SeriesStart::Continue && std::filesystem::exists(path_, ec)) {
    file_ = std::make_unique<detail::SeriesFile>(path_);
    file_->update([&](const CgnsFile& f) {
      detail::continue_series(f, 3, series_zones(zones_), settings_toml, steps_, times_);
    });
    rewind_ = true;
    return;
  }
  file_ = std::make_unique<detail::SeriesFile>(path_, [&](const CgnsFile& f) {
    const int B = detail::write_base(f, 3);
    f.check(cg_simulation_type_write(f.fn(), B, CGNS_ENUMV(TimeAccurate)), "/Base",
            "cannot write SimulationType");
    detail::write_families(f, B, detail::families_of(f, zones_));
    for (const auto& z : series_zones(zones_)) {
      const int Z = detail::write_zone(f, B, z.name, z.nodes);
      detail::write_patches(f, B, Z, zones_.blocks[Z - 1]);
      if (zones.blocks[Z - 1].has_coordinates()) {
        detail::write_coordinates(f, B, Z, z.name, "GridCoordinates", z.nodes,
                                  zones.blocks[Z - 1].xyz);
      }
    }
    detail::write_settings_descriptor(f, B, settings_toml, false);
  });
}

VolumeWriter::~VolumeWriter() = default;
VolumeWriter::VolumeWriter(VolumeWriter&&) noexcept = default;
VolumeWriter& VolumeWriter::operator=(VolumeWriter&&) noexcept = default;

void VolumeWriter::write(int step, double time, const std::vector<ZoneSolution>& data) {
  FLAPWING_ASSERT(data.size() == zones_.blocks.size());
  write(step, time, [&](std::size_t z) { return data[z]; });
}

void VolumeWriter::write(int step, double time, const ZoneSource& zone_data) {
  std::vector<int> steps = steps_;  // the writer's record changes only with the file
  std::vector<double> times = times_;
  file_->update([&](const CgnsFile& f) {
    detail::write_level(f, series_zones(zones_), variables_, steps, times, step, time, zone_data,
                        rewind_);
  });
  steps_ = std::move(steps);
  times_ = std::move(times);
  rewind_ = false;
}

}  // namespace flapwing::io

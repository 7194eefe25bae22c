// SurfaceWriter: the wall patches as 2D zones (cell dimension 2, physical dimension 3).
#include <cgnslib.h>

#include <filesystem>
#include <set>

#include "io/cgns_write_parts.hpp"
#include "io/series_file.hpp"
#include "io/solution_series.hpp"
#include "io/solution_writer.hpp"
#include "mesh/error.hpp"

namespace flapwing::io {

using detail::CgnsFile;

std::array<int, 2> patch_directions(mesh::Face face) {
  const int d = mesh::face_dir(face);
  return d == 0 ? std::array<int, 2>{1, 2}
                : (d == 1 ? std::array<int, 2>{0, 2} : std::array<int, 2>{0, 1});
}

std::vector<double> patch_coordinates(const mesh::Block& block, const mesh::Patch& patch) {
  FLAPWING_ASSERT(block.has_coordinates());
  std::vector<double> xyz;
  const mesh::NodeRange& r = patch.range;
  xyz.reserve(3 * std::size_t(r.hi[0] - r.lo[0] + 1) * (r.hi[1] - r.lo[1] + 1) *
              (r.hi[2] - r.lo[2] + 1));
  for (int k = r.lo[2]; k <= r.hi[2]; ++k)
    for (int j = r.lo[1]; j <= r.hi[1]; ++j)
      for (int i = r.lo[0]; i <= r.hi[0]; ++i) {
        const double* x = block.node(i, j, k);
        xyz.insert(xyz.end(), x, x + 3);
      }
  return xyz;
}

namespace {

std::vector<int> patch_nodes(const mesh::Patch& p) {
  const auto t = patch_directions(p.face);
  return {p.range.hi[t[0]] - p.range.lo[t[0]] + 1, p.range.hi[t[1]] - p.range.lo[t[1]] + 1};
}

// One surface zone per wall patch, named "<zone>_<patch>" (made unique within 32 characters).
std::vector<detail::SeriesZone> surface_zones(const mesh::MultiBlock& grid,
                                              const std::vector<SurfaceWriter::WallPatch>& walls) {
  std::vector<detail::SeriesZone> zones;
  std::set<std::string> used;
  for (const auto& w : walls) {
    const mesh::Block& b = grid.blocks[w.zone];
    const mesh::Patch& p = b.patches[w.patch];
    std::string name = detail::valid_node_name(b.name + "_" + p.name);
    for (int k = 2; used.count(name); ++k) {
      const std::string suffix = "_" + std::to_string(k);
      name = detail::valid_node_name(b.name + "_" + p.name).substr(0, 32 - suffix.size()) + suffix;
    }
    used.insert(name);
    zones.push_back({name, patch_nodes(p)});
  }
  return zones;
}

}  // namespace

SurfaceWriter::SurfaceWriter(std::string path, const mesh::MultiBlock& zones,
                             std::vector<std::string> variables, const std::string& settings_toml,
                             SeriesStart start)
    : path_(std::move(path)), variables_(std::move(variables)), zones_(zones) {
  for (auto& b : zones_.blocks) b.xyz.clear();  // only the topology is kept
  std::map<std::string, mesh::BcKind> families;
  for (int z = 0; z < int(zones_.blocks.size()); ++z) {
    const auto& patches = zones_.blocks[z].patches;
    for (int p = 0; p < int(patches.size()); ++p) {
      if (patches[p].kind != mesh::BcKind::Wall) continue;
      walls_.push_back({z, p});
      families.emplace(detail::family_of(patches[p]), mesh::BcKind::Wall);
    }
  }
  const auto series = surface_zones(zones_, walls_);
  std::error_code ec;
  if (start == SeriesStart::Continue && std::filesystem::exists(path_, ec)) {
    file_ = std::make_unique<detail::SeriesFile>(path_);
    file_->update([&](const CgnsFile& f) {
      detail::continue_series(f, 2, series, settings_toml, steps_, times_);
    });
    rewind_ = true;
    return;
  }
  file_ = std::make_unique<detail::SeriesFile>(path_, [&](const CgnsFile& f) {
    const int B = detail::write_base(f, 2);
    f.check(cg_simulation_type_write(f.fn(), B, CGNS_ENUMV(TimeAccurate)), "/Base",
            "cannot write SimulationType");
    detail::write_families(f, B, families);
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const int Z = detail::write_zone(f, B, series[w].name, series[w].nodes);
      const std::string node = "/Base/" + series[w].name;
      f.check(cg_goto(f.fn(), B, "Zone_t", Z, "end"), node, "cannot open the zone");
      const auto& patch = zones_.blocks[walls_[w].zone].patches[walls_[w].patch];
      detail::write_family_name(f, node, detail::family_of(patch));
      const mesh::Block& block = zones.blocks[walls_[w].zone];
      if (block.has_coordinates()) {
        detail::write_coordinates(f, B, Z, series[w].name, "GridCoordinates", series[w].nodes,
                                  patch_coordinates(block, patch));
      }
    }
    detail::write_settings_descriptor(f, B, settings_toml, false);
  });
}

SurfaceWriter::~SurfaceWriter() = default;
SurfaceWriter::SurfaceWriter(SurfaceWriter&&) noexcept = default;
SurfaceWriter& SurfaceWriter::operator=(SurfaceWriter&&) noexcept = default;

void SurfaceWriter::write(int step, double time, const std::vector<ZoneSolution>& data) {
  std::vector<int> steps = steps_;  // the writer's record changes only with the file
  std::vector<double> times = times_;
  file_->update([&](const CgnsFile& f) {
    FLAPWING_ASSERT(data.size() == walls_.size());
    detail::write_level(
        f, surface_zones(zones_, walls_), variables_, steps, times, step, time,
        [&](std::size_t w) { return data[w]; }, rewind_);
  });
  steps_ = std::move(steps);
  times_ = std::move(times);
  rewind_ = false;
}

}  // namespace flapwing::io

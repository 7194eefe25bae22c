#include "coupling/setup.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "mesh/error.hpp"

namespace flapwing::coupling {

std::unique_ptr<CaseSetup> setup_case(const RunOptions& opt, const mesh::Comm& comm) {
  auto owned = std::make_unique<CaseSetup>();
  CaseSetup& s = *owned;
  // Every rank reads the same file, but a read can still fail on one alone (a file system).
  mesh::together(comm, [&] {
    s.file = io::read_case(opt.input);
    s.settings = io::Settings::parse(s.file.settings_toml,
                                     opt.input + ":" + io::kSettingsDescriptor, opt.overrides);
    check_settings_against_case(s);
  });
  mesh::PartitionOptions po;
  po.ranks = comm.size();
  po.min_pieces = int(s.settings.integer("partition.min_pieces"));
  po.max_imbalance = s.settings.real("partition.max_imbalance");
  po.min_cells = int(s.settings.integer("partition.min_cells"));
  s.part = mesh::partition(s.file.grid, po, comm.rank());
  s.halo = std::make_unique<mesh::HaloExchange>(s.part, comm);
  // The solver works in lengths non-dimensional by the reference length.
  s.grid = std::make_unique<mesh::MovingGrid>(s.part, *s.halo, s.settings.real("flow.length"));
  check_cell_volumes(s, comm, opt.input);
  return owned;
}

void CaseSetup::release_zone_coordinates() {
  for (auto& z : file.grid.blocks) z.xyz = {};
}

void check_settings_against_case(const CaseSetup& s) {
  const std::string& prefix = s.settings.text("output.prefix");
  if (prefix.empty())
    throw InputError(
        "settings: 'output.prefix' is empty (the outputs would be hidden files "
        "named '.volume.cgns', ...): give the outputs a name");
  if (prefix.find('/') != std::string::npos)
    throw InputError("settings: 'output.prefix' = \"" + prefix +
                     "\" holds a '/': put the directory in 'output.directory'");
  const std::string& sliding = s.settings.text("bc.sliding_family");
  if (sliding.empty()) return;
  std::set<std::string> walls;
  for (const auto& z : s.file.grid.blocks)
    for (const auto& p : z.patches)
      if (p.kind == mesh::BcKind::Wall) walls.insert(p.family);
  if (walls.count(sliding)) return;
  std::string list;
  for (const auto& w : walls) list += (list.empty() ? "" : ", ") + w;
  throw InputError("settings: 'bc.sliding_family' = \"" + sliding + "\" names no wall family of " +
                   s.file.path + " (wall families: " + (list.empty() ? "none" : list) + ")");
}

void check_cell_volumes(const CaseSetup& s, const mesh::Comm& comm, const std::string& source) {
  std::string msg;
  for (std::size_t l = 0; l < s.metrics().size() && msg.empty(); ++l) {
    const mesh::Block& b = s.part.pieces.blocks[s.part.local[l]];
    const mesh::BlockMetrics& m = s.metrics()[l];
    for (int k = 0; k < b.cells[2] && msg.empty(); ++k)
      for (int j = 0; j < b.cells[1] && msg.empty(); ++j)
        for (int i = 0; i < b.cells[0] && msg.empty(); ++i) {
          const double v = m.volume(i, j, k, 0);
          if (v > 0.0 && std::isfinite(v)) continue;
          const auto& z = s.file.grid.blocks[b.zone];
          const double* c = m.centre(i, j, k);
          std::ostringstream o;
          o << source << ": zone '" << z.name << "' cell (" << i + b.zone_offset[0] + 1 << ", "
            << j + b.zone_offset[1] + 1 << ", " << k + b.zone_offset[2] + 1 << ") has volume " << v
            << " at (" << c[0] << ", " << c[1] << ", " << c[2]
            << "): the grid is left-handed or folded there";
          msg = o.str();
        }
  }
  const std::string first = comm.first_message(msg, !msg.empty());
  if (!first.empty()) throw InputError(first);
}

GridSummary summarise_grid(const CaseSetup& s, const mesh::Comm& comm) {
  double vmin = std::numeric_limits<double>::infinity(), vmax = 0.0;
  long cells = 0;
  for (std::size_t l = 0; l < s.metrics().size(); ++l) {
    const mesh::Block& b = s.part.pieces.blocks[s.part.local[l]];
    cells += b.num_cells();
    for (int k = 0; k < b.cells[2]; ++k)
      for (int j = 0; j < b.cells[1]; ++j)
        for (int i = 0; i < b.cells[0]; ++i) {
          vmin = std::min(vmin, s.metrics()[l].volume(i, j, k, 0));
          vmax = std::max(vmax, s.metrics()[l].volume(i, j, k, 0));
        }
  }
  return {comm.min(vmin), comm.max(vmax), comm.sum(cells), comm.sum(s.halo->ghost_cells())};
}

}  // namespace flapwing::coupling

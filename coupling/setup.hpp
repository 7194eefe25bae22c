#pragma once
// Everything a run sets up before time stepping: the case file and its settings, the partition
// into pieces, halo exchange, and the grid of the local pieces (mesh/moving_grid.hpp: their
// coordinates, metrics with a quality check, and later their motion).
#include <memory>
#include <string>
#include <vector>

#include "io/cgns_case.hpp"
#include "io/settings.hpp"
#include "mesh/comm.hpp"
#include "mesh/halo.hpp"
#include "mesh/metrics.hpp"
#include "mesh/moving_grid.hpp"
#include "mesh/partition.hpp"

namespace flapwing::coupling {

struct RunOptions {
  std::string input;                   // input.cgns
  std::string restart;                 // checkpoint to continue from ("" = fresh start)
  std::vector<std::string> overrides;  // --set section.key=value
  bool check_only = false;             // read, check, partition, then stop
};

struct CaseSetup {
  CaseSetup() = default;
  CaseSetup(const CaseSetup&) = delete;  // the grid refers to part
  CaseSetup& operator=(const CaseSetup&) = delete;
  io::CaseFile file;  // zones with coordinates (every rank reads the file)
  io::Settings settings;
  mesh::Partition part;
  std::unique_ptr<mesh::HaloExchange> halo;
  std::unique_ptr<mesh::MovingGrid> grid;  // the local pieces' geometry (at rest until moved)
  const std::vector<mesh::BlockMetrics>& metrics() const { return grid->metrics(); }
  // The zones' node coordinates serve the set-up only (the pieces' own, the moving grid's
  // reference and wall nodes, the outputs' first grid): released, every rank keeps the zones'
  // topology (the whole grid on every rank would be 24 bytes per node and rank).
  void release_zone_coordinates();
};

// Reads and checks the case on every rank (all ranks see the same file, so they fail alike and
// never hang), partitions it and computes metrics. Throws InputError.
std::unique_ptr<CaseSetup> setup_case(const RunOptions& opt, const mesh::Comm& comm);

// Settings that must agree with the case: a sliding family that is a wall family of the case,
// an output prefix that names files. InputError naming the key and value.
void check_settings_against_case(const CaseSetup& s);

// Stops with an InputError naming the zone, cell and its volume if any cell volume is not
// positive (a left-handed or folded grid).
void check_cell_volumes(const CaseSetup& s, const mesh::Comm& comm, const std::string& source);

struct GridSummary {
  double min_volume, max_volume;
  long cells, ghost_cells;
};
GridSummary summarise_grid(const CaseSetup& s, const mesh::Comm& comm);

}  // namespace flapwing::coupling

// flapwing-wing-grid: writes a case file with a C-H (or, --topology co, C-O) grid around the
// Heathcote et al. (2008) NACA 0012 rectangular wing and the case settings for their water-tunnel
// conditions, and prints the grid's quality.
//   flapwing-wing-grid --level coarse [--topology co] -o wing.cgns [--set section.key=value]...
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "flapwing_version.hpp"
#include "io/cgns_case.hpp"
#include "io/settings.hpp"
#include "mesh/error.hpp"
#include "mesh/quality.hpp"
#include "mesh/wall_geometry.hpp"
#include "mesh/wing_co_grid.hpp"
#include "mesh/wing_grid.hpp"
#include "mesh/wing_plot3d.hpp"

namespace {

bool schema_has(const std::string& key) {
  for (const auto& k : flapwing::io::settings_schema())
    if (k.key == key) return true;
  return false;
}

// Heathcote, Wang & Gursul (2008): water, U = 0.3 m/s, c = 0.1 m, Re = 30,000. The flow is
// incompressible; the preconditioned (Weiss-Smith) compressible solver runs it at M = 0.05,
// where compressibility changes the loads by O(M^2) = 0.25 % while the preconditioned system
// stays well conditioned (plunge speeds reach 0.64 U at k = 1.82: local M < 0.09).
std::string heathcote_settings(const flapwing::mesh::WingGridSpec& s, const std::string& level) {
  std::ostringstream t;
  t << "[case]\ntitle = \"Heathcote et al. (2008) NACA 00" << int(100 * s.thickness + 0.5)
    << " rectangular wing, " << level << " grid\"\n";
  t << "[flow]\nmach = 0.05\nreynolds = 30000.0\nlength = " << s.chord
    << "\nvelocity = 0.3\ndensity = 1000.0\n";
  if (schema_has("time.mode")) t << "[time]\nmode = \"unsteady\"\n";
  return t.str();
}

// Leading-edge spacing at the root (the first wall cell of the block that starts at the leading
// edge) and the cells with nearly flat corners, against the limits the wing grids aim at.
std::string wing_report(const flapwing::mesh::MultiBlock& grid,
                        const flapwing::mesh::WingGridSpec& spec,
                        const flapwing::mesh::GridQuality& q) {
  std::ostringstream o;
  for (const auto& b : grid.blocks)
    if (b.name.rfind("wing_lower_span1", 0) == 0) {
      const double *a = b.node(0, 0, 0), *c = b.node(1, 0, 0);
      o << "leading-edge spacing at the root "
        << std::hypot(c[0] - a[0], c[1] - a[1], c[2] - a[2]) / spec.chord << " c\n";
      break;
    }
  if (spec.topology == flapwing::mesh::WingTopology::CO) {
    const auto in = flapwing::mesh::grid_quality(
        grid, [&](const flapwing::mesh::Block& b, const flapwing::mesh::Ijk& c) {
          return flapwing::mesh::co_inboard_cell(spec, b, c);
        });
    o << "max stretching i/j/k inboard of the tip (k < n_span - 2) " << in.max_stretching[0]
      << " / " << in.max_stretching[1] << " / " << in.max_stretching[2] << "\n";
    for (int d = 0; d < 3; ++d)
      o << "  max stretching "
        << "ijk"[d] << " there at " << flapwing::mesh::cell_position(grid, in.max_stretching_at[d])
        << "\n";
  }
  // The wall against the straight NACA 00xx prism with a flat tip: volume A c^2 b, A the section
  // area 10 t (0.2969 2/3 - 0.1260/2 - 0.3516/3 + 0.2843/4 - 0.1036/5) (mesh/naca.hpp).
  const auto g = flapwing::mesh::wall_geometry(grid, 0.0, 1e-12 * spec.chord);
  const double t = spec.thickness, c = spec.chord;
  const double prism =
      10.0 * t * (0.2969 * 2.0 / 3.0 - 0.1260 / 2.0 - 0.3516 / 3.0 + 0.2843 / 4.0 - 0.1036 / 5.0) *
      c * c * spec.semi_span;
  o << "wall: area " << g.area << " m^2, volume " << g.volume << " m^3 (" << g.volume / prism
    << " x the prism with a flat tip), open edges " << g.open_edges << ", section deviation "
    << flapwing::mesh::naca_section_deviation(grid, t, c, spec.semi_span * (1.0 - 1e-12)) / c
    << " c up to the tip\n";
  long count = 0;
  const auto flat = flapwing::mesh::flat_corner_cells(grid, 170.0, 12, count);
  o << "cells with a face corner above 170 degrees: " << count << "\n";
  for (const auto& f : flat)
    o << "  " << flapwing::mesh::cell_position(grid, f.at) << " " << f.angle << " deg\n";
  o << "limits: stretching <= 1.25 " << (q.max_stretching_any() <= 1.25 ? "met" : "NOT met")
    << ", wall orthogonality >= 0.85 " << (q.min_wall_orthogonality >= 0.85 ? "met" : "NOT met")
    << ", first cell <= 5e-4 c " << (q.max_first_cell <= 5e-4 * spec.chord ? "met" : "NOT met")
    << "\n";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"flapwing-wing-grid " FLAPWING_VERSION
               ": C-H or C-O grid around a rectangular NACA 00xx wing (Heathcote et al. 2008) "
               "as a flapwing case file"};
  std::string level = "coarse", topology = "ch", output = "wing.cgns", plot3d, settings_file;
  std::vector<std::string> overrides;
  bool no_case = false;
  flapwing::mesh::WingGridSpec cli;
  app.add_option("--level", level,
                 "coarse (~77k cells), medium (~151k), paper (~390k), fine (~1.2M)")
      ->capture_default_str();
  app.add_option("--topology", topology,
                 "ch: C-H grid, tip closed by a thinned cap; co: C-O grid, the true section up "
                 "to a flat tip face (levels ~98k, ~192k, ~396k, ~781k cells)")
      ->capture_default_str();
  app.add_option("-o,--output", output, "case file to write")->capture_default_str();
  app.add_option("--settings", settings_file,
                 "TOML settings of the case (e.g. examples/heathcote-flexible/settings.toml) "
                 "instead of the built-in Heathcote flow conditions")
      ->check(CLI::ExistingFile);
  app.add_option("--set", overrides, "override a setting: section.key=value (repeatable)");
  app.add_option("--thickness", cli.thickness, "section thickness t/c")->capture_default_str();
  app.add_option("--chord", cli.chord, "chord c, m")->capture_default_str();
  app.add_option("--semi-span", cli.semi_span, "semi-span b, m")->capture_default_str();
  app.add_option("--far-field", cli.far_field, "far-field distance / c (>= 15)")
      ->capture_default_str();
  app.add_option("--first-cell", cli.first_cell, "wall-normal first cell / c")
      ->capture_default_str();
  // Grid shape (grid studies): each replaces the level's value only when given.
  app.add_option("--le-spacing", cli.le_spacing, "chordwise spacing at the leading edge / c");
  app.add_option("--te-spacing", cli.te_spacing, "chordwise spacing at the trailing edge / c");
  app.add_option("--tip-spacing", cli.tip_spacing, "spanwise spacing at the tip / c");
  app.add_option("--tip-length", cli.tip_length, "spanwise length of the tip cap / c");
  app.add_option("--wake-growth", cli.wake_growth, "wake-cut first cell at the outflow / first");
  app.add_option("--fold-blend", cli.fold_blend,
                 "turn of the grid lines round the leading-edge fold / first zeta spacing");
  app.add_option("--n-section", cli.n_section, "cells per side of the section");
  app.add_option("--n-wake", cli.n_wake, "cells along each wake cut");
  app.add_option("--n-normal", cli.n_normal, "cells wall to far field");
  app.add_option("--n-span", cli.n_span, "cells along the wing span");
  app.add_option("--n-outboard", cli.n_outboard, "cells from the tip to the spanwise far field");
  app.add_option("--n-tip", cli.n_tip, "C-O: cells across each half of the tip face");
  app.add_option("--map-centre", cli.map_centre, "C-O: centre x0 / c of the conformal map");
  app.add_option("--tip-te-length", cli.tip_te_length,
                 "C-O: length / c of the tip face's trailing-edge column");
  app.add_option("--fan-width", cli.fan_width, "C-O: width of the fan round the tip edge");
  app.add_option("--plot3d", plot3d, "also write the grid as formatted multi-block Plot3D");
  app.add_flag("--no-case", no_case, "only build the grid and print its quality");
  CLI11_PARSE(app, argc, argv);
  try {
    auto spec = flapwing::mesh::wing_grid_spec(flapwing::mesh::wing_level_from_name(level),
                                               flapwing::mesh::wing_topology_from_name(topology));
    // Only the options given replace the level's values (a level may differ from the
    // defaults shown).
    if (app.count("--thickness")) spec.thickness = cli.thickness;
    if (app.count("--chord")) spec.chord = cli.chord;
    if (app.count("--semi-span")) spec.semi_span = cli.semi_span;
    if (app.count("--far-field")) spec.far_field = cli.far_field;
    if (app.count("--first-cell")) spec.first_cell = cli.first_cell;
    if (app.count("--le-spacing")) spec.le_spacing = cli.le_spacing;
    if (app.count("--te-spacing")) spec.te_spacing = cli.te_spacing;
    if (app.count("--tip-spacing")) spec.tip_spacing = cli.tip_spacing;
    if (app.count("--tip-length")) spec.tip_length = cli.tip_length;
    if (app.count("--wake-growth")) spec.wake_growth = cli.wake_growth;
    if (app.count("--fold-blend")) spec.fold_blend = cli.fold_blend;
    if (app.count("--n-section")) spec.n_section = cli.n_section;
    if (app.count("--n-wake")) spec.n_wake = cli.n_wake;
    if (app.count("--n-normal")) spec.n_normal = cli.n_normal;
    if (app.count("--n-span")) spec.n_span = cli.n_span;
    if (app.count("--n-outboard")) spec.n_outboard = cli.n_outboard;
    if (app.count("--n-tip")) spec.n_tip = cli.n_tip;
    if (app.count("--map-centre")) spec.map_centre = cli.map_centre;
    if (app.count("--tip-te-length")) spec.tip_te_length = cli.tip_te_length;
    if (app.count("--fan-width")) spec.fan_width = cli.fan_width;
    // Settings first: a bad --set fails before any work.
    std::string text = heathcote_settings(spec, level), source = "flapwing-wing-grid";
    if (!settings_file.empty()) {
      std::ifstream in(settings_file);
      std::stringstream buf;
      buf << in.rdbuf();
      if (!in) throw flapwing::InputError(settings_file + ": cannot read the settings file");
      text = buf.str();
      source = settings_file;
    }
    const auto settings = flapwing::io::Settings::parse(text, source, overrides).to_toml();
    const auto t0 = std::chrono::steady_clock::now();
    const auto grid = flapwing::mesh::make_wing_grid(spec);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto q = flapwing::mesh::grid_quality(grid);
    std::cout << "flapwing-wing-grid: " << level << " " << topology << " grid built in " << secs
              << " s\n"
              << q.report(grid) << wing_report(grid, spec, q);
    if (q.min_volume <= 0.0) throw flapwing::InputError("the grid has a non-positive cell");
    if (!plot3d.empty()) flapwing::mesh::write_plot3d(plot3d, grid);
    if (!no_case) {
      flapwing::io::write_case(output, grid, settings);
      std::cout << "flapwing-wing-grid: wrote " << output << " (" << grid.blocks.size()
                << " zones, " << grid.num_cells() << " cells)\n";
    }
  } catch (const flapwing::InputError& e) {
    std::cerr << "flapwing-wing-grid: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

#include "mesh/wing_grid.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "mesh/error.hpp"
#include "mesh/wing_blocks.hpp"
#include "mesh/wing_co_grid.hpp"
#include "mesh/wing_section.hpp"
#include "mesh/wing_spacing.hpp"

namespace flapwing::mesh {

WingLevel wing_level_from_name(const std::string& name) {
  for (WingLevel l : {WingLevel::Coarse, WingLevel::Medium, WingLevel::Paper, WingLevel::Fine})
    if (name == wing_level_name(l)) return l;
  throw InputError("wing grid level '" + name + "' is not known (coarse, medium, paper, fine)");
}

const char* wing_level_name(WingLevel level) {
  switch (level) {
    case WingLevel::Coarse:
      return "coarse";
    case WingLevel::Medium:
      return "medium";
    case WingLevel::Paper:
      return "paper";
    case WingLevel::Fine:
      return "fine";
  }
  return "?";
}

WingTopology wing_topology_from_name(const std::string& name) {
  if (name == "ch") return WingTopology::CH;
  if (name == "co") return WingTopology::CO;
  throw InputError("wing grid topology '" + name + "' is not known (ch, co)");
}

const char* wing_topology_name(WingTopology topology) {
  return topology == WingTopology::CO ? "co" : "ch";
}

WingGridSpec wing_grid_spec(WingLevel level, WingTopology topology) {
  return topology == WingTopology::CO ? wing_co_grid_spec(level) : wing_grid_spec(level);
}

WingGridSpec wing_grid_spec(WingLevel level) {
  WingGridSpec s;  // the coarse level
  switch (level) {
    case WingLevel::Coarse:  // 78 x 52 x (6 + 13) = 77,064 cells, 8 blocks
      s.tip_length = 1.2;
      break;
    case WingLevel::Medium:  // 104 x 52 x (10 + 18) = 151,424 cells, 8 blocks
      s.n_section = 30, s.n_wake = 22, s.n_normal = 52, s.n_span = 10, s.n_outboard = 18;
      s.le_spacing = 0.008, s.te_spacing = 0.06, s.tip_spacing = 0.12, s.tip_length = 0.6;
      s.fold_blend = 0.75;
      break;
    case WingLevel::Paper:  // 162 x 56 x (18 + 25) = 390,096 cells, 16 blocks
      s.n_section = 51, s.n_wake = 30, s.n_normal = 56, s.n_span = 18, s.n_outboard = 25;
      s.le_spacing = 0.005, s.te_spacing = 0.02, s.tip_spacing = 0.05, s.tip_length = 0.36;
      s.fold_blend = 0.75, s.normal_blocks = 2;
      break;
    case WingLevel::Fine:  // 328 x 64 x (26 + 31) = 1,196,544 cells, 24 blocks
      s.n_section = 128, s.n_wake = 36, s.n_normal = 64, s.n_span = 26, s.n_outboard = 31;
      s.le_spacing = 0.002, s.te_spacing = 0.01, s.tip_spacing = 0.02, s.tip_length = 0.36;
      s.first_cell = 4.6e-4, s.fold_blend = 0.75;
      s.normal_blocks = 2;
      s.span_blocks = 2;
      break;
  }
  return s;
}

std::string spec_number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

void check_wing_spec_shared(const WingGridSpec& s, const std::string& label) {
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) throw InputError(label + ": " + what);
  };
  const auto num = spec_number;
  need(s.thickness > 0.0 && s.thickness <= 0.3, "thickness must be in (0, 0.3]");
  need(s.chord > 0.0 && s.semi_span > 0.0, "chord and semi_span must be positive");
  need(s.wake_growth >= 1.0 && s.wake_growth <= 100.0, "wake_growth must be in [1, 100]");
  need(s.far_field >= 15.0, "far_field must be at least 15 chords");
  need(s.first_cell > 0.0 && s.first_cell < 0.05, "first_cell must be in (0, 0.05) chords");
  need(s.span_blocks >= 1 && s.n_span / s.span_blocks >= 2, "too many span blocks");
  need(s.normal_blocks >= 1 && s.n_normal / s.normal_blocks >= 2, "too many normal blocks");
  need(s.tip_spacing > 0.0 && s.tip_spacing * s.n_span < s.semi_span / s.chord,
       "tip_spacing = " + num(s.tip_spacing) + " c too large for n_span = " +
           std::to_string(s.n_span) + " cells on the " + num(s.semi_span / s.chord) + " c span");
}

namespace {

void check_spec(const WingGridSpec& s) {
  check_wing_spec_shared(s, "wing grid");
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("wing grid: " + what);
  };
  need(s.fold_blend >= 0.1 && s.fold_blend <= 10.0,
       "fold_blend = " + spec_number(s.fold_blend) + " must be in [0.1, 10]");
  need(
      s.le_spacing > 0.0 && s.te_spacing > 0.0 && (s.le_spacing + s.te_spacing) * s.n_section < 4.0,
      "le_spacing and te_spacing must be positive and fit n_section");
  need(s.n_span >= 2 && s.n_outboard >= 2, "n_span and n_outboard must be at least 2");
  const double tip = s.tip_length > 0.0 ? s.tip_length : 2.0 * s.thickness;
  need(tip < s.semi_span / s.chord, "tip_length must be shorter than the span");
}

// Spanwise stations (chords): geometric towards the tip from both sides.
std::vector<double> span_stations(const WingGridSpec& s) {
  const double b = s.semi_span / s.chord;
  const auto in = geometric_points(b, s.tip_spacing, s.n_span);
  const auto out = geometric_points(s.far_field, s.tip_spacing, s.n_outboard);
  std::vector<double> y;
  for (int k = 0; k <= s.n_span; ++k) y.push_back(b - in[s.n_span - k]);
  y.front() = 0.0;
  for (int k = 1; k <= s.n_outboard; ++k) y.push_back(b + out[k]);
  return y;
}

// Section thickness factor: 1 inboard, cos(pi eta / 2) over the tip cap, 0 beyond it. The
// cap joins the wing with zero slope and closes with the finite slope pi / (2 tip_length), so
// that neighbouring stations of the cap differ little in shape and the spanwise cell lengths
// stay smooth up to the tip (an elliptic cap, infinitely steep at the tip, cannot).
double thickness_factor(double y, double b, double tip) {
  if (y >= b) return 0.0;
  const double eta = (y - (b - tip)) / tip;
  return eta <= 0.0 ? 1.0 : std::cos(0.5 * M_PI * std::min(eta, 1.0));
}

Block wing_zone(const WingGridSpec& s) {
  const double b = s.semi_span / s.chord;
  const double tip = s.tip_length > 0.0 ? s.tip_length : 2.0 * s.thickness;
  const auto y = span_stations(s);
  SectionSpec sec;
  sec.thickness = s.thickness;
  sec.height = std::sqrt(1.0 + s.far_field);
  sec.first_cell = s.first_cell;
  sec.le_spacing = s.le_spacing;
  sec.te_spacing = s.te_spacing;
  sec.wake_growth = s.wake_growth;
  sec.fold_blend = s.fold_blend;
  sec.n_section = s.n_section;
  sec.n_wake = s.n_wake;
  sec.n_normal = s.n_normal;
  Block z;
  z.id = 0;
  z.name = "wing";
  z.cells = {2 * (s.n_section + s.n_wake), s.n_normal, int(y.size()) - 1};
  z.xyz.resize(std::size_t(3) * z.num_nodes());
  std::map<double, SectionGrid> cache;  // most stations share tau = 1 or tau = 0
  for (int k = 0; k <= z.cells[2]; ++k) {
    sec.scale = thickness_factor(y[k], b, tip);
    auto it = cache.find(sec.scale);
    if (it == cache.end()) it = cache.emplace(sec.scale, make_section_grid(sec)).first;
    const SectionGrid& g = it->second;
    for (int j = 0; j <= z.cells[1]; ++j)
      for (int i = 0; i <= z.cells[0]; ++i) {
        double* p = z.node(i, j, k);
        p[0] = s.chord * g.at(i, j)[0];
        p[1] = s.chord * y[k];
        p[2] = s.chord * g.at(i, j)[1];
      }
  }
  return z;
}

// Zone BCs and the cuts onto itself (see wing_grid.hpp).
void zone_topology(Block& z, const WingGridSpec& s) {
  const int ni = z.cells[0], nj = z.cells[1], nk = z.cells[2];
  const int te = s.n_wake, le = ni / 2, kt = s.n_span;
  auto patch = [&](const char* family, BcKind kind, Face f, NodeRange r) {
    z.patches.push_back({family, family, kind, f, r});
  };
  patch("farfield", BcKind::Farfield, Face::IMin, {{0, 0, 0}, {0, nj, nk}});
  patch("farfield", BcKind::Farfield, Face::IMax, {{ni, 0, 0}, {ni, nj, nk}});
  patch("farfield", BcKind::Farfield, Face::JMax, {{0, nj, 0}, {ni, nj, nk}});
  patch("farfield", BcKind::Farfield, Face::KMax, {{0, 0, nk}, {ni, nj, nk}});
  patch("symmetry", BcKind::Symmetry, Face::KMin, {{0, 0, 0}, {ni, nj, 0}});
  patch("wing", BcKind::Wall, Face::JMin, {{te, 0, 0}, {ni - te, 0, kt}});
  // j = 0 folds onto itself: node (i, 0, k) coincides with (ni - i, 0, k), Transform [-1 -2 3].
  auto cut = [&](const char* name, int i0, int i1, int k0, int k1) {
    z.interfaces.push_back({name,
                            0,
                            Face::JMin,
                            {{i0, 0, k0}, {i1, 0, k1}},
                            Face::JMin,
                            {{ni - i0, 0, k0}, {ni - i1, 0, k1}},
                            {{-1, -2, 3}}});
  };
  cut("wake_upper", 0, te, 0, kt);
  cut("wake_lower", ni - te, ni, 0, kt);
  cut("outboard_upper", 0, le, kt, nk);
  cut("outboard_lower", le, ni, kt, nk);
}

}  // namespace

MultiBlock make_wing_grid(const WingGridSpec& s) {
  if (s.topology == WingTopology::CO) return make_wing_co_grid(s);
  check_spec(s);
  Block z = wing_zone(s);
  zone_topology(z, s);
  MultiBlock mb = split_wing_zone(z, s, "outboard");
  validate_topology(mb, "wing grid");
  return mb;
}

}  // namespace flapwing::mesh

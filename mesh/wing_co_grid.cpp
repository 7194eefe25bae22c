#include "mesh/wing_co_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "mesh/error.hpp"
#include "mesh/wing_blocks.hpp"
#include "mesh/wing_section.hpp"
#include "mesh/wing_spacing.hpp"

namespace flapwing::mesh {

WingGridSpec wing_co_grid_spec(WingLevel level) {
  WingGridSpec s;
  s.topology = WingTopology::CO;
  s.wake_growth = 4.0, s.fold_blend = 0.75;
  // Per level: cells per direction x ~1.26, spacings / ~1.26 (paper: leading edge 0.005 c).
  struct Row {
    int n_section, n_wake, n_normal, n_span, n_tip;
    double le, te, first, tip;
    int normal_blocks, span_blocks;
  };
  static const Row rows[] = {
      {19, 18, 44, 23, 7, 0.0074, 0.100, 4.8e-4, 0.0050, 1, 1},   // coarse
      {24, 23, 55, 29, 9, 0.0059, 0.079, 3.8e-4, 0.0040, 1, 1},   // medium
      {30, 28, 70, 37, 11, 0.0047, 0.063, 3.0e-4, 0.0032, 2, 1},  // paper
      {38, 36, 88, 46, 14, 0.0037, 0.050, 2.4e-4, 0.0025, 2, 2},  // fine
  };
  const Row& r = rows[int(level)];
  s.n_section = r.n_section, s.n_wake = r.n_wake, s.n_normal = r.n_normal;
  s.n_span = r.n_span, s.n_tip = r.n_tip, s.n_outboard = 0;
  s.le_spacing = r.le, s.te_spacing = r.te, s.first_cell = r.first, s.tip_spacing = r.tip;
  s.normal_blocks = r.normal_blocks, s.span_blocks = r.span_blocks;
  return s;
}

namespace {

const auto num = spec_number;

void check_co_spec(const WingGridSpec& s) {
  check_wing_spec_shared(s, "wing grid (C-O)");
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("wing grid (C-O): " + what);
  };
  need(s.n_span >= 2 && s.n_tip >= 2, "n_span and n_tip must be at least 2");
  need(s.map_centre > 0.0 && s.map_centre < 0.2,
       "map_centre = " + num(s.map_centre) + " must be in (0, 0.2) chords");
  need(s.tip_te_length > 0.0 && s.tip_te_length < 0.2,
       "tip_te_length = " + num(s.tip_te_length) + " must be in (0, 0.2) chords");
  need(s.fan_width > 0.1 && s.fan_width < 20.0, "fan_width must be in (0.1, 20)");
  need(s.fan_reach > 0.0, "fan_reach must be positive");
  need(s.tip_spacing < s.tip_te_length, "tip_spacing must be smaller than tip_te_length");
}

using P2 = std::array<double, 2>;

// The (wall-normal, spanwise) C-grid of one column (see wing_co_grid.hpp).
struct Column {
  bool wake = false;
  P2 wall{0, 0}, floor{0, 0};  // wall node and the tip face segment's chord-line end
  double tip = 0.0;            // length of the tip face segment (wake: of the floor run)
};

// Normalised integral Phi(sigma) of exp(-|sigma - c| / lambda) over [0, end].
double fan_fraction(double sigma, double c, double end, double lambda) {
  auto part = [&](double x) { return -lambda * std::expm1(-x / lambda); };
  const double total = part(c) + part(end - c);
  if (sigma <= c) return (part(c) - part(c - sigma)) / total;
  return (part(c) + part(sigma - c)) / total;
}

// (D, v) of the node at wall arc position sigma on the curve at distance d (b: side length),
// phi its share of the quarter circle.
P2 fan_point(const Column& col, double b, double sigma, double d, double phi, bool last) {
  if (last) return col.wake ? P2{0.0, col.tip + d} : P2{-col.tip, d};
  const double c = col.wake ? b + col.tip : b, quarter = 0.5 * M_PI * d;
  const double s = sigma + quarter * phi;
  if (s <= c) return {d, s - b};
  if (s < c + quarter) {
    const double th = (s - c) / d;
    return {d * std::cos(th), c - b + d * std::sin(th)};
  }
  return {-(s - c - quarter), d};  // over the tip face (section columns only)
}

Block co_zone(const WingGridSpec& s) {
  const double b = s.semi_span / s.chord;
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
  sec.x0 = s.map_centre;
  sec.smooth_leading_edge = false;
  const SectionLines sl = make_section_lines(sec);
  const int half = s.n_section + s.n_wake, ns = s.n_span, nk = s.n_span + s.n_tip;
  Block z;
  z.id = 0;
  z.name = "wing";
  z.cells = {2 * half, s.n_normal, nk};
  z.xyz.resize(std::size_t(3) * z.num_nodes());
  // Wall arc length from the leading edge (polyline of the wall nodes) for the tip face columns.
  std::vector<double> arc(s.n_section + 1, 0.0);
  for (int m = 1; m <= s.n_section; ++m) {
    const P2 a = sl.point(m - 1, 0.0), c = sl.point(m, 0.0);
    arc[m] = arc[m - 1] + std::hypot(c[0] - a[0], c[1] - a[1]);
  }
  const double x0 = sl.x0, x_end = 1.0 - s.tip_te_length;
  std::vector<double> sigma(nk + 1);
  const auto in = geometric_points(b, s.tip_spacing, ns);
  for (int k = 0; k <= ns; ++k) sigma[k] = b - in[ns - k];
  sigma[0] = 0.0;
  // The shares of the quarter circle, the same for every column of a kind (section or wake), from
  // a reference tip face of length tip_te_length: columns whose tip faces differ in length then
  // still put a node at the same angle round the tip (the circle is long far from the wall).
  const auto e_ref = geometric_points(s.tip_te_length, s.tip_spacing, s.n_tip);
  std::vector<double> sigma_ref(sigma.begin(), sigma.begin() + ns + 1);
  for (int q = 1; q <= s.n_tip; ++q) sigma_ref.push_back(b + e_ref[q]);
  const double end_ref = sigma_ref.back();
  auto share = [&](int k, bool wake, double d) {
    return d > 0.0 ? fan_fraction(sigma_ref[k], wake ? end_ref : b, end_ref,
                                  s.fan_width * std::min(d, s.fan_reach))
                   : 0.0;
  };
  for (int m = 0; m <= half; ++m) {
    Column col;
    col.wake = m > s.n_section;
    col.wall = sl.point(m, 0.0);
    if (col.wake) {
      col.tip = s.tip_te_length;
    } else {
      col.floor = {x0 + (x_end - x0) * arc[m] / arc[s.n_section], 0.0};
      col.tip = std::hypot(col.floor[0] - col.wall[0], col.floor[1] - col.wall[1]);
    }
    const auto e = geometric_points(col.tip, s.tip_spacing, s.n_tip);
    for (int q = 1; q <= s.n_tip; ++q) sigma[ns + q] = b + e[q];
    // Each line of constant k, d -> its point on the curve at distance d, sampled densely with
    // its arc length (the (D, v) plane is the developed surface of the column: lengths in it are
    // physical), so that the nodes sit at geometric distances along the line itself.
    const double length = sl.length(m), first = sl.first[std::size_t(m)];
    const int q_max = 800;
    std::vector<double> dq(q_max + 1), sq(q_max + 1, 0.0);
    for (int q = 0; q <= q_max; ++q)
      dq[q] = length * std::expm1(14.0 * q / q_max) / std::expm1(14.0);
    for (int k = 0; k <= nk; ++k) {
      auto at = [&](double d) {
        return fan_point(col, b, sigma[k], d, share(k, col.wake, d), k == nk);
      };
      P2 prev = at(0.0);
      for (int q = 1; q <= q_max; ++q) {
        const P2 p = at(dq[q]);
        sq[q] = sq[q - 1] + std::hypot(p[0] - prev[0], p[1] - prev[1]);
        prev = p;
      }
      const auto sj = geometric_points(sq.back(), first, s.n_normal);
      for (int j = 0; j <= s.n_normal; ++j) {
        const auto q = std::clamp<std::ptrdiff_t>(
            std::lower_bound(sq.begin(), sq.end(), sj[j]) - sq.begin(), 1, q_max);
        const double f = std::clamp((sj[j] - sq[q - 1]) / (sq[q] - sq[q - 1]), 0.0, 1.0);
        const double dj =
            j == 0 ? 0.0 : (j == s.n_normal ? length : dq[q - 1] + f * (dq[q] - dq[q - 1]));
        const P2 dv = at(dj);
        P2 xz;
        if (dv[0] >= 0.0 || col.wake) {
          xz = sl.point(m, std::max(0.0, dv[0]));
        } else {
          const double t = std::min(1.0, -dv[0] / col.tip);
          xz = {col.wall[0] + t * (col.floor[0] - col.wall[0]),
                col.wall[1] + t * (col.floor[1] - col.wall[1])};
        }
        if (k == nk) xz[1] = 0.0;  // the cut onto the mirror image: exactly on z = 0
        const double y = b + dv[1];
        double* up = z.node(half - m, j, k);
        double* lo = z.node(half + m, j, k);
        up[0] = lo[0] = s.chord * xz[0];
        up[1] = lo[1] = s.chord * (k == 0 ? 0.0 : y);
        up[2] = s.chord * xz[1];
        lo[2] = -s.chord * xz[1];
      }
    }
  }
  return z;
}

// Zone BCs and the cuts onto itself (see wing_co_grid.hpp).
void co_topology(Block& z, const WingGridSpec& s) {
  const int ni = z.cells[0], nj = z.cells[1], nk = z.cells[2];
  const int te = s.n_wake, half = ni / 2;
  auto patch = [&](const char* family, BcKind kind, Face f, NodeRange r) {
    z.patches.push_back({family, family, kind, f, r});
  };
  patch("farfield", BcKind::Farfield, Face::IMin, {{0, 0, 0}, {0, nj, nk}});
  patch("farfield", BcKind::Farfield, Face::IMax, {{ni, 0, 0}, {ni, nj, nk}});
  patch("farfield", BcKind::Farfield, Face::JMax, {{0, nj, 0}, {ni, nj, nk}});
  patch("symmetry", BcKind::Symmetry, Face::KMin, {{0, 0, 0}, {ni, nj, 0}});
  patch("wing", BcKind::Wall, Face::JMin, {{te, 0, 0}, {ni - te, 0, nk}});
  // The wake cut: node (i, 0, k) coincides with (ni - i, 0, k), Transform [-1 -2 3].
  auto wake = [&](const char* name, int i0, int i1) {
    z.interfaces.push_back({name,
                            0,
                            Face::JMin,
                            {{i0, 0, 0}, {i1, 0, nk}},
                            Face::JMin,
                            {{ni - i0, 0, 0}, {ni - i1, 0, nk}},
                            {{-1, -2, 3}}});
  };
  wake("wake_upper", 0, te);
  wake("wake_lower", ni - te, ni);
  // The plane z = 0 outboard of the tip: node (i, j, nk) coincides with (ni - i, j, nk).
  auto floor = [&](const char* name, int i0, int i1) {
    z.interfaces.push_back({name,
                            0,
                            Face::KMax,
                            {{i0, 0, nk}, {i1, nj, nk}},
                            Face::KMax,
                            {{ni - i0, 0, nk}, {ni - i1, nj, nk}},
                            {{-1, 2, -3}}});
  };
  floor("outboard_upper", 0, half);
  floor("outboard_lower", half, ni);
}

}  // namespace

bool co_inboard_cell(const WingGridSpec& s, const Block& b, const Ijk& c) {
  if (b.name.find("_tip") != std::string::npos) return false;
  const auto at = b.name.find("_span");
  const int span = at == std::string::npos ? 1 : std::atoi(b.name.c_str() + at + 5);
  return (span - 1) * s.n_span / s.span_blocks + c[2] < s.n_span - 2;
}

MultiBlock make_wing_co_grid(const WingGridSpec& s) {
  check_co_spec(s);
  Block z = co_zone(s);
  co_topology(z, s);
  MultiBlock mb = split_wing_zone(z, s, "tip");
  validate_topology(mb, "wing grid (C-O)");
  return mb;
}

}  // namespace flapwing::mesh

// Wing grid generator: topology, geometry of the section and the tip, clustering and quality.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "mesh/naca.hpp"
#include "mesh/partition.hpp"
#include "mesh/quality.hpp"
#include "mesh/wing_grid.hpp"
#include "mesh/wing_section.hpp"

using namespace flapwing;

TEST_CASE("naca: NACA 0012 thickness, closed trailing edge", "[unit]") {
  // Abbott & von Doenhoff (1959), app. I: NACA 0012 y_t(0.30) = 0.06002, y_t(0.10) = 0.04683.
  CHECK(mesh::naca00_half_thickness(0.3, 0.12) == Approx(0.06002).epsilon(1e-3));
  CHECK(mesh::naca00_half_thickness(0.1, 0.12) == Approx(0.04683).epsilon(1e-3));
  CHECK(std::abs(mesh::naca00_half_thickness(1.0, 0.12)) < 1e-15);
  const double h = 1e-6;
  const double fd =
      (mesh::naca00_half_thickness(0.5 + h, 0.12) - mesh::naca00_half_thickness(0.5 - h, 0.12)) /
      (2 * h);
  CHECK(mesh::naca00_half_thickness_slope(0.5, 0.12) == Approx(fd).epsilon(1e-7));
}

namespace {
double dist(const std::array<double, 2>& a, const std::array<double, 2>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}
}  // namespace

TEST_CASE("wing section: wall on the NACA 0012, first cell, stretching, far field", "[unit]") {
  mesh::SectionSpec s;  // coarse defaults, full thickness
  const auto g = mesh::make_section_grid(s);
  const int half = s.n_section + s.n_wake;
  double max_ratio = 0.0, min_far = 1e9;
  for (int i = 0; i <= g.ni; ++i) {
    const auto w = g.at(i, 0);
    if (std::abs(i - half) <= s.n_section) {  // on the section: |z| = y_t(x), upper for i < half
      CHECK(std::abs(std::abs(w[1]) - mesh::naca00_half_thickness(w[0], 0.12)) < 1e-12);
      CHECK((i < half ? w[1] >= 0.0 : w[1] <= 0.0));
      CHECK(dist(g.at(i, 1), w) == Approx(s.first_cell).epsilon(2e-3));
    } else {  // wake cut: i and ni - i coincide
      CHECK(dist(w, g.at(g.ni - i, 0)) < 1e-14);
      CHECK(w[1] == 0.0);
    }
    for (int j = 1; j < g.nj; ++j) {
      const double a = dist(g.at(i, j - 1), g.at(i, j)), b = dist(g.at(i, j), g.at(i, j + 1));
      max_ratio = std::max({max_ratio, a / b, b / a});
    }
    // Far field: at least 15 chords from every point of the section (x in [0, 1], z = 0).
    const auto f = g.at(i, g.nj);
    min_far = std::min(min_far, std::hypot(f[0] - std::clamp(f[0], 0.0, 1.0), f[1]));
  }
  CHECK(max_ratio < 1.2);
  CHECK(min_far >= 15.0);
  CHECK(min_far < 16.5);  // the upstream vertex is at H^2 = 16 chords
}

TEST_CASE("wing grid: coarse level topology, closed tip, symmetry plane, quality", "[unit]") {
  const auto spec = mesh::wing_grid_spec(mesh::WingLevel::Coarse);
  const auto mb = mesh::make_wing_grid(spec);
  REQUIRE_NOTHROW(mesh::validate_topology(mb, "coarse"));
  const auto q = mesh::grid_quality(mb);
  INFO(q.report(mb));
  CHECK(mb.blocks.size() >= 8);
  // 77,064: the fewest cells found with every ratio < 1.2 (wing_grid.hpp).
  CHECK(q.cells == 78 * 52 * (6 + 13));
  CHECK(q.min_volume > 0.0);
  CHECK(q.max_first_cell < 1.01 * spec.first_cell * spec.chord);
  // Families and kinds present, wall only up to the tip, symmetry at y = 0.
  double wall_ymax = 0.0, sym_y = 0.0;
  int families = 0;
  for (const auto& b : mb.blocks)
    for (const auto& p : b.patches) {
      families |=
          (p.family == "wing") | (p.family == "farfield") << 1 | (p.family == "symmetry") << 2;
      for (int k = p.range.lo[2]; k <= p.range.hi[2]; ++k)
        for (int j = p.range.lo[1]; j <= p.range.hi[1]; ++j)
          for (int i = p.range.lo[0]; i <= p.range.hi[0]; ++i) {
            const double y = b.node(i, j, k)[1];
            if (p.kind == mesh::BcKind::Wall) wall_ymax = std::max(wall_ymax, y);
            if (p.kind == mesh::BcKind::Symmetry) sym_y = std::max(sym_y, std::abs(y));
          }
    }
  CHECK(families == 7);
  CHECK(wall_ymax == Approx(spec.semi_span).epsilon(1e-14));
  CHECK(sym_y == 0.0);
  // Closed tip: every interface node coincides with its donor node (wake and outboard cuts).
  double worst = 0.0;
  for (const auto& b : mb.blocks)
    for (const auto& itf : b.interfaces) {
      const auto map = itf.index_map();
      const auto& d = mb.blocks[itf.donor];
      for (int k = itf.range.lo[2]; k <= itf.range.hi[2]; ++k)
        for (int j = itf.range.lo[1]; j <= itf.range.hi[1]; ++j)
          for (int i = itf.range.lo[0]; i <= itf.range.hi[0]; ++i) {
            const auto n = map.map_node({i, j, k});
            for (int r = 0; r < 3; ++r)
              worst = std::max(worst, std::abs(b.node(i, j, k)[r] - d.node(n[0], n[1], n[2])[r]));
          }
    }
  CHECK(worst < 1e-15);
}

namespace {
// Min over the wall faces inboard of the rounded tip (every node at y <= y_max) of the cosine
// between the face normal and the line from the face centre to the opposite face centre of
// the wall cell, as grid_quality measures it.
double wall_orthogonality_inboard(const mesh::MultiBlock& mb, double y_max) {
  using V = std::array<double, 3>;
  auto diff = [](const double* a, const double* b) {
    return V{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  };
  double worst = 1.0;
  for (const auto& b : mb.blocks)
    for (const auto& p : b.patches) {
      if (p.kind != mesh::BcKind::Wall) continue;
      REQUIRE(p.face == mesh::Face::JMin);  // the generator's wall is the j = 0 face
      for (int k = p.range.lo[2]; k < p.range.hi[2]; ++k)
        for (int i = p.range.lo[0]; i < p.range.hi[0]; ++i) {
          V c0{}, c1{};
          bool inboard = true;
          for (int a = 0; a < 2; ++a)
            for (int e = 0; e < 2; ++e) {
              const double *w = b.node(i + a, 0, k + e), *o = b.node(i + a, 1, k + e);
              inboard = inboard && w[1] <= y_max;
              for (int r = 0; r < 3; ++r) c0[r] += 0.25 * w[r], c1[r] += 0.25 * o[r];
            }
          if (!inboard) continue;
          const V d1 = diff(b.node(i + 1, 0, k + 1), b.node(i, 0, k));
          const V d2 = diff(b.node(i, 0, k + 1), b.node(i + 1, 0, k));
          const V n{d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                    d1[0] * d2[1] - d1[1] * d2[0]};
          const V l{c1[0] - c0[0], c1[1] - c0[1], c1[2] - c0[2]};
          const double dot = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
          worst = std::min(
              worst, std::abs(dot) / (std::hypot(n[0], n[1], n[2]) * std::hypot(l[0], l[1], l[2])));
        }
    }
  return worst;
}
}  // namespace

TEST_CASE("wing grid: medium level cell count and positive volumes", "[unit]") {
  const auto spec = mesh::wing_grid_spec(mesh::WingLevel::Medium);
  const auto mb = mesh::make_wing_grid(spec);
  const auto q = mesh::grid_quality(mb);
  INFO(q.report(mb));
  CHECK(q.cells == 104 * 52 * (10 + 18));  // 151,424
  CHECK(q.min_volume > 0.0);
  // Inboard of the rounded tip the lines leave the wall along its normal (conformal map, tilt
  // at the wall): cos > 0.9. At the tip's leading edge the lines of the stations at and beyond
  // the tip lean upstream from the start (wing_grid.hpp), and the last wing cells there reach
  // cos 0.61 (was 0.96 with the fold; 0.65 with the 0.48 c cap and 17 cells per side).
  const double y_cap = spec.semi_span - spec.tip_length * spec.chord;
  CHECK(wall_orthogonality_inboard(mb, y_cap + 1e-12) > 0.9);
  CHECK(q.min_wall_orthogonality > 0.6);
}

// Wall spacing at the leading edge of the root station / c: the last wall node of the upper
// wing block (i runs from the trailing edge over the upper side to the leading edge).
double leading_edge_spacing(const mesh::MultiBlock& mb, const mesh::WingGridSpec& spec) {
  const auto b = std::find_if(mb.blocks.begin(), mb.blocks.end(), [](const mesh::Block& blk) {
    return blk.name.rfind("wing_upper_span1", 0) == 0;
  });
  REQUIRE(b != mb.blocks.end());
  const int ni = b->cells[0];
  const double *a = b->node(ni, 0, 0), *c = b->node(ni - 1, 0, 0);
  CHECK(a[0] == Approx(0.0).margin(1e-12));  // the leading edge
  return std::hypot(a[0] - c[0], a[2] - c[2]) / spec.chord;
}

// Every stretching ratio (neighbouring face-to-face lengths, within blocks and across
// every interface, as grid_quality measures it) below 1.2 in i, j and k.
void check_stretching_below_1_2(const mesh::GridQuality& q) {
  for (int d = 0; d < 3; ++d) {
    INFO("direction "
         << "ijk"[d]);
    CHECK(q.max_stretching[d] < 1.2);
  }
}

TEST_CASE("wing grid: medium level stretching below 1.2 everywhere", "[verification]") {
  // Smooth stretching: the ratio of neighbouring face-to-face lengths below 1.2 along i,
  // j and k, within the blocks and across every interface (block cuts, wake cut, the cut
  // beyond the tip with its leading-edge fold), as grid_quality measures it.
  const auto spec = mesh::wing_grid_spec(mesh::WingLevel::Medium);
  const auto mb = mesh::make_wing_grid(spec);
  const auto q = mesh::grid_quality(mb);
  INFO(q.report(mb));
  check_stretching_below_1_2(q);  // 1.195 / 1.194 / 1.198 measured
  // The leading edge decides the thrust of the default case (heathcote-flexible README: 0.016 c
  // gave C_T 0.393 at t/T = 0.3 against 0.519 with 0.010 c): 0.0099 c measured.
  CHECK(leading_edge_spacing(mb, spec) < 0.0105);
}

TEST_CASE("wing grid: coarse level stretching below 1.2 and first cell", "[verification]") {
  const auto spec = mesh::wing_grid_spec(mesh::WingLevel::Coarse);
  const auto mb = mesh::make_wing_grid(spec);
  const auto q = mesh::grid_quality(mb);
  INFO(q.report(mb));
  // 1.197 / 1.194 / 1.182 measured. The i maximum is the closing of the tip cap (the last wing
  // cells at the leading edge); it needs the cap to span >= 3-4 spanwise cells (1.2 c cap,
  // 0.35 c tip spacing; with the former 0.24 c cap in one 0.9 c cell: 1.265). fold_blend 0.5
  // keeps the fold rows beyond the tip at 1.193 (0.75: 1.212).
  check_stretching_below_1_2(q);
  CHECK(leading_edge_spacing(mb, spec) < 0.018);  // 0.0170 c measured (20 cells per side)
  // First cell <= 5e-4 c on every wall face (V / A; wall-normal target 4.8e-4 c).
  CHECK(q.max_first_cell <= 5e-4 * spec.chord);
}

TEST_CASE("wing grid: paper level, 390k cells, stretching below 1.2",
          "[verification]") {
  const auto spec = mesh::wing_grid_spec(mesh::WingLevel::Paper);
  const auto mb = mesh::make_wing_grid(spec);  // generation time: bench_mesh_levels
  const auto q = mesh::grid_quality(mb);
  INFO(q.report(mb));
  CHECK(q.cells == 162 * 56 * 43);  // Cho et al. (2016), sec. 5: 389,400 cells
  CHECK(mb.blocks.size() >= 8);
  CHECK(q.min_volume > 0.0);
  check_stretching_below_1_2(q);  // 1.192 / 1.178 / 1.172 measured
  CHECK(q.max_first_cell <= 5e-4 * spec.chord);
}

TEST_CASE("wing grid: partitions on 2 to 16 ranks within 10 % imbalance", "[unit]") {
  const auto mb = mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Medium));
  for (int ranks : {2, 3, 4, 6, 8, 12, 16}) {
    mesh::PartitionOptions opt;
    opt.ranks = ranks;
    const auto part = mesh::partition(mb, opt, 0);
    INFO(part.summary());
    CHECK(part.imbalance <= 0.10 + 1e-12);
    REQUIRE_NOTHROW(mesh::validate_topology(part.pieces, "pieces"));
  }
}

TEST_CASE("wing grid: a bad spec names the value it rejects", "[unit]") {
  auto spec = mesh::wing_grid_spec(mesh::WingLevel::Coarse);
  spec.fold_blend = 0.0;
  CHECK_THROWS_WITH(mesh::make_wing_grid(spec), Catch::Matchers::Contains("fold_blend"));
  spec = mesh::wing_grid_spec(mesh::WingLevel::Coarse);
  spec.tip_spacing = 1.0;  // 6 cells of >= 1 c do not fit the 3 c span
  CHECK_THROWS_WITH(mesh::make_wing_grid(spec), Catch::Matchers::Contains("tip_spacing"));
}

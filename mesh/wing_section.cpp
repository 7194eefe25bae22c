#include "mesh/wing_section.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "mesh/error.hpp"
#include "mesh/naca.hpp"
#include "mesh/wing_spacing.hpp"

namespace flapwing::mesh {

namespace {

using cplx = std::complex<double>;

// The root of w with Im >= 0 (its cut along the positive real axis, i.e. the wake); points
// of the upper surface have Im w >= 0 (round-off below 0 is clipped: the closed trailing edge).
cplx upper_sqrt(cplx w) {
  const cplx r = std::sqrt(cplx(w.real(), std::max(0.0, w.imag())));
  return r.imag() < 0.0 ? -r : r;
}

struct Wall {  // the upper half of j = 0 in the zeta plane, from the LE to the outflow
  std::vector<cplx> zeta;
  std::vector<double> xi_far;  // Re zeta of the line at the far field (smooth in zeta)
  std::vector<double> tilt;    // horizontal shift per unit height of the normal (0 on the wake)
  std::vector<double> x_phys;  // physical x of the wall node
  double scale = 1.0;          // the station's thickness factor
};

// Upper surface point at surface parameter s (x = s^2, smooth in s at the leading edge).
cplx surface(const SectionSpec& sp, double s) {
  const double x = s * s;
  return {x, sp.scale * naca00_half_thickness(x, sp.thickness)};
}

// The first ms spacings of the increasing sequence `p` (p[0] = 0) replaced by one geometric
// progression from p[0] that reaches p[ms] and continues into the spacing p[ms + 1] - p[ms].
std::vector<double> smooth_start(const std::vector<double>& p, int ms) {
  std::vector<double> out = p;
  if (ms < 2) return out;
  const double next = p[ms + 1] - p[ms], target = p[ms] / next;
  // Spacings d q^k, k < ms, summing to p[ms], with d q^ms = next: (1 - q^-ms) / (q - 1) = target.
  auto f = [&](double q) {
    return std::abs(q - 1.0) < 1e-12 ? double(ms) : (1.0 - std::pow(q, -ms)) / (q - 1.0);
  };
  double lo = 0.25, hi = 4.0;  // f decreases in q
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > target ? lo : hi) = mid;
  }
  const double q = 0.5 * (lo + hi);
  double d = next * std::pow(q, -ms), x = 0.0;
  for (int k = 0; k + 1 < ms; ++k, d *= q) out[k + 1] = (x += d);
  return out;
}

// The number of leading-edge spacings smooth_start replaces on every station: the fewest for
// which the chord line beyond the tip (x = xi^2, the worst case) gets a ratio within 1.15.
int smooth_count(const std::vector<double>& u) {
  std::vector<double> x;
  for (double v : u) x.push_back(v * v);
  const int n = int(u.size()) - 1;
  for (int ms = 2; ms + 1 < n; ++ms) {
    const auto y = smooth_start(x, ms);
    double r = 1.0;
    for (int m = 1; m <= ms + 1; ++m) {
      const double a = y[m] - y[m - 1], b = y[m + 1] - y[m];
      r = std::max({r, a / b, b / a});
    }
    if (r < 1.15) return ms;
  }
  return n / 2;
}

// Surface parameters s of the section's wall nodes. The lines of the C-grid are those of the
// conformal map with Re zeta = xi_far[m] (smooth in zeta: right away from the wall, where
// |dz/dzeta| = 2 |zeta| varies slowly); at the wall the physical spacing is 2 |zeta| times the
// zeta spacing, which near the leading edge changes fast on the full section (|zeta| from
// sqrt(x0) up) and folds on the chord line at and beyond the tip (x0 = 0, x = (Re zeta)^2:
// spacings 1, 3, 5, ... from the branch point). So the wall nodes take the conformal ones'
// arc lengths from the leading edge, with the first few replaced by a geometric progression
// (smooth_start); the lines move from the wall node to xi_far[m] away from the wall.
std::vector<double> wall_parameters(const SectionSpec& sp, double x0, const std::vector<double>& u,
                                    const std::vector<double>& xi_far) {
  const int q_max = 4000;  // arc-length table, uniform in s (dense in x at the leading edge)
  std::vector<double> arc(q_max + 1, 0.0);
  for (int q = 1; q <= q_max; ++q)
    arc[q] =
        arc[q - 1] + std::abs(surface(sp, double(q) / q_max) - surface(sp, double(q - 1) / q_max));
  auto arc_at = [&](double s) {
    const int q = std::clamp(int(s * q_max), 0, q_max - 1);
    return arc[q] + (s * q_max - q) * (arc[q + 1] - arc[q]);
  };
  std::vector<double> a(sp.n_section + 1, 0.0);
  for (int m = 1; m <= sp.n_section; ++m) {
    double lo = 0.0, hi = 1.0;  // Re sqrt(surface(s) - x0) increases with s
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      (upper_sqrt(surface(sp, mid) - x0).real() < xi_far[m] ? lo : hi) = mid;
    }
    a[m] = arc_at(m == sp.n_section ? 1.0 : 0.5 * (lo + hi));
  }
  if (sp.smooth_leading_edge) a = smooth_start(a, smooth_count(u));
  std::vector<double> s(sp.n_section + 1, 0.0);
  for (int m = 1; m < sp.n_section; ++m) {
    const auto q = std::lower_bound(arc.begin(), arc.end(), a[m]) - arc.begin();
    const int q0 = std::clamp(int(q) - 1, 0, q_max - 1);
    const double f = (a[m] - arc[q0]) / (arc[q0 + 1] - arc[q0]);
    s[m] = (q0 + std::clamp(f, 0.0, 1.0)) / q_max;
  }
  s.back() = 1.0;
  return s;
}

Wall upper_wall(const SectionSpec& sp, double x0) {
  Wall w;
  w.scale = sp.scale;
  const double xi_te = std::sqrt(1.0 - x0);
  const double x1 = sp.x0 > 0.0 ? x0 : 0.5 * naca00_le_radius(sp.thickness);
  const double xi1 = std::sqrt(1.0 - x1);
  // The zeta spacing at the leading edge is capped at 1.45 / n_section (binds only on the
  // coarse level: a larger one makes the far rows' spacing shrink faster than 1.2 from there).
  const double cap = 1.45 / sp.n_section;
  const auto u = two_sided_points(1.0, std::min(cap, sp.le_spacing / (2.0 * std::sqrt(x1) * xi1)),
                                  sp.te_spacing / (2.0 * xi1 * xi1), sp.n_section);
  for (double v : u) w.xi_far.push_back(xi_te * v);
  const auto s = wall_parameters(sp, x0, u, w.xi_far);
  for (int m = 0; m <= sp.n_section; ++m) {
    const cplx z = surface(sp, s[m]);
    w.zeta.push_back(upper_sqrt(z - x0));
    w.x_phys.push_back(z.real());
  }
  w.zeta.front() = {0.0, std::sqrt(x0)};
  w.zeta.back() = {xi_te, 0.0};
  // Wake: geometric in x from the trailing-edge spacing out to x0 + H^2 (Re zeta = H).
  const double ds_te = std::abs(surface(sp, 1.0) - surface(sp, s[sp.n_section - 1]));
  const double x_out = x0 + sp.height * sp.height;
  const auto xw = geometric_points(x_out - 1.0, ds_te, sp.n_wake);
  for (int q = 1; q <= sp.n_wake; ++q) {
    const double x = 1.0 + xw[q];
    w.zeta.push_back({q == sp.n_wake ? sp.height : std::sqrt(x - x0), 0.0});
    w.xi_far.push_back(w.zeta.back().real());
    w.x_phys.push_back(x);
  }
  // Tilt of the wall normal, tapered to zero over the aft 40 % of the section so that the
  // lines do not cross at the trailing-edge kink; capped at 45 degrees.
  const int n = int(w.zeta.size());
  w.tilt.assign(n, 0.0);
  for (int m = 1; m < sp.n_section; ++m) {
    const cplx t = w.zeta[m + 1] - w.zeta[m - 1];
    const double v = double(m) / sp.n_section;
    const double taper = v < 0.6 ? 1.0 : std::pow(std::cos(0.5 * M_PI * (v - 0.6) / 0.4), 2);
    w.tilt[m] = std::clamp(-t.imag() / t.real(), -1.0, 1.0) * taper;
  }
  return w;
}

// A grid line from wall node m to the far field, zeta(t) = (X(t), Im zeta_wall + t), t the
// height above the wall node in zeta: it leaves the wall along the normal (slope `tilt`,
// fading over `decay`) and turns from the wall node's Re zeta to the smooth far-field one as
// exp(-t / blend) (1 + normal t / blend): normal = 1 leaves the wall along its normal, 0
// leans upstream from the start (see wing_grid.hpp, the leading-edge fold). Sampled densely
// with its physical arc length (chords of z = zeta^2 + x0), so that nodes at given distances
// from the wall can be placed on it.
SectionLine grid_line(const Wall& w, int m, double height, double decay, double blend) {
  SectionLine l;
  l.xi_wall = w.zeta[m].real(), l.xi_far = w.xi_far[m], l.eta_wall = w.zeta[m].imag();
  l.tilt = w.tilt[m], l.decay = decay, l.blend = blend;
  l.normal = std::sqrt(w.scale);  // the wing (1) to the chord line at and beyond the tip (0)
  const double top = height - l.eta_wall;
  const int q_max = 1200;
  const double a = 14.0;  // samples geometric in t: the first at 1e-8 top, ratio 1.012
  l.t.resize(q_max + 1);
  l.arc.assign(q_max + 1, 0.0);
  for (int q = 0; q <= q_max; ++q) l.t[q] = top * std::expm1(a * q / q_max) / std::expm1(a);
  cplx prev = l.at(0.0);
  for (int q = 1; q <= q_max; ++q) {
    const cplx p = l.at(l.t[q]);
    l.arc[q] = l.arc[q - 1] + std::abs(p * p - prev * prev);  // x0 cancels
    prev = p;
  }
  return l;
}

}  // namespace

cplx SectionLine::at(double tt) const {
  const double g = std::exp(-tt / blend) * (1.0 + normal * tt / blend);
  return {xi_far + (xi_wall - xi_far) * g + tilt * tt * std::exp(-tt / decay), eta_wall + tt};
}

cplx SectionLine::at_arc(double s) const {
  const auto n = std::ptrdiff_t(arc.size());
  const auto q = std::clamp<std::ptrdiff_t>(
      std::lower_bound(arc.begin(), arc.end(), s) - arc.begin(), 1, n - 1);
  const double f = (s - arc[q - 1]) / (arc[q] - arc[q - 1]);
  return at(t[q - 1] + f * (t[q] - t[q - 1]));
}

std::array<double, 2> SectionLines::point(int m, double s) const {
  const SectionLine& l = lines[std::size_t(m)];
  if (s <= 0.0 && m > n_section) return {x_wall[std::size_t(m)], 0.0};
  const cplx zeta = s <= 0.0 ? l.at(0.0) : (s >= l.arc.back() ? l.at(l.t.back()) : l.at_arc(s));
  const cplx z = zeta * zeta + x0;
  return {z.real(), z.imag()};
}

SectionLines make_section_lines(const SectionSpec& sp) {
  if (sp.n_section < 2 || sp.n_wake < 2 || sp.n_normal < 2)
    throw InputError("wing grid: each of n_section, n_wake, n_normal must be at least 2");
  SectionLines out;
  out.x0 = sp.x0 > 0.0 ? sp.x0 : 0.5 * naca00_le_radius(sp.thickness) * sp.scale * sp.scale;
  out.n_section = sp.n_section;
  out.n_wake = sp.n_wake;
  const Wall w = upper_wall(sp, out.x0);
  const int half = sp.n_section + sp.n_wake;
  const double decay = 0.1;  // height (in zeta) over which the lines turn from normal to vertical
  const double blend = sp.fold_blend * (w.xi_far[1] - w.xi_far[0]);
  for (int m = 0; m <= half; ++m) out.lines.push_back(grid_line(w, m, sp.height, decay, blend));
  out.x_wall = w.x_phys;
  // Wake-cut first cell: first_cell (L / L_te)^p along the wake, L the length of the grid line
  // from the cut to the far field, so that it reaches wake_growth first_cell at the outflow.
  // With the first cell proportional to a power of L, which varies slowly from line to line,
  // neighbouring lines keep nearly the same distribution: no skew far from the cut (a first
  // cell growing faster than the lines' lengths tilts the outer rows of cells).
  const double l_te = out.length(sp.n_section), l_out = out.length(half);
  const double p = std::log(sp.wake_growth) / std::log(l_out / l_te);
  for (int m = 0; m <= half; ++m)
    out.first.push_back(sp.first_cell *
                        (m > sp.n_section ? std::pow(out.length(m) / l_te, p) : 1.0));
  return out;
}

SectionGrid make_section_grid(const SectionSpec& sp) {
  const SectionLines sl = make_section_lines(sp);
  const int half = sp.n_section + sp.n_wake;
  SectionGrid g;
  g.ni = 2 * half;
  g.nj = sp.n_normal;
  g.xz.resize(std::size_t(g.ni + 1) * (g.nj + 1));
  for (int m = 0; m <= half; ++m) {
    const SectionLine& l = sl.lines[std::size_t(m)];
    const auto s = geometric_points(l.arc.back(), sl.first[std::size_t(m)], sp.n_normal);
    for (int j = 0; j <= sp.n_normal; ++j) {
      const cplx zeta = j == 0 ? l.at(0.0) : (j == sp.n_normal ? l.at(l.t.back()) : l.at_arc(s[j]));
      const cplx z =
          (j == 0 && m > sp.n_section) ? cplx(sl.x_wall[std::size_t(m)], 0.0) : zeta * zeta + sl.x0;
      // The lower side (z < 0) at i = half + m, the upper side its mirror image at half - m:
      // i runs from the upper outflow round the section to the lower outflow, so that
      // (i, j, k) is right-handed with k along +y.
      g.xz[std::size_t(j) * (g.ni + 1) + half + m] = {z.real(), -z.imag()};
      g.xz[std::size_t(j) * (g.ni + 1) + half - m] = {z.real(), z.imag()};
    }
  }
  return g;
}

}  // namespace flapwing::mesh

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

// The root of w with Im >= 0 (branch cut along the positive real axis, i.e. the wake); points
// of the upper surface have Im w >= 0 (round-off below 0 is clipped: the closed trailing edge).
cplx upper_sqrt(cplx w) {
  const cplx r = std::sqrt(cplx(w.real(), std::max(0.0, w.imag())));
  return r.imag() < 0.0 ? -r : r;
}

// Physical arc length along the vertical zeta line Re zeta = xi, as a function of eta:
// ds = |dz/dzeta| deta = 2 |zeta| deta, so F(eta) = eta |zeta| + xi^2 asinh(eta / |xi|).
double arc(double xi, double eta) {
  const double m = std::hypot(xi, eta);
  const double ax = std::abs(xi);
  return eta * m + (ax > 0.0 ? xi * xi * std::asinh(eta / ax) : 0.0);
}

// eta with arc(xi, eta) = target, eta in [lo, hi] (arc is increasing in eta).
double arc_inverse(double xi, double target, double lo, double hi) {
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (arc(xi, mid) < target ? lo : hi) = mid;
    if (hi - lo < 1e-15 * (1.0 + hi)) break;
  }
  return 0.5 * (lo + hi);
}

struct Wall {  // the upper half of j = 0 in the zeta plane, from the LE to the outflow
  std::vector<cplx> zeta;
  std::vector<double> tilt;    // horizontal shift per unit height of the normal (0 on the wake)
  std::vector<double> first;   // first physical cell height
  std::vector<double> x_phys;  // physical x of the wall node
};

// Upper surface point at surface parameter s (x = s^2, smooth in s at the leading edge).
cplx surface(const SectionSpec& sp, double s) {
  const double x = s * s;
  return {x, sp.scale * naca00_half_thickness(x, sp.thickness)};
}

Wall upper_wall(const SectionSpec& sp, double x0) {
  Wall w;
  const double xi_te = std::sqrt(1.0 - x0);
  // Section: Re zeta from 0 to xi_te by the two-sided distribution whose end spacings give the
  // asked physical ones on the full section, where |dz/dzeta| = 2 |zeta| is 2 sqrt(x0) at the
  // leading edge and 2 xi_te at the trailing edge; thinner stations (the tip) share it.
  const double x1 = 0.5 * naca00_le_radius(sp.thickness), xi1 = std::sqrt(1.0 - x1);
  const auto u = two_sided_points(1.0, sp.le_spacing / (2.0 * std::sqrt(x1) * xi1),
                                  sp.te_spacing / (2.0 * xi1 * xi1), sp.n_section);
  for (int m = 0; m <= sp.n_section; ++m) {
    const double xi = xi_te * u[m];
    double lo = 0.0, hi = 1.0;  // Re sqrt(surface(s) - x0) increases with s
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      (upper_sqrt(surface(sp, mid) - x0).real() < xi ? lo : hi) = mid;
    }
    const double s = (m == 0) ? 0.0 : (m == sp.n_section ? 1.0 : 0.5 * (lo + hi));
    const cplx z = surface(sp, s);
    w.zeta.push_back(upper_sqrt(z - x0));
    w.x_phys.push_back(z.real());
    w.first.push_back(sp.first_cell);
  }
  // Wake: geometric in x from the trailing-edge spacing out to x0 + H^2 (Re zeta = H).
  const cplx z_te = surface(sp, 1.0);
  const cplx z_prev = w.zeta[sp.n_section - 1] * w.zeta[sp.n_section - 1] + x0;
  const double ds_te = std::abs(z_te - z_prev);
  const double x_out = x0 + sp.height * sp.height;
  const auto xw = geometric_points(x_out - 1.0, ds_te, sp.n_wake);
  for (int q = 1; q <= sp.n_wake; ++q) {
    const double x = 1.0 + xw[q];
    w.zeta.push_back({q == sp.n_wake ? sp.height : std::sqrt(x - x0), 0.0});
    w.x_phys.push_back(x);
    w.first.push_back(sp.first_cell);  // set from the line lengths in make_section_grid
  }
  // Tilt of the wall normal, tapered to zero over the aft 40 % of the section so that the
  // lines do not cross at the trailing-edge kink; capped at 45 degrees.
  const int n = int(w.zeta.size());
  w.tilt.assign(n, 0.0);
  for (int m = 1; m < sp.n_section; ++m) {
    const cplx t = w.zeta[m + 1] - w.zeta[m - 1];
    const double u = double(m) / sp.n_section;
    const double taper = u < 0.6 ? 1.0 : std::pow(std::cos(0.5 * M_PI * (u - 0.6) / 0.4), 2);
    w.tilt[m] = std::clamp(-t.imag() / t.real(), -1.0, 1.0) * taper;
  }
  return w;
}

}  // namespace

SectionGrid make_section_grid(const SectionSpec& sp) {
  if (sp.n_section < 2 || sp.n_wake < 2 || sp.n_normal < 2)
    throw InputError("wing grid: each of n_section, n_wake, n_normal must be at least 2");
  const double x0 = 0.5 * naca00_le_radius(sp.thickness) * sp.scale * sp.scale;
  const Wall w = upper_wall(sp, x0);
  const int half = sp.n_section + sp.n_wake;
  SectionGrid g;
  g.ni = 2 * half;
  g.nj = sp.n_normal;
  g.xz.resize(std::size_t(g.ni + 1) * (g.nj + 1));
  const double H = sp.height;
  // Wake-cut first cell: first_cell (L / L_te)^p along the wake, L the length of the grid line
  // from the cut to the far field, so that it reaches wake_growth first_cell at the outflow.
  // With the first cell proportional to a power of L, which varies slowly from line to line,
  // neighbouring lines keep nearly the same distribution: no skew far from the cut (a first
  // cell growing faster than the lines' lengths tilts the outer rows of cells).
  auto line_length = [&](int m) {
    return arc(w.zeta[m].real(), H) - arc(w.zeta[m].real(), w.zeta[m].imag());
  };
  const double l_te = line_length(sp.n_section), l_out = line_length(half);
  const double p = std::log(sp.wake_growth) / std::log(l_out / l_te);
  const double decay = 0.1;  // height (in zeta) over which the lines turn from normal to vertical
  for (int m = 0; m <= half; ++m) {
    const double xi = w.zeta[m].real(), eta_w = w.zeta[m].imag();
    const double f0 = arc(xi, eta_w);
    // First cell as asked, but never above half the uniform spacing (large first cells far
    // down the wake would otherwise make the spacing shrink outwards).
    const double length = arc(xi, H) - f0;
    const double first = m > sp.n_section ? w.first[m] * std::pow(length / l_te, p) : w.first[m];
    const auto s = geometric_points(length, first, sp.n_normal);
    for (int j = 0; j <= sp.n_normal; ++j) {
      double d = (j == sp.n_normal) ? H - eta_w : arc_inverse(xi, f0 + s[j], eta_w, H) - eta_w;
      const double tf = w.tilt[m] * std::exp(-d / decay);
      d /= std::sqrt(1.0 + tf * tf);  // keep the wall-normal distance along the tilted line
      const cplx zeta(xi + tf * d, eta_w + d);
      const cplx z = (j == 0 && m > sp.n_section) ? cplx(w.x_phys[m], 0.0) : zeta * zeta + x0;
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

// Discrete GCL in pure geometry: face swept volumes and the BDF2 face grid flux
// against the cell volumes of mesh/metrics, and the rigid motion's exact velocities.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "mesh/deform_gcl.hpp"
#include "mesh/metrics.hpp"
#include "mesh/motion.hpp"
#include "mesh/quality.hpp"
#include "mesh/wing_grid.hpp"

using namespace flapwing;

namespace {

// A curvilinear block: a sheared, bent annulus sector.
mesh::Block curvilinear_block(mesh::Ijk cells) {
  mesh::Block b;
  b.id = 0;
  b.name = "curved";
  b.cells = cells;
  b.xyz.resize(3 * b.num_nodes());
  for (int k = 0; k <= cells[2]; ++k)
    for (int j = 0; j <= cells[1]; ++j)
      for (int i = 0; i <= cells[0]; ++i) {
        const double u = double(i) / cells[0], v = double(j) / cells[1], w = double(k) / cells[2];
        const double r = 1.0 + 0.8 * u + 0.1 * std::sin(3 * v), t = 1.2 * v + 0.2 * u * u;
        double* p = b.node(i, j, k);
        p[0] = r * std::cos(t) + 0.1 * w;
        p[1] = r * std::sin(t) + 0.05 * std::sin(4 * w + u);
        p[2] = 0.7 * w + 0.1 * u * v;
      }
  return b;
}

// Smooth random motion x(t) = x0 + sum_m a_m sin(k_m . x0 + w_m t + c_m).
struct RandomMotion {
  struct Mode {
    double a[3], k[3], w, c;
  };
  std::vector<Mode> modes;
  explicit RandomMotion(unsigned seed, double amp) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int m = 0; m < 4; ++m) {
      Mode md;
      for (int c = 0; c < 3; ++c) md.a[c] = amp * u(g), md.k[c] = 3.0 * u(g);
      md.w = 5.0 * u(g);
      md.c = 3.0 * u(g);
      modes.push_back(md);
    }
  }
  std::vector<double> at(const std::vector<double>& x0, double t) const {
    std::vector<double> x = x0;
    for (std::size_t q = 0; q < x0.size(); q += 3)
      for (const Mode& m : modes) {
        const double ph = m.k[0] * x0[q] + m.k[1] * x0[q + 1] + m.k[2] * x0[q + 2] + m.w * t + m.c;
        for (int c = 0; c < 3; ++c) x[q + c] += m.a[c] * std::sin(ph);
      }
    return x;
  }
};

// Cell volumes by mesh/metrics (global coordinates) or by mesh::cell_volume (about the cell's
// first node).
bool g_local_volumes = false;
mesh::CellField volumes(const mesh::Block& shape, const std::vector<double>& x) {
  mesh::Block b = shape;
  b.xyz = x;
  mesh::CellField v = mesh::compute_metrics(b).volume;
  if (g_local_volumes)
    for (int k = 0; k < b.cells[2]; ++k)
      for (int j = 0; j < b.cells[1]; ++j)
        for (int i = 0; i < b.cells[0]; ++i) v(i, j, k, 0) = mesh::cell_volume(b, i, j, k);
  return v;
}

// max over cells of |sum of BDF2 face fluxes - (3V^{n+1} - 4V^n + V^{n-1}) / (2 dt)| / (V / dt)
double bdf2_gcl_error(const mesh::Block& b, const std::vector<double>& x0,
                      const std::vector<double>& x1, const std::vector<double>& x2, double dt,
                      double& max_rate) {
  const auto v0 = volumes(b, x0), v1 = volumes(b, x1), v2 = volumes(b, x2);
  const auto flux = mesh::bdf2_face_flux(mesh::swept_face_volumes(b, x1, x2),
                                         mesh::swept_face_volumes(b, x0, x1), dt);
  double err = 0.0;
  max_rate = 0.0;
  for (int k = 0; k < b.cells[2]; ++k)
    for (int j = 0; j < b.cells[1]; ++j)
      for (int i = 0; i < b.cells[0]; ++i) {
        const double rate = (3 * v2(i, j, k, 0) - 4 * v1(i, j, k, 0) + v0(i, j, k, 0)) / (2 * dt);
        const double sum = mesh::cell_face_sum(flux, i, j, k);
        err = std::max(err, std::abs(sum - rate) / (v2(i, j, k, 0) / dt));
        max_rate = std::max(max_rate, std::abs(rate) / (v2(i, j, k, 0) / dt));
      }
  return err;
}

}  // namespace

TEST_CASE("gcl: swept volume of a translated and of a rotated face", "[unit]") {
  // Reference: a face translated by u dt sweeps (u dt) . S exactly (a geometric swept volume,
  // not just any splitting of V^{n+1} - V^n over the faces).
  const mesh::Block b = curvilinear_block({3, 3, 3});
  std::vector<double> moved = b.xyz;
  const double u[3] = {0.3, -0.2, 0.5};
  for (std::size_t q = 0; q < moved.size(); q += 3)
    for (int c = 0; c < 3; ++c) moved[q + c] += u[c];
  const auto dv = mesh::swept_face_volumes(b, b.xyz, moved);
  const auto m = mesh::compute_metrics(b);
  for (int d = 0; d < 3; ++d)
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          const double* s = m.face(d, i, j, k);
          CHECK(dv(d, i, j, k) == Approx(u[0] * s[0] + u[1] * s[1] + u[2] * s[2]).epsilon(1e-13));
        }
}

TEST_CASE("gcl: BDF2 face fluxes sum to the BDF2 volume rate, random motion", "[verification]") {
  // Reference: the BDF2 discrete GCL (Geuzaine et al. 2003) holds exactly for these swept
  // volumes; 1e-13 of V/dt is round-off. A flux from midpoint face velocities times areas
  // misses it by O(dt^2), about 1e-5 here.
  const mesh::Block b = curvilinear_block({8, 7, 6});
  const RandomMotion motion(7, 0.05);
  const double dt = 0.01;
  for (int n = 1; n < 4; ++n) {
    double rate = 0.0;
    const double err = bdf2_gcl_error(b, motion.at(b.xyz, (n - 1) * dt), motion.at(b.xyz, n * dt),
                                      motion.at(b.xyz, (n + 1) * dt), dt, rate);
    INFO("step " << n << ": max |rate| dt / V = " << rate << ", GCL error / (V/dt) = " << err);
    CHECK(rate > 1e-4);  // the motion does change the volumes
    CHECK(err < 1e-13);
  }
  // Large steps (volumes change by tens of per cent per step): the error is also below 1e-13
  // of the volume rate itself.
  const double big = 0.4;
  double rate = 0.0;
  const double err = bdf2_gcl_error(b, motion.at(b.xyz, 0.0), motion.at(b.xyz, big),
                                    motion.at(b.xyz, 2 * big), big, rate);
  INFO("large steps: max |rate| dt / V = " << rate << ", GCL error / (V/dt) = " << err);
  CHECK(rate > 0.1);
  CHECK(err < 1e-13 * rate);
}

TEST_CASE("gcl: BDF2 on the coarse wing grid under plunge, pitch and deformation",
          "[verification]") {
  auto mb = mesh::make_wing_grid(mesh::wing_grid_spec(mesh::WingLevel::Coarse));
  mesh::RigidMotion rigid;
  rigid.plunge_amplitude = 0.0175;
  rigid.frequency = 1.738;
  rigid.pitch_amplitude = 4.0 * M_PI / 180.0;
  const double dt = 0.01;
  // Elastic part: a smooth bending that grows in time, applied in the body frame.
  auto at = [&](const mesh::Block& b, double t) {
    mesh::MultiBlock one;
    one.blocks = {b};
    for (std::size_t q = 0; q < b.xyz.size(); q += 3) {
      const double y = b.xyz[q + 1] / 0.3;
      one.blocks[0].xyz[q + 2] += 0.02 * t * y * y * std::exp(-b.xyz[q] * b.xyz[q]);
    }
    mesh::MultiBlock out;
    mesh::move_grid(one, rigid, t, out);
    return out.blocks[0].xyz;
  };
  double worst[2] = {0.0, 0.0};
  for (int local = 0; local < 2; ++local) {
    g_local_volumes = local == 1;
    for (const auto& b : mb.blocks) {
      double rate = 0.0;
      worst[local] = std::max(worst[local], bdf2_gcl_error(b, at(b, 0.1), at(b, 0.1 + dt),
                                                           at(b, 0.1 + 2 * dt), dt, rate));
    }
  }
  g_local_volumes = false;
  WARN("wing grid BDF2 GCL error / (V/dt): metrics volumes " << worst[0] << ", cell-local volumes "
                                                             << worst[1]);
  // Round-off of the divergence volume formula is eps |x| / h relative in global coordinates
  // (mesh/metrics; |x| / h up to 4e4 for this grid's wall cells) and eps times the aspect
  // ratio (up to 3.6e4 here) about the cell's own node. A non-GCL flux errs by ~1e-5.
  CHECK(worst[0] < 1e-11);
  CHECK(worst[1] < 2e-12);
}

TEST_CASE("motion: plunge and pitch positions and exact velocities", "[unit]") {
  mesh::RigidMotion m;
  m.plunge_amplitude = 0.0175;
  m.frequency = 1.738;
  m.pitch_amplitude = 0.1;
  m.pitch_phase = 0.3;
  const mesh::Vec3 x{0.1, 0.2, 0.01};  // trailing edge area, above the chord line
  // theta > 0 turns the nose up: the trailing edge (x > pivot) goes down.
  mesh::RigidMotion pitch_only = m;
  pitch_only.plunge_amplitude = 0.0;
  const double t_up = (0.5 * M_PI - m.pitch_phase) / (2 * M_PI * m.frequency);
  CHECK(pitch_only.position({0.1, 0.0, 0.0}, t_up)[2] < 0.0);
  CHECK(pitch_only.position({0.0, 0.0, 0.0}, t_up)[2] > 0.0);
  CHECK(m.position(x, 0.0)[1] == x[1]);  // spanwise axis: y is kept exactly
  for (double t : {0.0, 0.13, 0.4}) {
    const double h = 1e-6;
    const auto p1 = m.position(x, t + h), p0 = m.position(x, t - h), v = m.velocity(x, t);
    for (int c = 0; c < 3; ++c) CHECK(v[c] == Approx((p1[c] - p0[c]) / (2 * h)).margin(1e-8));
  }
  // Pivot stays on the plunge path.
  const auto p = m.position(m.pivot, 0.2);
  CHECK(p[0] == Approx(m.pivot[0]).margin(1e-16));
  CHECK(p[2] == Approx(m.plunge(0.2)).margin(1e-16));
}

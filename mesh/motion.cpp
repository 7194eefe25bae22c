#include "mesh/motion.hpp"

#include <cmath>

#include "mesh/error.hpp"

namespace flapwing::mesh {

namespace {
double omega(const RigidMotion& m) {
  return 2.0 * M_PI * m.frequency;
}

Vec3 unit(const Vec3& a) {
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  FLAPWING_ASSERT(n > 0.0);
  return {a[0] / n, a[1] / n, a[2] / n};
}

Vec3 apply(const std::array<double, 9>& r, const Vec3& v) {
  return {r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
          r[6] * v[0] + r[7] * v[1] + r[8] * v[2]};
}
}  // namespace

double RigidMotion::plunge(double t) const {
  return plunge_amplitude * std::cos(omega(*this) * t);
}
double RigidMotion::plunge_rate(double t) const {
  return -omega(*this) * plunge_amplitude * std::sin(omega(*this) * t);
}
double RigidMotion::pitch(double t) const {
  return pitch_amplitude * std::sin(omega(*this) * t + pitch_phase);
}
double RigidMotion::pitch_rate(double t) const {
  return omega(*this) * pitch_amplitude * std::cos(omega(*this) * t + pitch_phase);
}

std::array<double, 9> RigidMotion::rotation(double t) const {
  // Rodrigues: R = cos I + sin [a]x + (1 - cos) a a^T.
  const Vec3 a = unit(axis);
  const double th = pitch(t), c = std::cos(th), s = std::sin(th), k = 1.0 - c;
  return {c + k * a[0] * a[0],        k * a[0] * a[1] - s * a[2], k * a[0] * a[2] + s * a[1],
          k * a[1] * a[0] + s * a[2], c + k * a[1] * a[1],        k * a[1] * a[2] - s * a[0],
          k * a[2] * a[0] - s * a[1], k * a[2] * a[1] + s * a[0], c + k * a[2] * a[2]};
}

Vec3 RigidMotion::position(const Vec3& body, double t) const {
  const Vec3 r = apply(rotation(t), {body[0] - pivot[0], body[1] - pivot[1], body[2] - pivot[2]});
  return {pivot[0] + r[0], pivot[1] + r[1], pivot[2] + r[2] + plunge(t)};
}

Vec3 RigidMotion::velocity(const Vec3& body, double t) const {
  return velocity(body, {0.0, 0.0, 0.0}, t);
}

Vec3 RigidMotion::velocity(const Vec3& body, const Vec3& body_velocity, double t) const {
  const auto rot = rotation(t);
  const Vec3 r = apply(rot, {body[0] - pivot[0], body[1] - pivot[1], body[2] - pivot[2]});
  const Vec3 a = unit(axis), e = apply(rot, body_velocity);
  const double w = pitch_rate(t);
  return {w * (a[1] * r[2] - a[2] * r[1]) + e[0], w * (a[2] * r[0] - a[0] * r[2]) + e[1],
          w * (a[0] * r[1] - a[1] * r[0]) + e[2] + plunge_rate(t)};
}

RigidMotion quarter_chord_motion(double chord, double plunge_amplitude, double frequency,
                                 double pitch_amplitude, double pitch_phase) {
  RigidMotion m;
  m.plunge_amplitude = plunge_amplitude;
  m.frequency = frequency;
  m.pitch_amplitude = pitch_amplitude;
  m.pitch_phase = pitch_phase;
  m.pivot = {0.25 * chord, 0.0, 0.0};
  m.axis = {0.0, 1.0, 0.0};
  return m;
}

void move_grid(const MultiBlock& body, const RigidMotion& motion, double t, MultiBlock& out) {
  if (out.blocks.size() != body.blocks.size()) out = body;
  const auto rot = motion.rotation(t);
  const Vec3& p = motion.pivot;
  const double zm = motion.plunge(t);
  for (std::size_t n = 0; n < body.blocks.size(); ++n) {
    const Block& b = body.blocks[n];
    Block& o = out.blocks[n];
    o.xyz.resize(b.xyz.size());
    for (std::size_t q = 0; q < b.xyz.size(); q += 3) {
      const Vec3 r = apply(rot, {b.xyz[q] - p[0], b.xyz[q + 1] - p[1], b.xyz[q + 2] - p[2]});
      o.xyz[q] = p[0] + r[0];
      o.xyz[q + 1] = p[1] + r[1];
      o.xyz[q + 2] = p[2] + r[2] + zm;
    }
  }
}

}  // namespace flapwing::mesh

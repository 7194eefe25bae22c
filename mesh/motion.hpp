#pragma once
// Prescribed rigid motion of the whole grid: plunge z_m(t) = z0 cos(2 pi f t) along
// +z (Heathcote et al. 2008) and pitch theta_m(t) = theta0 sin(2 pi f t + phase) about an axis
// through `pivot` along `axis` (the paper, Cho et al. 2016, does not state the axis; the
// default is the quarter chord of the root section, x = c/4, z = 0, along the span +y).
// With axis +y a positive angle turns the nose up (x downstream, z up).
//
// A node at body-frame position X (the reference grid plus any elastic displacement, see
// RbfDeformer) is at  x(t) = p + R(theta(t)) (X - p) + z_m(t) e_z  with the exact velocity
// v = theta'(t) a x (R (X - p)) + z_m'(t) e_z + R dX/dt.
#include <array>

#include "mesh/block.hpp"

namespace flapwing::mesh {

using Vec3 = std::array<double, 3>;

struct RigidMotion {
  double plunge_amplitude = 0.0;  // z0, m
  double frequency = 0.0;         // f, Hz
  double pitch_amplitude = 0.0;   // theta0, rad
  double pitch_phase = 0.0;       // phase, rad
  Vec3 pivot{0.025, 0.0, 0.0};    // a point of the pitch axis, m (quarter chord of c = 0.1 m)
  Vec3 axis{0.0, 1.0, 0.0};       // pitch axis direction (normalised on use)

  double plunge(double t) const;       // z_m(t)
  double plunge_rate(double t) const;  // dz_m/dt
  double pitch(double t) const;        // theta(t)
  double pitch_rate(double t) const;   // dtheta/dt
  // Rotation matrix R(theta(t)) (Rodrigues), row-major.
  std::array<double, 9> rotation(double t) const;
  Vec3 position(const Vec3& body, double t) const;
  // Velocity of a node fixed in the body frame; add R(t) times the body-frame velocity of an
  // elastic deformation with body_velocity.
  Vec3 velocity(const Vec3& body, double t) const;
  Vec3 velocity(const Vec3& body, const Vec3& body_velocity, double t) const;
};

// Plunge and pitch about the quarter chord of a wing whose leading edge lies on the y axis
// (the grids of mesh/wing_grid.hpp): pivot (c/4, 0, 0), axis +y.
RigidMotion quarter_chord_motion(double chord, double plunge_amplitude, double frequency,
                                 double pitch_amplitude = 0.0, double pitch_phase = 0.0);

// Places the body-frame grid `body` at time t into `out` (same blocks; coordinates where
// `body` has them).
void move_grid(const MultiBlock& body, const RigidMotion& motion, double t, MultiBlock& out);

}  // namespace flapwing::mesh

#pragma once
// Fluid-structure transfer between the wall of the CFD grid and the beam along the span (Cho et
// al. 2016, section 2: "distributed loads are interpolated by a linear interpolation scheme and
// transferred to the CSD analysis in the form of nodal forces").
//
// Every wall point (node or face centre) belongs to a station of the beam: an element e (nodes
// e, e+1) and xi in [0, 1]. The stations are computed ONCE, from the reference geometry (the
// initial, body-frame positions of the wall points and of the beam nodes), and then kept for
// the whole run; they are never recomputed from deformed positions.
//  - Loads: a point force is split between the two nodes of its element with the linear weights
//    (1 - xi, xi), each share with the moment of its lever arm about that node's current
//    position, so the total force and the total moment about any point are those of the point
//    forces (to round-off).
//  - Displacements: a wall point moves rigidly with its section, whose position and rotation are
//    interpolated between the nodes (linearly for the position, geodesically for the rotation).
//    A rigid motion of the beam therefore moves the wall rigidly.
#include <Eigen/Dense>
#include <vector>

#include "beam/rotation.hpp"
#include "mesh/motion.hpp"

namespace flapwing::coupling {

// Where a point sits along the beam: element e (nodes e, e+1) and xi in [0, 1], from the
// projection of its reference (initial, body-frame) position onto the beam's reference polyline
// (the nearest segment; clamped at the ends: points beyond the root or tip belong to the end
// sections). Compute once from the reference geometry.
struct Station {
  int element = 0;
  double xi = 0.0;
};
std::vector<Station> stations_of(const std::vector<beam::Vec3>& beam_reference,
                                 const std::vector<beam::Vec3>& points_reference);

// Nodal loads (7 per node in the beam's layout: force(3), moment(3), bimoment(1)=0) from point
// forces F_p acting at current positions x_p: node e gets (1-xi) F_p and (1-xi) (x_p - x_e) x F_p,
// node e+1 gets xi F_p and xi (x_p - x_{e+1}) x F_p, with x_e the current node positions, so the
// total force and the total moment about any point are those of the point forces. Summation in
// the order of the points (deterministic).
Eigen::VectorXd nodal_loads(const std::vector<beam::Vec3>& beam_current,
                            const std::vector<Station>& stations,
                            const std::vector<beam::Vec3>& points_current,
                            const std::vector<beam::Vec3>& forces);

// Current position of a point rigidly attached to its section: x = x_b(xi) + R(xi) (X_p - X_b(xi)),
// X_b, x_b linear between the nodes, R(xi) = R_e exp(xi log(R_e^T R_{e+1})).
std::vector<beam::Vec3> follow_sections(const std::vector<beam::Vec3>& beam_reference,
                                        const std::vector<beam::Vec3>& beam_current,
                                        const std::vector<beam::Mat3>& beam_rotation,
                                        const std::vector<Station>& stations,
                                        const std::vector<beam::Vec3>& points_reference);
// The rotation of the section at station s: R_e exp(xi log(R_e^T R_{e+1})).
beam::Mat3 section_rotation(const std::vector<beam::Mat3>& beam_rotation, const Station& s);

// Elastic displacement in the body frame of the prescribed rigid motion (mesh/motion.hpp:
// x = p + R_m(t)(X - p) + z_m(t) e_z): the body-frame position Y with motion.position(Y, t) == x,
// minus the reference X: d = Y - X.
std::vector<beam::Vec3> body_frame_displacements(const mesh::RigidMotion& motion, double t,
                                                 const std::vector<beam::Vec3>& points_current,
                                                 const std::vector<beam::Vec3>& points_reference);

// The same conversion for beam nodes, for the interface vector of the coupling iterations:
// per node [ (Y_i - X_i) / length (3), log(R_m(t)^T R_i) (3) ] (dimensionless), and its inverse
// (x_i = motion.position(X_i + length d_i, t), R_i = R_m(t) exp(theta_i)).
constexpr int kInterfaceNodeDofs = 6;
Eigen::VectorXd beam_interface_vector(const mesh::RigidMotion& motion, double t, double length,
                                      const std::vector<beam::Vec3>& beam_reference,
                                      const std::vector<beam::Vec3>& beam_current,
                                      const std::vector<beam::Mat3>& beam_rotation);
void from_beam_interface_vector(const mesh::RigidMotion& motion, double t, double length,
                                const std::vector<beam::Vec3>& beam_reference,
                                const Eigen::VectorXd& v, std::vector<beam::Vec3>& beam_current,
                                std::vector<beam::Mat3>& beam_rotation);

// Conversions between the prescribed motion (std::array, row-major) and Eigen.
beam::Mat3 motion_rotation(const mesh::RigidMotion& motion, double t);
// Inverse of motion.position: the body-frame position Y of the current position x.
beam::Vec3 body_position(const mesh::RigidMotion& motion, double t, const beam::Vec3& x);

// Flat xyz layout (3 per point) <-> points, e.g. for the wall nodes of the grid.
Eigen::VectorXd flatten(const std::vector<beam::Vec3>& points);
std::vector<beam::Vec3> unflatten(const Eigen::VectorXd& flat);

}  // namespace flapwing::coupling

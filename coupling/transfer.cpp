#include "coupling/transfer.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "beam/structure.hpp"
#include "mesh/error.hpp"

namespace flapwing::coupling {

using beam::Mat3;
using beam::Vec3;

namespace {
Vec3 to_eigen(const mesh::Vec3& a) {
  return {a[0], a[1], a[2]};
}
mesh::Vec3 to_array(const Vec3& a) {
  return {a.x(), a.y(), a.z()};
}
void check_station(const Station& s, int beam_nodes) {
  FLAPWING_ASSERT(s.element >= 0 && s.element + 1 < beam_nodes);
  FLAPWING_ASSERT(s.xi >= 0.0 && s.xi <= 1.0);
}
// log(R_e^T R_{e+1}) of every element: the relative rotation interpolated along it.
std::vector<Vec3> relative_rotations(const std::vector<Mat3>& R) {
  std::vector<Vec3> w(R.size() > 1 ? R.size() - 1 : 0);
  for (std::size_t e = 0; e < w.size(); ++e) w[e] = beam::log_so3(R[e].transpose() * R[e + 1]);
  return w;
}
}  // namespace

std::vector<Station> stations_of(const std::vector<Vec3>& beam_reference,
                                 const std::vector<Vec3>& points_reference) {
  const int n = static_cast<int>(beam_reference.size());
  if (n < 2) throw InputError("transfer: the beam needs at least two nodes");
  for (int e = 0; e + 1 < n; ++e)
    if ((beam_reference[e + 1] - beam_reference[e]).squaredNorm() == 0.0)
      throw InputError("transfer: beam element " + std::to_string(e) + " has zero length");
  std::vector<Station> out(points_reference.size());
  for (std::size_t p = 0; p < points_reference.size(); ++p) {
    double best = std::numeric_limits<double>::infinity();
    for (int e = 0; e + 1 < n; ++e) {
      const Vec3 d = beam_reference[e + 1] - beam_reference[e];
      const Vec3 w = points_reference[p] - beam_reference[e];
      // A point at node e+1 has w == d bit for bit, hence xi == 1 exactly (and 0 at node e).
      const double xi = std::clamp(w.dot(d) / d.dot(d), 0.0, 1.0);
      const double dist2 = (w - xi * d).squaredNorm();
      if (dist2 < best) {  // the first nearest segment wins a tie
        best = dist2;
        out[p] = {e, xi};
      }
    }
  }
  return out;
}

Eigen::VectorXd nodal_loads(const std::vector<Vec3>& beam_current,
                            const std::vector<Station>& stations,
                            const std::vector<Vec3>& points_current,
                            const std::vector<Vec3>& forces) {
  const int n = static_cast<int>(beam_current.size());
  FLAPWING_ASSERT(stations.size() == points_current.size() && forces.size() == stations.size());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(beam::kNodeDofs * n);
  for (std::size_t p = 0; p < stations.size(); ++p) {
    const Station& s = stations[p];
    check_station(s, n);
    const Vec3& F = forces[p];
    const Vec3& x = points_current[p];
    const int a = s.element, b = s.element + 1;
    const double wa = 1.0 - s.xi, wb = s.xi;
    f.segment<3>(beam::kNodeDofs * a) += wa * F;
    f.segment<3>(beam::kNodeDofs * a + 3) += wa * (x - beam_current[a]).cross(F);
    f.segment<3>(beam::kNodeDofs * b) += wb * F;
    f.segment<3>(beam::kNodeDofs * b + 3) += wb * (x - beam_current[b]).cross(F);
  }
  return f;
}

Mat3 section_rotation(const std::vector<Mat3>& beam_rotation, const Station& s) {
  check_station(s, static_cast<int>(beam_rotation.size()));
  const Mat3& Ra = beam_rotation[s.element];
  return Ra * beam::exp_so3(s.xi * beam::log_so3(Ra.transpose() * beam_rotation[s.element + 1]));
}

std::vector<Vec3> follow_sections(const std::vector<Vec3>& beam_reference,
                                  const std::vector<Vec3>& beam_current,
                                  const std::vector<Mat3>& beam_rotation,
                                  const std::vector<Station>& stations,
                                  const std::vector<Vec3>& points_reference) {
  const int n = static_cast<int>(beam_reference.size());
  FLAPWING_ASSERT(beam_current.size() == beam_reference.size() &&
                  beam_rotation.size() == beam_reference.size());
  FLAPWING_ASSERT(stations.size() == points_reference.size());
  const std::vector<Vec3> rel = relative_rotations(beam_rotation);
  std::vector<Vec3> out(points_reference.size());
  for (std::size_t p = 0; p < stations.size(); ++p) {
    const Station& s = stations[p];
    check_station(s, n);
    const int a = s.element, b = s.element + 1;
    const double xi = s.xi;
    const Vec3 Xb = (1.0 - xi) * beam_reference[a] + xi * beam_reference[b];
    const Vec3 xb = (1.0 - xi) * beam_current[a] + xi * beam_current[b];
    const Mat3 R = beam_rotation[a] * beam::exp_so3(xi * rel[a]);
    out[p] = xb + R * (points_reference[p] - Xb);
  }
  return out;
}

Mat3 motion_rotation(const mesh::RigidMotion& motion, double t) {
  const std::array<double, 9> r = motion.rotation(t);
  Mat3 R;
  R << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];  // row-major
  return R;
}

Vec3 body_position(const mesh::RigidMotion& motion, double t, const Vec3& x) {
  // x = p + R_m (Y - p) + z_m e_z  =>  Y = p + R_m^T (x - p - z_m e_z).
  const Vec3 p = to_eigen(motion.pivot);
  return p + motion_rotation(motion, t).transpose() * (x - p - motion.plunge(t) * Vec3::UnitZ());
}

std::vector<Vec3> body_frame_displacements(const mesh::RigidMotion& motion, double t,
                                           const std::vector<Vec3>& points_current,
                                           const std::vector<Vec3>& points_reference) {
  FLAPWING_ASSERT(points_current.size() == points_reference.size());
  std::vector<Vec3> d(points_current.size());
  for (std::size_t p = 0; p < d.size(); ++p)
    d[p] = body_position(motion, t, points_current[p]) - points_reference[p];
  return d;
}

Eigen::VectorXd beam_interface_vector(const mesh::RigidMotion& motion, double t, double length,
                                      const std::vector<Vec3>& beam_reference,
                                      const std::vector<Vec3>& beam_current,
                                      const std::vector<Mat3>& beam_rotation) {
  FLAPWING_ASSERT(length > 0.0);
  FLAPWING_ASSERT(beam_current.size() == beam_reference.size() &&
                  beam_rotation.size() == beam_reference.size());
  const Mat3 Rm = motion_rotation(motion, t);
  Eigen::VectorXd v(kInterfaceNodeDofs * beam_reference.size());
  for (std::size_t i = 0; i < beam_reference.size(); ++i) {
    v.segment<3>(kInterfaceNodeDofs * i) =
        (body_position(motion, t, beam_current[i]) - beam_reference[i]) / length;
    v.segment<3>(kInterfaceNodeDofs * i + 3) = beam::log_so3(Rm.transpose() * beam_rotation[i]);
  }
  return v;
}

void from_beam_interface_vector(const mesh::RigidMotion& motion, double t, double length,
                                const std::vector<Vec3>& beam_reference, const Eigen::VectorXd& v,
                                std::vector<Vec3>& beam_current, std::vector<Mat3>& beam_rotation) {
  FLAPWING_ASSERT(length > 0.0);
  FLAPWING_ASSERT(v.size() ==
                  static_cast<Eigen::Index>(kInterfaceNodeDofs * beam_reference.size()));
  const Mat3 Rm = motion_rotation(motion, t);
  beam_current.resize(beam_reference.size());
  beam_rotation.resize(beam_reference.size());
  for (std::size_t i = 0; i < beam_reference.size(); ++i) {
    const Vec3 Y = beam_reference[i] + length * v.segment<3>(kInterfaceNodeDofs * i);
    beam_current[i] = to_eigen(motion.position(to_array(Y), t));
    beam_rotation[i] = Rm * beam::exp_so3(v.segment<3>(kInterfaceNodeDofs * i + 3));
  }
}

Eigen::VectorXd flatten(const std::vector<Vec3>& points) {
  Eigen::VectorXd flat(3 * points.size());
  for (std::size_t p = 0; p < points.size(); ++p) flat.segment<3>(3 * p) = points[p];
  return flat;
}

std::vector<Vec3> unflatten(const Eigen::VectorXd& flat) {
  FLAPWING_ASSERT(flat.size() % 3 == 0);
  std::vector<Vec3> points(flat.size() / 3);
  for (std::size_t p = 0; p < points.size(); ++p) points[p] = flat.segment<3>(3 * p);
  return points;
}

}  // namespace flapwing::coupling

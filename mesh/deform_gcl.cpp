#include "mesh/deform_gcl.hpp"

#include <array>

#include "mesh/error.hpp"

namespace flapwing::mesh {

namespace {

using V3 = std::array<double, 3>;

struct Quad {
  V3 p[4];
};

// 1/3 xbar . S of the quadrilateral (q0, q1, q2, q3), S = 1/2 (q2 - q0) x (q3 - q1).
double face_term(const V3& q0, const V3& q1, const V3& q2, const V3& q3) {
  const V3 d1{q2[0] - q0[0], q2[1] - q0[1], q2[2] - q0[2]};
  const V3 d2{q3[0] - q1[0], q3[1] - q1[1], q3[2] - q1[2]};
  const V3 s{0.5 * (d1[1] * d2[2] - d1[2] * d2[1]), 0.5 * (d1[2] * d2[0] - d1[0] * d2[2]),
             0.5 * (d1[0] * d2[1] - d1[1] * d2[0])};
  double r = 0.0;
  for (int c = 0; c < 3; ++c) r += 0.25 * (q0[c] + q1[c] + q2[c] + q3[c]) * s[c];
  return r / 3.0;
}

// Volume of the hexahedron swept by quad a (time n) to quad b (time n+1), nodes counter-
// clockwise seen from the side the area vector points to; positive for motion along S.
double swept_volume(const Quad& a, const Quad& b) {
  double v = face_term(b.p[0], b.p[1], b.p[2], b.p[3]) - face_term(a.p[0], a.p[1], a.p[2], a.p[3]);
  for (int e = 0; e < 4; ++e) {  // side e: a_e, a_{e+1}, b_{e+1}, b_e (outward)
    const int f = (e + 1) % 4;
    v += face_term(a.p[e], a.p[f], b.p[f], b.p[e]);
  }
  return v;
}

// The four nodes of face (d, i, j, k) in the order of mesh/metrics, relative to `origin`
// (3 doubles), read from the coordinate array x of block b.
Quad face_quad(const Block& b, const std::vector<double>& x, int d, const Ijk& o,
               const double* origin) {
  const int t0 = (d + 1) % 3, t1 = (d + 2) % 3;
  Quad q;
  int m = 0;
  for (auto [a, c] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
    Ijk p = o;
    p[t0] += a;
    p[t1] += c;
    const double* n = &x[3 * b.node_index(p[0], p[1], p[2])];
    q.p[m++] = {n[0] - origin[0], n[1] - origin[1], n[2] - origin[2]};
  }
  return q;
}

FaceField like(const Ijk& cells) {
  FaceField f;
  f.cells = cells;
  for (int d = 0; d < 3; ++d) {
    Ijk n = cells;
    n[d] += 1;
    f.v[d].assign(std::size_t(n[0]) * n[1] * n[2], 0.0);
  }
  return f;
}

}  // namespace

FaceField swept_face_volumes(const Block& b, const std::vector<double>& from,
                             const std::vector<double>& to) {
  FLAPWING_ASSERT(from.size() == std::size_t(3 * b.num_nodes()) && to.size() == from.size());
  FaceField f = like(b.cells);
  for (int d = 0; d < 3; ++d) {
    Ijk n = b.cells;
    n[d] += 1;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const double* origin = &from[3 * b.node_index(i, j, k)];
          const Quad a = face_quad(b, from, d, {i, j, k}, origin);
          const Quad c = face_quad(b, to, d, {i, j, k}, origin);
          f(d, i, j, k) = swept_volume(a, c);
        }
  }
  return f;
}

FaceField bdf2_face_flux(const FaceField& dv_new, const FaceField& dv_old, double dt) {
  FLAPWING_ASSERT(dv_new.cells == dv_old.cells && dt > 0.0);
  FaceField f = like(dv_new.cells);
  for (int d = 0; d < 3; ++d)
    for (std::size_t q = 0; q < f.v[d].size(); ++q)
      f.v[d][q] = (1.5 * dv_new.v[d][q] - 0.5 * dv_old.v[d][q]) / dt;
  return f;
}

FaceField bdf1_face_flux(const FaceField& dv, double dt) {
  FLAPWING_ASSERT(dt > 0.0);
  FaceField f = dv;
  for (int d = 0; d < 3; ++d)
    for (double& v : f.v[d]) v /= dt;
  return f;
}

std::vector<double> bdf2_node_velocity(const std::vector<double>& x_new,
                                       const std::vector<double>& x_mid,
                                       const std::vector<double>& x_old, double dt) {
  FLAPWING_ASSERT(x_new.size() == x_mid.size() && x_mid.size() == x_old.size() && dt > 0.0);
  std::vector<double> v(x_new.size());
  for (std::size_t q = 0; q < v.size(); ++q)
    v[q] = (3.0 * x_new[q] - 4.0 * x_mid[q] + x_old[q]) / (2.0 * dt);
  return v;
}

double cell_face_sum(const FaceField& f, int i, int j, int k) {
  return f(0, i + 1, j, k) - f(0, i, j, k) + f(1, i, j + 1, k) - f(1, i, j, k) + f(2, i, j, k + 1) -
         f(2, i, j, k);
}

}  // namespace flapwing::mesh

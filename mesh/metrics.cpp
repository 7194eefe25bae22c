#include "mesh/metrics.hpp"

#include <cmath>

#include "mesh/halo.hpp"

namespace flapwing::mesh {

namespace {

inline void sub(const double* a, const double* b, double* r) {
  r[0] = a[0] - b[0];
  r[1] = a[1] - b[1];
  r[2] = a[2] - b[2];
}
inline void half_cross(const double* a, const double* b, double* r) {
  r[0] = 0.5 * (a[1] * b[2] - a[2] * b[1]);
  r[1] = 0.5 * (a[2] * b[0] - a[0] * b[2]);
  r[2] = 0.5 * (a[0] * b[1] - a[1] * b[0]);
}

// The four nodes of a face in counter-clockwise order seen from the +index side.
void face_nodes(const Block& b, int d, int i, int j, int k, const double* n[4]) {
  Ijk o{i, j, k};
  const int t0 = (d + 1) % 3, t1 = (d + 2) % 3;
  auto at = [&](int a, int c) {
    Ijk p = o;
    p[t0] += a;
    p[t1] += c;
    return b.node(p[0], p[1], p[2]);
  };
  n[0] = at(0, 0);
  n[1] = at(1, 0);
  n[2] = at(1, 1);
  n[3] = at(0, 1);
}

// Reflect the first kGhost interior layers through the face centres into the ghost layers.
void mirror_ghosts(const Block& b, BlockMetrics& m, Face f) {
  const int d = face_dir(f);
  const bool hi = face_is_max(f);
  const int t0 = (d + 1) % 3, t1 = (d + 2) % 3;
  for (int c1 = 0; c1 < b.cells[t1]; ++c1)
    for (int c0 = 0; c0 < b.cells[t0]; ++c0) {
      Ijk fi{0, 0, 0};
      fi[d] = hi ? b.cells[d] : 0;
      fi[t0] = c0;
      fi[t1] = c1;
      const double* nodes[4];
      face_nodes(b, d, fi[0], fi[1], fi[2], nodes);
      double xf[3];
      for (int q = 0; q < 3; ++q)
        xf[q] = 0.25 * (nodes[0][q] + nodes[1][q] + nodes[2][q] + nodes[3][q]);
      for (int depth = 1; depth <= kGhost; ++depth) {
        Ijk in = fi, gh = fi;
        in[d] = hi ? b.cells[d] - depth : depth - 1;
        gh[d] = hi ? b.cells[d] - 1 + depth : -depth;
        const double* ci = m.centre(in[0], in[1], in[2]);
        double* cg = m.centre(gh[0], gh[1], gh[2]);
        // Point reflection through the face centre: continues the grid line across the
        // boundary (a plane mirror would kink it on oblique grids and spoil MUSCL there).
        for (int q = 0; q < 3; ++q) cg[q] = 2.0 * xf[q] - ci[q];
        m.volume(gh[0], gh[1], gh[2], 0) = m.volume(in[0], in[1], in[2], 0);
      }
    }
}

}  // namespace

void face_area(const Block& b, int d, int i, int j, int k, double s[3]) {
  const double* n[4];
  face_nodes(b, d, i, j, k, n);
  double d1[3], d2[3];
  sub(n[2], n[0], d1);
  sub(n[3], n[1], d2);
  half_cross(d1, d2, s);
}

BlockMetrics compute_metrics(const Block& b) {
  FLAPWING_ASSERT(b.has_coordinates());
  BlockMetrics m;
  m.cells = b.cells;
  for (int d = 0; d < 3; ++d) {
    Ijk n = b.cells;
    n[d] += 1;
    m.s[d].resize(std::size_t(3) * n[0] * n[1] * n[2]);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) face_area(b, d, i, j, k, m.face(d, i, j, k));
  }
  m.volume = CellField(b.cells, 1);
  m.centre = CellField(b.cells, 3);
  for (int k = 0; k < b.cells[2]; ++k)
    for (int j = 0; j < b.cells[1]; ++j)
      for (int i = 0; i < b.cells[0]; ++i) {
        double* c = m.centre(i, j, k);
        c[0] = c[1] = c[2] = 0.0;
        for (int q = 0; q < 8; ++q) {
          const double* x = b.node(i + (q & 1), j + ((q >> 1) & 1), k + ((q >> 2) & 1));
          for (int r = 0; r < 3; ++r) c[r] += 0.125 * x[r];
        }
        // V = 1/3 sum over the six faces of (face centre . outward area).
        double v = 0.0;
        for (int d = 0; d < 3; ++d)
          for (int side = 0; side < 2; ++side) {
            Ijk f{i, j, k};
            f[d] += side;
            const double* nodes[4];
            face_nodes(b, d, f[0], f[1], f[2], nodes);
            const double* s = m.face(d, f[0], f[1], f[2]);
            double dot = 0.0;
            for (int r = 0; r < 3; ++r)
              dot += 0.25 * (nodes[0][r] + nodes[1][r] + nodes[2][r] + nodes[3][r]) * s[r];
            v += side ? dot : -dot;
          }
        m.volume(i, j, k, 0) = v / 3.0;
      }
  for (int f = 0; f < 6; ++f) mirror_ghosts(b, m, static_cast<Face>(f));
  return m;
}

void exchange_ghost_geometry(std::vector<BlockMetrics>& metrics, const HaloExchange& halo) {
  std::vector<CellField*> vol, cen;
  for (auto& m : metrics) {
    vol.push_back(&m.volume);
    cen.push_back(&m.centre);
  }
  halo.exchange(vol);
  halo.exchange(cen);
}

}  // namespace flapwing::mesh

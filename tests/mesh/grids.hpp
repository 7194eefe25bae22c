#pragma once
// Test grids whose node positions are known analytically for *any* index, also outside the
// block, so that the expected position of every ghost cell can be computed independently of
// the halo exchange under test.
#include <array>
#include <cmath>
#include <complex>
#include <functional>

#include "mesh/block.hpp"
#include "mesh/box_grid.hpp"

namespace flapwing::test {

using mesh::Ijk;
using Vec3 = std::array<double, 3>;
// node(zone, i, j, k) for any integers.
using VirtualNodes = std::function<Vec3(int zone, const Ijk&)>;

// All 48 signed permutations of the three index directions.
inline std::vector<mesh::Transform> all_orientations() {
  std::vector<mesh::Transform> out;
  const int perms[6][3] = {{1, 2, 3}, {1, 3, 2}, {2, 1, 3}, {2, 3, 1}, {3, 1, 2}, {3, 2, 1}};
  for (const auto& p : perms)
    for (int s = 0; s < 8; ++s)
      out.push_back({{(s & 1 ? -1 : 1) * p[0], (s & 2 ? -1 : 1) * p[1], (s & 4 ? -1 : 1) * p[2]}});
  return out;
}

// The 24 orientations with determinant +1 (right-handed blocks stay right-handed): the ones a
// flow solver accepts.
inline std::vector<mesh::Transform> proper_orientations() {
  std::vector<mesh::Transform> out;
  for (const auto& t : all_orientations()) {
    int det = 0;  // determinant of the signed permutation matrix
    const int a = std::abs(t.t[0]) - 1, b = std::abs(t.t[1]) - 1;
    const bool even = (a == 0 && b == 1) || (a == 1 && b == 2) || (a == 2 && b == 0);
    det = (even ? 1 : -1) * (t.t[0] > 0 ? 1 : -1) * (t.t[1] > 0 ? 1 : -1) * (t.t[2] > 0 ? 1 : -1);
    if (det > 0) out.push_back(t);
  }
  return out;
}

// A C-grid block: the rectangle (u, v) in [-a, a] x [0, b] mapped by z = (u + i v)^2. Its jmin
// face folds onto itself (u and -u meet on the positive real axis): a wake-cut
// self-connection with Transform [-1, -2, 3], written as two interfaces.
struct CGrid {
  int n = 8;  // cells in i on each half (2n in all)
  int nj = 6, nk = 3;
  double a = 1.5, b = 1.0, depth = 0.4;
  Vec3 node(const Ijk& g) const {
    const double u = -a + a * double(g[0]) / n;
    const double v = b * double(g[1]) / nj;
    const std::complex<double> z = std::pow(std::complex<double>(u, v), 2);
    return {z.real(), z.imag(), depth * double(g[2]) / nk};
  }
  mesh::MultiBlock make() const {
    mesh::Block blk;
    blk.id = 0;
    blk.zone = 0;
    blk.name = "cgrid";
    blk.cells = {2 * n, nj, nk};
    blk.xyz.resize(3 * blk.num_nodes());
    for (int k = 0; k <= nk; ++k)
      for (int j = 0; j <= nj; ++j)
        for (int i = 0; i <= 2 * n; ++i) {
          const Vec3 x = node({i, j, k});
          double* p = blk.node(i, j, k);
          p[0] = x[0];
          p[1] = x[1];
          p[2] = x[2];
        }
    using mesh::BcKind;
    using mesh::Face;
    blk.patches.push_back({"wall", "wall", BcKind::Wall, Face::IMin, {{0, 0, 0}, {0, nj, nk}}});
    blk.patches.push_back({"out", "farfield", BcKind::Farfield, Face::IMax,
                           {{2 * n, 0, 0}, {2 * n, nj, nk}}});
    blk.patches.push_back({"far", "farfield", BcKind::Farfield, Face::JMax,
                           {{0, nj, 0}, {2 * n, nj, nk}}});
    blk.patches.push_back({"sym0", "symmetry", BcKind::Symmetry, Face::KMin,
                           {{0, 0, 0}, {2 * n, nj, 0}}});
    blk.patches.push_back({"sym1", "symmetry", BcKind::Symmetry, Face::KMax,
                           {{0, 0, nk}, {2 * n, nj, nk}}});
    mesh::Interface lower{"wake_lower", 0, Face::JMin, {{0, 0, 0}, {n, 0, nk}}, Face::JMin,
                          {{2 * n, 0, 0}, {n, 0, nk}}, {{-1, -2, 3}}};
    mesh::Interface upper{"wake_upper", 0, Face::JMin, {{n, 0, 0}, {2 * n, 0, nk}}, Face::JMin,
                          {{n, 0, 0}, {0, 0, nk}}, {{-1, -2, 3}}};
    blk.interfaces = {lower, upper};
    mesh::MultiBlock mb;
    mb.blocks.push_back(blk);
    return mb;
  }
};

// An O-grid annulus (i radial, j around, k axial): jmin and jmax coincide (identity transform).
struct OGrid {
  int ni = 6, nj = 16, nk = 3;
  Vec3 node(const Ijk& g) const {
    const double r = 1.0 + 0.15 * g[0], t = 2.0 * M_PI * g[1] / nj;
    return {r * std::cos(t), r * std::sin(t), 0.2 * g[2]};
  }
  mesh::MultiBlock make() const {
    mesh::Block blk;
    blk.id = 0;
    blk.zone = 0;
    blk.name = "ogrid";
    blk.cells = {ni, nj, nk};
    blk.xyz.resize(3 * blk.num_nodes());
    for (int k = 0; k <= nk; ++k)
      for (int j = 0; j <= nj; ++j)
        for (int i = 0; i <= ni; ++i) {
          const Vec3 x = node({i, j % nj, k});
          double* p = blk.node(i, j, k);
          p[0] = x[0];
          p[1] = x[1];
          p[2] = x[2];
        }
    using mesh::BcKind;
    using mesh::Face;
    blk.patches.push_back({"wall", "wall", BcKind::Wall, Face::IMin, {{0, 0, 0}, {0, nj, nk}}});
    blk.patches.push_back({"far", "farfield", BcKind::Farfield, Face::IMax,
                           {{ni, 0, 0}, {ni, nj, nk}}});
    blk.patches.push_back({"s0", "symmetry", BcKind::Symmetry, Face::KMin, {{0, 0, 0}, {ni, nj, 0}}});
    blk.patches.push_back({"s1", "symmetry", BcKind::Symmetry, Face::KMax,
                           {{0, 0, nk}, {ni, nj, nk}}});
    blk.interfaces.push_back({"periodic", 0, Face::JMin, {{0, 0, 0}, {ni, 0, nk}}, Face::JMax,
                              {{0, nj, 0}, {ni, nj, nk}}, {{1, 2, 3}}});
    mesh::MultiBlock mb;
    mb.blocks.push_back(blk);
    mesh::complete_interfaces(mb);
    return mb;
  }
};

// A 2 x 2 x 2 box of blocks with distinct spacings per direction, stretching in y, and every
// block in another of the 48 orientations (right_handed: of the 24 proper rotations only).
inline mesh::BoxGridSpec rotated_box_spec(int seed = 0, bool right_handed = false) {
  mesh::BoxGridSpec s;
  s.lo = {0.0, 0.0, 0.0};
  s.hi = {1.0, 1.7, 0.6};
  s.cells = {16, 24, 16};
  s.blocks = {2, 2, 2};
  s.stretch = {1.0, 1.04, 1.0};
  for (int f = 0; f < 6; ++f) s.bc[f] = {mesh::BcKind::Farfield, "farfield"};
  s.bc[2] = {mesh::BcKind::Wall, "wall"};
  const auto all = right_handed ? proper_orientations() : all_orientations();
  s.orientation = [all, seed](int bi, int bj, int bk) {
    return all[(8 * seed + bi + 2 * bj + 4 * bk) % all.size()];
  };
  return s;
}

inline VirtualNodes box_virtual_nodes(const mesh::BoxGridSpec& s) {
  return [s](int zone, const Ijk& g) {
    const int bi = zone % s.blocks[0], bj = (zone / s.blocks[0]) % s.blocks[1],
              bk = zone / (s.blocks[0] * s.blocks[1]);
    return mesh::box_lattice_node(s, mesh::box_block_to_lattice(s, bi, bj, bk, g));
  };
}

}  // namespace flapwing::test

#include "mesh/box_grid.hpp"

#include <cmath>
#include <cstdlib>

#include "mesh/error.hpp"

namespace flapwing::mesh {

namespace {

// Coordinate of lattice node g along direction d.
double lattice_1d(const BoxGridSpec& s, int d, int g) {
  const int n = s.cells[d];
  const double L = s.hi[d] - s.lo[d];
  const double r = s.stretch[d];
  auto x = [&](int m) {  // m in [0, n]
    if (std::abs(r - 1.0) < 1e-14) return s.lo[d] + L * double(m) / n;
    return s.lo[d] + L * (std::pow(r, m) - 1.0) / (std::pow(r, n) - 1.0);
  };
  if (g < 0) return x(0) + g * (x(1) - x(0));
  if (g > n) return x(n) + (g - n) * (x(n) - x(n - 1));
  return x(g);
}

Transform orientation_of(const BoxGridSpec& s, int bi, int bj, int bk) {
  return s.orientation ? s.orientation(bi, bj, bk) : Transform{};
}

}  // namespace

std::array<double, 3> box_lattice_node(const BoxGridSpec& spec, const Ijk& g) {
  return {lattice_1d(spec, 0, g[0]), lattice_1d(spec, 1, g[1]), lattice_1d(spec, 2, g[2])};
}

Ijk box_block_to_lattice(const BoxGridSpec& s, int bi, int bj, int bk, const Ijk& local) {
  const Ijk b{bi, bj, bk};
  const Transform o = orientation_of(s, bi, bj, bk);
  Ijk g{0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    const int gd = std::abs(o.t[a]) - 1;
    const int per = s.cells[gd] / s.blocks[gd];
    const int g0 = b[gd] * per;
    g[gd] = o.t[a] > 0 ? g0 + local[a] : g0 + per - local[a];
  }
  return g;
}

MultiBlock make_box_grid(const BoxGridSpec& s) {
  for (int d = 0; d < 3; ++d)
    if (s.blocks[d] < 1 || s.cells[d] % s.blocks[d] != 0)
      throw InputError("box grid: " + std::to_string(s.cells[d]) + " cells in direction " +
                       std::string(1, "ijk"[d]) + " do not divide into " +
                       std::to_string(s.blocks[d]) + " blocks");
  auto block_id = [&](int bi, int bj, int bk) {
    return (bk * s.blocks[1] + bj) * s.blocks[0] + bi;
  };
  MultiBlock mb;
  for (int bk = 0; bk < s.blocks[2]; ++bk)
    for (int bj = 0; bj < s.blocks[1]; ++bj)
      for (int bi = 0; bi < s.blocks[0]; ++bi) {
        const Transform o = orientation_of(s, bi, bj, bk);
        if (!o.valid()) throw InputError("box grid: block orientation is not a permutation");
        Block b;
        b.id = block_id(bi, bj, bk);
        b.zone = b.id;
        b.name = "blk" + std::to_string(b.id + 1);
        for (int a = 0; a < 3; ++a) {
          const int gd = std::abs(o.t[a]) - 1;
          b.cells[a] = s.cells[gd] / s.blocks[gd];
        }
        b.xyz.resize(std::size_t(3) * b.num_nodes());
        for (int k = 0; k <= b.cells[2]; ++k)
          for (int j = 0; j <= b.cells[1]; ++j)
            for (int i = 0; i <= b.cells[0]; ++i) {
              const auto x = box_lattice_node(s, box_block_to_lattice(s, bi, bj, bk, {i, j, k}));
              double* p = b.node(i, j, k);
              p[0] = x[0];
              p[1] = x[1];
              p[2] = x[2];
            }
        // Each local face: a box boundary (patch) or the neighbour block (interface).
        const Ijk bidx{bi, bj, bk};
        for (int a = 0; a < 3; ++a)
          for (int side = 0; side < 2; ++side) {
            const Face f = make_face(a, side == 1);
            const int gd = std::abs(o.t[a]) - 1;
            const bool g_max = (o.t[a] > 0) == (side == 1);  // this face is the box +gd side
            NodeRange r{{0, 0, 0}, b.cells};
            r.lo[a] = r.hi[a] = side ? b.cells[a] : 0;
            Ijk nb = bidx;
            nb[gd] += g_max ? 1 : -1;
            if (nb[gd] < 0 || nb[gd] >= s.blocks[gd]) {
              const BoxFaceBc& bc = s.bc[2 * gd + (g_max ? 1 : 0)];
              b.patches.push_back({bc.family, bc.family, bc.kind, f, r});
              continue;
            }
            const Transform on = orientation_of(s, nb[0], nb[1], nb[2]);
            Interface itf;
            itf.name = "to_blk" + std::to_string(block_id(nb[0], nb[1], nb[2]) + 1);
            itf.donor = block_id(nb[0], nb[1], nb[2]);
            itf.face = f;
            itf.range = r;
            for (int aa = 0; aa < 3; ++aa) {
              const int g = std::abs(o.t[aa]) - 1;
              for (int bb = 0; bb < 3; ++bb)
                if (std::abs(on.t[bb]) - 1 == g)
                  itf.transform.t[aa] = ((o.t[aa] > 0) == (on.t[bb] > 0) ? 1 : -1) * (bb + 1);
            }
            // Donor node of range corners through the lattice.
            auto to_donor = [&](const Ijk& local) {
              const Ijk g = box_block_to_lattice(s, bi, bj, bk, local);
              const Transform inv = on.inverse();
              Ijk dl{0, 0, 0};
              for (int gdd = 0; gdd < 3; ++gdd) {
                const int aa = std::abs(inv.t[gdd]) - 1;
                const int per = s.cells[gdd] / s.blocks[gdd];
                const int g0 = nb[gdd] * per;
                dl[aa] = on.t[aa] > 0 ? g[gdd] - g0 : g0 + per - g[gdd];
              }
              return dl;
            };
            itf.donor_range = {to_donor(r.lo), to_donor(r.hi)};
            b.interfaces.push_back(itf);
          }
        mb.blocks.push_back(std::move(b));
      }
  // Donor faces need the donor's sizes: fill them now.
  for (Block& b : mb.blocks)
    for (Interface& itf : b.interfaces) {
      Face df;
      if (!face_of_range(sorted(itf.donor_range), mb.blocks[itf.donor].cells, df))
        throw InputError("box grid: internal interface construction failed");
      itf.donor_face = df;
    }
  return mb;
}

}  // namespace flapwing::mesh

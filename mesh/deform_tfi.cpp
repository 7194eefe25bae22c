#include "mesh/deform_tfi.hpp"

#include <cmath>

#include "mesh/error.hpp"

namespace flapwing::mesh {

TfiParameters tfi_parameters(const Block& b) {
  TfiParameters p;
  p.cells = b.cells;
  p.uvw.assign(std::size_t(3) * b.num_nodes(), 0.0);
  const Ijk n = b.nodes();
  for (int d = 0; d < 3; ++d) {
    const int t0 = (d + 1) % 3, t1 = (d + 2) % 3;
    for (int c1 = 0; c1 < n[t1]; ++c1)
      for (int c0 = 0; c0 < n[t0]; ++c0) {
        // Cumulative arc length along the line of direction d through (c0, c1).
        Ijk at{0, 0, 0};
        at[t0] = c0;
        at[t1] = c1;
        std::vector<double> s(n[d], 0.0);
        for (int m = 1; m < n[d]; ++m) {
          Ijk prev = at;
          prev[d] = m - 1;
          at[d] = m;
          const double* x0 = b.node(prev[0], prev[1], prev[2]);
          const double* x1 = b.node(at[0], at[1], at[2]);
          s[m] = s[m - 1] + std::hypot(x1[0] - x0[0], x1[1] - x0[1], x1[2] - x0[2]);
        }
        for (int m = 0; m < n[d]; ++m) {
          at[d] = m;
          const double u = s.back() > 0.0 ? s[m] / s.back() : double(m) / (n[d] - 1);
          p.uvw[3 * b.node_index(at[0], at[1], at[2]) + d] = (m == n[d] - 1) ? 1.0 : u;
        }
      }
  }
  return p;
}

void tfi_fill(const TfiParameters& p, std::vector<double>& f) {
  const int I = p.cells[0], J = p.cells[1], K = p.cells[2];
  FLAPWING_ASSERT(f.size() == p.uvw.size());
  auto id = [&](int i, int j, int k) { return 3 * ((long(k) * (J + 1) + j) * (I + 1) + i); };
  for (int k = 1; k < K; ++k)
    for (int j = 1; j < J; ++j)
      for (int i = 1; i < I; ++i) {
        const long n = id(i, j, k);
        const double u = p.uvw[n], v = p.uvw[n + 1], w = p.uvw[n + 2];
        const double a[2] = {1.0 - u, u}, b[2] = {1.0 - v, v}, c[2] = {1.0 - w, w};
        const int is[2] = {0, I}, js[2] = {0, J}, ks[2] = {0, K};
        for (int q = 0; q < 3; ++q) {
          double faces = 0.0, edges = 0.0, corners = 0.0;
          for (int s = 0; s < 2; ++s) {
            faces += a[s] * f[id(is[s], j, k) + q] + b[s] * f[id(i, js[s], k) + q] +
                     c[s] * f[id(i, j, ks[s]) + q];
            for (int t = 0; t < 2; ++t) {
              edges += a[s] * b[t] * f[id(is[s], js[t], k) + q] +
                       b[s] * c[t] * f[id(i, js[s], ks[t]) + q] +
                       a[s] * c[t] * f[id(is[s], j, ks[t]) + q];
              for (int r = 0; r < 2; ++r)
                corners += a[s] * b[t] * c[r] * f[id(is[s], js[t], ks[r]) + q];
            }
          }
          f[n + q] = faces - edges + corners;
        }
      }
}

}  // namespace flapwing::mesh

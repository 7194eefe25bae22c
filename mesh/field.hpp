#pragma once
// Cell-centred block arrays with ghost layers: one contiguous buffer per field group, the
// components of one cell adjacent, cells ordered with i fastest.
#include <cstddef>
#include <vector>

#include "mesh/error.hpp"
#include "mesh/index.hpp"

namespace flapwing::mesh {

// A light, copyable view of a cell array: kernels take these (sizes + pointer), never the owner.
struct CellView {
  double* data = nullptr;
  int ni = 0, nj = 0, nk = 0;  // interior cells
  int nvar = 0;
  long sj = 0, sk = 0;  // strides in cells
  long origin = 0;      // offset in cells of cell (0, 0, 0)

  long cell(int i, int j, int k) const { return origin + i + j * sj + k * sk; }
  double* operator()(int i, int j, int k) const { return data + cell(i, j, k) * nvar; }
  double& operator()(int i, int j, int k, int v) const { return data[cell(i, j, k) * nvar + v]; }
  // Step in cells along direction d (0 = i, 1 = j, 2 = k).
  long stride(int d) const { return d == 0 ? 1 : (d == 1 ? sj : sk); }
};

class CellField {
 public:
  CellField() = default;
  // ghosts: layers around the interior (kGhost for fields that stencils read beyond the block,
  // 0 for interior-only fields such as residuals and updates).
  CellField(const Ijk& cells, int nvar, double init = 0.0, int ghosts = kGhost)
      : cells_(cells), nvar_(nvar), ghosts_(ghosts) {
    FLAPWING_ASSERT(nvar > 0 && cells[0] > 0 && cells[1] > 0 && cells[2] > 0 && ghosts >= 0);
    const long n = long(cells[0] + 2 * ghosts) * (cells[1] + 2 * ghosts) * (cells[2] + 2 * ghosts);
    data_.assign(std::size_t(n) * nvar, init);
  }
  CellView view() {
    CellView v;
    v.data = data_.data();
    v.ni = cells_[0];
    v.nj = cells_[1];
    v.nk = cells_[2];
    v.nvar = nvar_;
    v.sj = cells_[0] + 2 * ghosts_;
    v.sk = v.sj * (cells_[1] + 2 * ghosts_);
    v.origin = ghosts_ + ghosts_ * v.sj + ghosts_ * v.sk;
    return v;
  }
  double* operator()(int i, int j, int k) { return view()(i, j, k); }
  double& operator()(int i, int j, int k, int v) { return view()(i, j, k, v); }
  const double* operator()(int i, int j, int k) const {
    return const_cast<CellField*>(this)->view()(i, j, k);
  }
  double operator()(int i, int j, int k, int v) const {
    return const_cast<CellField*>(this)->view()(i, j, k, v);
  }
  const Ijk& cells() const { return cells_; }
  int nvar() const { return nvar_; }
  int ghosts() const { return ghosts_; }
  std::vector<double>& raw() { return data_; }
  const std::vector<double>& raw() const { return data_; }

 private:
  Ijk cells_{0, 0, 0};
  int nvar_ = 0;
  int ghosts_ = kGhost;
  std::vector<double> data_;
};

}  // namespace flapwing::mesh

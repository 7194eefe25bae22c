#pragma once
// Square band matrix with LU factorisation by partial pivoting (the algorithm of LAPACK dgbtf2,
// Anderson et al., LAPACK Users' Guide, 3rd ed., 1999). For the beam tangent (7 DOF per node,
// half band width 13 for a chain of nodes) this is O(n b^2), far cheaper than dense LU.
#include <Eigen/Dense>
#include <vector>

namespace flapwing::beam {

class BandMatrix {
 public:
  BandMatrix() = default;
  BandMatrix(int n, int kl, int ku) { resize(n, kl, ku); }
  void resize(int n, int kl, int ku);
  void set_zero();
  int size() const { return n_; }
  int lower() const { return kl_; }
  int upper() const { return ku_; }
  bool in_band(int i, int j) const { return j - i <= ku_ && i - j <= kl_; }
  // Entry (i, j) inside the band (asserted).
  double& operator()(int i, int j);
  double operator()(int i, int j) const;
  // Adds v to entry (i, j), which must lie in the band (unchecked: assembly hot path).
  void add(int i, int j, double v) { at(i, j) += v; }
  // Replaces row and column k by the identity row/column (a constrained DOF).
  void constrain(int k);
  // y = A x.
  Eigen::VectorXd multiply(const Eigen::VectorXd& x) const;
  Eigen::MatrixXd to_dense() const;
  // In-place LU; returns false for an exactly singular pivot.
  bool factorize();
  // Solves A x = b with the factorisation (b is overwritten by x).
  void solve(Eigen::VectorXd& b) const;

 private:
  double& at(int i, int j) { return ab_[static_cast<size_t>(j) * ld_ + (kl_ + ku_ + i - j)]; }
  double at(int i, int j) const { return ab_[static_cast<size_t>(j) * ld_ + (kl_ + ku_ + i - j)]; }
  int n_ = 0, kl_ = 0, ku_ = 0, ld_ = 0;
  std::vector<double> ab_;
  std::vector<int> piv_;
  bool factored_ = false;
};

}  // namespace flapwing::beam

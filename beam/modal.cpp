#include "beam/modal.hpp"

#include <algorithm>
#include <cmath>

#include "beam/statics.hpp"
#include "mesh/error.hpp"

namespace flapwing::beam {

namespace {
std::vector<int> free_dofs(const Structure& st) {
  std::vector<int> f;
  for (int i = 0; i < st.dofs(); ++i)
    if (!st.fixed(i)) f.push_back(i);
  return f;
}

Eigen::MatrixXd restrict(const Eigen::MatrixXd& A, const std::vector<int>& idx) {
  const int n = static_cast<int>(idx.size());
  Eigen::MatrixXd B(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) B(i, j) = A(idx[i], idx[j]);
  return B;
}

Eigen::VectorXd expand(const Eigen::VectorXd& v, const std::vector<int>& idx, int n) {
  Eigen::VectorXd full = Eigen::VectorXd::Zero(n);
  for (size_t i = 0; i < idx.size(); ++i) full[idx[i]] = v[i];
  return full;
}
}  // namespace

Modes natural_modes(const Structure& st, const BeamState& s, int count) {
  const std::vector<int> idx = free_dofs(st);
  const Eigen::MatrixXd K = restrict(st.dense_stiffness(s), idx);
  const Eigen::MatrixXd M = restrict(st.dense_mass(s), idx);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  if (es.info() != Eigen::Success)
    throw RunError("beam modes: eigensolver failed (is the mass positive on every free DOF?)");
  Modes m;
  count = std::min<int>(count, static_cast<int>(idx.size()));
  m.shapes.resize(st.dofs(), count);
  for (int k = 0; k < count; ++k) {
    const double w2 = es.eigenvalues()[k];
    m.eigenvalues.push_back(w2);
    m.frequency_hz.push_back(std::copysign(std::sqrt(std::abs(w2)), w2) / (2.0 * M_PI));
    m.shapes.col(k) = expand(es.eigenvectors().col(k), idx, st.dofs());
  }
  return m;
}

int Modes::unstable() const {
  return static_cast<int>(
      std::count_if(eigenvalues.begin(), eigenvalues.end(), [](double w2) { return w2 < 0.0; }));
}

Eigen::VectorXd scale_shape(const Eigen::VectorXd& phi, double length, double angle) {
  const int nodes = static_cast<int>(phi.size()) / kNodeDofs;
  double umax = 0.0, rmax = 0.0, wmax = 0.0;
  for (int i = 0; i < nodes; ++i) {
    umax = std::max(umax, phi.segment<3>(kNodeDofs * i).norm());
    rmax = std::max(rmax, phi.segment<3>(kNodeDofs * i + 3).norm());
    wmax = std::max(wmax, std::abs(phi[kNodeDofs * i + 6]));
  }
  Eigen::VectorXd out = phi;
  for (int i = 0; i < nodes; ++i) {
    out.segment<3>(kNodeDofs * i) *= umax > 0.0 ? length / umax : 0.0;
    out.segment<3>(kNodeDofs * i + 3) *= rmax > 0.0 ? angle / rmax : 0.0;
    out[kNodeDofs * i + 6] *= wmax > 0.0 ? angle / length / wmax : 0.0;
  }
  return out;
}

Buckling linear_buckling(const Structure& st, const Eigen::VectorXd& f_ref, int count,
                         double probe) {
  const std::vector<int> idx = free_dofs(st);
  const BeamState s0 = st.initial_state();
  const Eigen::MatrixXd K0 = restrict(st.dense_stiffness(s0), idx);
  BeamState sp = s0;
  if (!solve_static(st, sp, probe * f_ref, 1).converged)
    throw RunError("beam buckling: probe load did not converge");
  // Initial-stress matrix of the (linear) probe state, per unit load factor.
  Eigen::MatrixXd Kfull = Eigen::MatrixXd::Zero(st.dofs(), st.dofs());
  for (int e = 0; e < st.elements(); ++e) {
    const Vec9 fL = st.element(e).local_force(st.element_config(sp, e)) / probe;
    const Mat14 Ke = st.element(e).stress_stiffness(fL);
    const auto c = st.connectivity(e);
    for (int i = 0; i < 14; ++i)
      for (int j = 0; j < 14; ++j)
        Kfull(kNodeDofs * c[i / 7] + i % 7, kNodeDofs * c[j / 7] + j % 7) += Ke(i, j);
  }
  const Eigen::MatrixXd Ks = restrict(0.5 * (Kfull + Kfull.transpose()), idx);
  // -K_sigma phi = mu K_0 phi, lambda = 1 / mu for mu > 0.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(-Ks, K0);
  if (es.info() != Eigen::Success) throw RunError("beam buckling: eigensolver failed");
  std::vector<std::pair<double, int>> lam;
  for (int k = 0; k < es.eigenvalues().size(); ++k)
    if (es.eigenvalues()[k] > 1e-14) lam.push_back({1.0 / es.eigenvalues()[k], k});
  std::sort(lam.begin(), lam.end());
  Buckling b;
  count = std::min<int>(count, static_cast<int>(lam.size()));
  b.shapes.resize(st.dofs(), count);
  for (int k = 0; k < count; ++k) {
    b.load_factors.push_back(lam[k].first);
    b.shapes.col(k) = expand(es.eigenvectors().col(lam[k].second), idx, st.dofs());
  }
  return b;
}

}  // namespace flapwing::beam

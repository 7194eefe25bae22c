#include "beam/structure.hpp"

#include <algorithm>
#include <sstream>

#include "mesh/error.hpp"

namespace flapwing::beam {

void BeamState::increment(const Eigen::VectorXd& d) {
  for (int n = 0; n < nodes(); ++n) {
    x[n] += d.segment<3>(kNodeDofs * n);
    R[n] = exp_so3(d.segment<3>(kNodeDofs * n + 3)) * R[n];
    alpha[n] += d[kNodeDofs * n + 6];
  }
}

int Structure::add_node(const Vec3& X) {
  X_.push_back(X);
  fixed_.resize(dofs(), 0);
  return nodes() - 1;
}

int Structure::add_element(int n1, int n2, const Section& s, const Vec3& yref) {
  if (n1 < 0 || n2 < 0 || n1 >= nodes() || n2 >= nodes() || n1 == n2) {
    std::ostringstream m;
    m << "beam: element nodes (" << n1 << ", " << n2 << ") invalid";
    throw InputError(m.str());
  }
  beams_.emplace_back(s, X_[n1], X_[n2], yref);
  conn_.push_back({n1, n2});
  return elements() - 1;
}

void Structure::fix(int node, int dof) {
  FLAPWING_ASSERT(node >= 0 && node < nodes() && dof >= 0 && dof < kNodeDofs);
  fixed_[kNodeDofs * node + dof] = 1;
}

void Structure::fix_all(int node) {
  for (int d = 0; d < kNodeDofs; ++d) fix(node, d);
}

int Structure::half_bandwidth() const {
  int b = kNodeDofs - 1;
  for (const auto& c : conn_) b = std::max(b, kNodeDofs * (std::abs(c[1] - c[0]) + 1) - 1);
  return b;
}

BandMatrix Structure::make_band() const {
  const int b = half_bandwidth();
  return BandMatrix(dofs(), b, b);
}

MassModel parse_mass_model(const std::string& name, const std::string& key) {
  if (name == "consistent") return MassModel::consistent;
  if (name == "corotated") return MassModel::corotated;
  if (name == "constant") return MassModel::constant;
  throw InputError("'" + key + "' = '" + name + "' is not one of consistent, corotated, constant");
}

const Mat14& Structure::initial_mass(int e) const {
  if (initial_mass_.size() != beams_.size()) {
    const BeamState s0 = initial_state();
    initial_mass_.resize(beams_.size());
    for (int k = 0; k < elements(); ++k) initial_mass_[k] = beams_[k].mass(element_config(s0, k));
  }
  return initial_mass_[e];
}

Mat14 Structure::element_mass(int e, const BeamState& s) const {
  switch (mass_model_) {
    case MassModel::constant:
      return initial_mass(e);
    case MassModel::corotated:
      return beams_[e].mass(element_config(s, e));
    case MassModel::consistent:
    default:
      return beams_[e].consistent().mass(element_config(s, e));
  }
}

BeamState Structure::initial_state() const {
  BeamState s;
  s.x = X_;
  s.R.assign(nodes(), Mat3::Identity());
  s.alpha.assign(nodes(), 0.0);
  s.v = Eigen::VectorXd::Zero(dofs());
  s.a = Eigen::VectorXd::Zero(dofs());
  return s;
}

ElementConfig Structure::element_config(const BeamState& s, int e) const {
  const auto [n1, n2] = conn_[e];
  ElementConfig c;
  c.x1 = s.x[n1];
  c.x2 = s.x[n2];
  c.R1 = s.R[n1];
  c.R2 = s.R[n2];
  c.a1 = s.alpha[n1];
  c.a2 = s.alpha[n2];
  return c;
}

namespace {
template <class Fn>
void for_element_dofs(const std::array<int, 2>& c, Fn&& fn) {
  for (int k = 0; k < 14; ++k) fn(k, kNodeDofs * c[k / 7] + k % 7);
}
}  // namespace

double Structure::internal(const BeamState& s, Eigen::VectorXd* f, BandMatrix* K) const {
  if (f) f->setZero(dofs());
  double energy = 0.0;
  Vec14 fe;
  Mat14 Ke;
  int idx[14];
  for (int e = 0; e < elements(); ++e) {
    energy += beams_[e].internal(element_config(s, e), f ? &fe : nullptr, K ? &Ke : nullptr);
    for_element_dofs(conn_[e], [&](int k, int g) { idx[k] = g; });
    if (f)
      for (int k = 0; k < 14; ++k) (*f)[idx[k]] += fe[k];
    if (K)
      for (int j = 0; j < 14; ++j)
        for (int i = 0; i < 14; ++i) K->add(idx[i], idx[j], Ke(i, j));
  }
  return energy;
}

Vec14 Structure::element_inertia(int e, const BeamState& s, const Vec14& ve, const Vec14& ae,
                                 bool matrices, bool stiffness, Mat14& Me, Mat14& Ce,
                                 Mat14& Ke) const {
  if (mass_model_ == MassModel::constant) {  // f_k = M_0 a, no gyroscopic terms
    Me = initial_mass(e);
    Ce.setZero();
    Ke.setZero();
    return Me * ae;
  }
  const ElementConfig c = element_config(s, e);
  Mat14 *M = matrices ? &Me : nullptr, *C = matrices ? &Ce : nullptr,
        *K = stiffness ? &Ke : nullptr;
  if (mass_model_ == MassModel::corotated) return beams_[e].inertia(c, ve, ae, M, C, K);
  return beams_[e].consistent().evaluate(c, ve, ae, M, C, K);
}

Eigen::VectorXd Structure::inertia(const BeamState& s, const Eigen::VectorXd& v,
                                   const Eigen::VectorXd& a, BandMatrix* K, double cm, double cc,
                                   double ck, const std::vector<Mat3>* rate_jacobian) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs());
  Vec14 ve, ae;
  Mat14 Me, Ce, Ke = Mat14::Zero();
  int idx[14];
  for (int e = 0; e < elements(); ++e) {
    for_element_dofs(conn_[e], [&](int k, int g) {
      idx[k] = g;
      ve[k] = v[g];
      ae[k] = a[g];
    });
    const Vec14 fe = element_inertia(e, s, ve, ae, K != nullptr, K && ck != 0.0, Me, Ce, Ke);
    for (int k = 0; k < 14; ++k) f[idx[k]] += fe[k];
    if (!K) continue;
    Mat14 D = cm * Me + cc * Ce;
    if (rate_jacobian)
      for (int node = 0; node < 2; ++node) {
        const Mat3& T = (*rate_jacobian)[conn_[e][node]];
        D.middleCols<3>(7 * node + 3) = (D.middleCols<3>(7 * node + 3) * T).eval();
      }
    if (ck != 0.0) D += ck * Ke;
    for (int j = 0; j < 14; ++j)
      for (int i = 0; i < 14; ++i) K->add(idx[i], idx[j], D(i, j));
  }
  return f;
}

Eigen::VectorXd Structure::inertia_in_frame(const BeamState& s, const Eigen::VectorXd& v,
                                            const Eigen::VectorXd& a, const Mat3& Q, BandMatrix* K,
                                            const std::vector<Mat7>* Ta,
                                            const std::vector<Mat7>* Tv,
                                            const std::vector<Mat7>* Tq) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs());
  Vec14 ve, ae;
  Mat14 Me, Ce, Ke;
  int idx[14];
  const bool kq = K && Tq;
  for (int e = 0; e < elements(); ++e) {
    for_element_dofs(conn_[e], [&](int k, int g) {
      idx[k] = g;
      ve[k] = v[g];
      ae[k] = a[g];
    });
    Vec14 fe = element_inertia(e, s, ve, ae, K != nullptr, kq, Me, Ce, Ke);
    // Rows into the frame: P = diag(Q^T, Q^T, 1) per node.
    for (int node = 0; node < 2; ++node) {
      fe.segment<3>(7 * node) = (Q.transpose() * fe.segment<3>(7 * node)).eval();
      fe.segment<3>(7 * node + 3) = (Q.transpose() * fe.segment<3>(7 * node + 3)).eval();
    }
    for (int k = 0; k < 14; ++k) f[idx[k]] += fe[k];
    if (!K) continue;
    Mat14 D = Mat14::Zero();
    for (int node = 0; node < 2; ++node) {
      const int n = conn_[e][node];
      if (Ta) D.middleCols<7>(7 * node) += Me.middleCols<7>(7 * node) * (*Ta)[n];
      if (Tv) D.middleCols<7>(7 * node) += Ce.middleCols<7>(7 * node) * (*Tv)[n];
      if (kq) D.middleCols<7>(7 * node) += Ke.middleCols<7>(7 * node) * (*Tq)[n];
    }
    for (int node = 0; node < 2; ++node) {
      D.middleRows<3>(7 * node) = (Q.transpose() * D.middleRows<3>(7 * node)).eval();
      D.middleRows<3>(7 * node + 3) = (Q.transpose() * D.middleRows<3>(7 * node + 3)).eval();
    }
    for (int j = 0; j < 14; ++j)
      for (int i = 0; i < 14; ++i) K->add(idx[i], idx[j], D(i, j));
  }
  return f;
}

double Structure::kinetic_energy(const BeamState& s) const {
  double T = 0.0;
  Vec14 ve;
  for (int e = 0; e < elements(); ++e) {
    for_element_dofs(conn_[e], [&](int k, int g) { ve[k] = s.v[g]; });
    T += 0.5 * ve.dot(element_mass(e, s) * ve);
  }
  return T;
}

Eigen::MatrixXd Structure::dense_mass(const BeamState& s) const {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(dofs(), dofs());
  int idx[14];
  for (int e = 0; e < elements(); ++e) {
    for_element_dofs(conn_[e], [&](int k, int g) { idx[k] = g; });
    const Mat14 Me = element_mass(e, s);
    for (int j = 0; j < 14; ++j)
      for (int i = 0; i < 14; ++i) M(idx[i], idx[j]) += Me(i, j);
  }
  return M;
}

Eigen::MatrixXd Structure::dense_stiffness(const BeamState& s) const {
  BandMatrix K = make_band();
  internal(s, nullptr, &K);
  const Eigen::MatrixXd D = K.to_dense();
  return 0.5 * (D + D.transpose());
}

void Structure::add_distributed_load(int e, const Vec3& q, Eigen::VectorXd& f) const {
  const double l0 = beams_[e].initial_length();
  for (int n : conn_[e]) f.segment<3>(kNodeDofs * n) += 0.5 * l0 * q;
}

}  // namespace flapwing::beam

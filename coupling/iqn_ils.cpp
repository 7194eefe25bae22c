#include "coupling/iqn_ils.hpp"

#include <cmath>

#include "coupling/flat_state.hpp"
#include "mesh/error.hpp"

namespace flapwing::coupling {

namespace {

void put_columns(detail::FlatWriter& w, const std::vector<Eigen::VectorXd>& v,
                 const std::vector<Eigen::VectorXd>& wc) {
  w.put(static_cast<double>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) {
    w.put_vector(v[i]);
    w.put_vector(wc[i]);
  }
}
}  // namespace

int IqnIls::columns() const {
  std::size_t n = current_.v.size();
  for (const auto& s : past_) n += s.v.size();
  return static_cast<int>(n);
}

Eigen::VectorXd IqnIls::update(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) {
  check_size(x, xt);
  const Eigen::VectorXd r = xt - x;  // r_k
  if (r_prev_.size() != 0) {
    current_.v.insert(current_.v.begin(), r - r_prev_);    // r_k - r_{k-1}
    current_.w.insert(current_.w.begin(), xt - xt_prev_);  // x~_k - x~_{k-1}
  }
  r_prev_ = r;
  xt_prev_ = xt;

  const Eigen::VectorXd c = least_squares(r);
  if (c.size() == 0) {
    last_ = omega_;
    return x + omega_ * r;
  }
  // x_{k+1} = x~_k + W c, W in the order of V: current step, then the reused steps.
  Eigen::VectorXd x_next = xt;
  Eigen::Index j = 0;
  for (const auto& w : current_.w) x_next += c[j++] * w;
  for (const auto& s : past_)
    for (const auto& w : s.w) x_next += c[j++] * w;
  FLAPWING_ASSERT(j == c.size());
  last_ = std::numeric_limits<double>::quiet_NaN();
  return x_next;
}

Eigen::VectorXd IqnIls::least_squares(const Eigen::VectorXd& r) {
  const int m_all = columns();
  Eigen::MatrixXd q(size_, m_all);  // orthonormal columns of the kept part of V
  Eigen::MatrixXd rr = Eigen::MatrixXd::Zero(m_all, m_all);
  int m = 0;
  auto orthogonalise = [&](Columns& set) {
    std::vector<Eigen::VectorXd> v, w;
    for (std::size_t i = 0; i < set.v.size(); ++i) {
      Eigen::VectorXd u = set.v[i];
      const double norm_v = u.norm();
      Eigen::VectorXd h = Eigen::VectorXd::Zero(m);
      for (int pass = 0; pass < 2; ++pass) {  // modified Gram-Schmidt, twice
        for (int j = 0; j < m; ++j) {
          const double hj = q.col(j).dot(u);
          u -= hj * q.col(j);
          h[j] += hj;
        }
      }
      const double r_ii = u.norm();
      if (!(r_ii > filter_ * norm_v)) {  // QR2 filter: (nearly) dependent (or zero)
        ++filtered_;
        continue;
      }
      q.col(m) = u / r_ii;
      rr.col(m).head(m) = h;
      rr(m, m) = r_ii;
      v.push_back(std::move(set.v[i]));
      w.push_back(std::move(set.w[i]));
      ++m;
    }
    set.v = std::move(v);
    set.w = std::move(w);
  };
  orthogonalise(current_);
  for (auto& s : past_) orthogonalise(s);
  FLAPWING_ASSERT(columns() == m);
  if (m == 0) return Eigen::VectorXd();
  // min |V c + r|:  R c = -Q^T r
  const Eigen::VectorXd rhs = -(q.leftCols(m).transpose() * r);
  return rr.topLeftCorner(m, m).triangularView<Eigen::Upper>().solve(rhs);
}

void IqnIls::end_step() {
  if (reuse_ > 0) {
    past_.push_front(std::move(current_));
    while (static_cast<int>(past_.size()) > reuse_) past_.pop_back();
  }
  current_ = Columns{};
  r_prev_.resize(0);
  xt_prev_.resize(0);
}

void IqnIls::save_state(detail::FlatWriter& w) const {
  w.put(static_cast<double>(filtered_));
  w.put_vector(r_prev_);
  w.put_vector(xt_prev_);
  put_columns(w, current_.v, current_.w);
  w.put(static_cast<double>(past_.size()));
  for (const auto& s : past_) put_columns(w, s.v, s.w);
}

void IqnIls::restore_state(detail::FlatReader& r) {
  auto get_columns = [&](Columns& set) {
    const long n = r.get_count();
    set = Columns{};
    for (long i = 0; i < n; ++i) {
      set.v.push_back(r.get_vector());
      set.w.push_back(r.get_vector());
    }
  };
  filtered_ = r.get_count();
  r_prev_ = r.get_vector();
  xt_prev_ = r.get_vector();
  get_columns(current_);
  const long steps = r.get_count();
  past_.clear();
  for (long s = 0; s < steps; ++s) get_columns(past_.emplace_back());
  auto fits = [&](const Eigen::VectorXd& v, bool may_be_empty) {
    return v.size() == size_ || (may_be_empty && v.size() == 0);
  };
  bool ok = fits(r_prev_, true) && fits(xt_prev_, true) && r_prev_.size() == xt_prev_.size();
  for (const auto& v : current_.v) ok = ok && fits(v, false);
  for (const auto& v : current_.w) ok = ok && fits(v, false);
  for (const auto& s : past_)
    for (std::size_t i = 0; i < s.v.size(); ++i)
      ok = ok && fits(s.v[i], false) && fits(s.w[i], false);
  if (!ok) throw InputError("coupling.accelerator = 'iqn-ils': the checkpoint state is corrupt");
  // A restart with a smaller coupling.reuse keeps only the newest steps.
  while (static_cast<int>(past_.size()) > reuse_) past_.pop_back();
}

}  // namespace flapwing::coupling

#include "mesh/rbf.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "mesh/error.hpp"

namespace flapwing::mesh {

namespace {

double dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double dist(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// A factorised symmetric positive definite matrix, filled by fill(A) and factorised in place
// (one dense n x n matrix: the largest memory of a deformation): Cholesky, or LU on a refilled
// matrix if round-off spoils it.
struct SpdFactor {
  Eigen::MatrixXd a;
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt;  // the factor, in a
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  bool use_lu = false;
  template <class Fill>
  SpdFactor(int n, const Fill& fill) : a(filled(n, fill)), llt(a) {
    if (llt.info() != Eigen::Success) {
      use_lu = true;
      fill(a);  // the factor overwrote the lower triangle
      lu.compute(a);
      a = Eigen::MatrixXd();
    }
  }
  SpdFactor(const SpdFactor&) = delete;  // llt refers to a
  SpdFactor& operator=(const SpdFactor&) = delete;
  template <class Fill>
  static Eigen::MatrixXd filled(int n, const Fill& fill) {
    Eigen::MatrixXd m(n, n);
    fill(m);
    return m;
  }
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const {
    return use_lu ? Eigen::MatrixXd(lu.solve(b)) : Eigen::MatrixXd(llt.solve(b));
  }
};

}  // namespace

struct RbfInterpolant::Factors {
  std::vector<int> centres;  // the centre set factorised
  std::vector<int> off;      // centres off the symmetry plane (they carry the odd part)
  std::optional<SpdFactor> even, odd;
};

RbfInterpolant::RbfInterpolant(std::vector<Vec3> points, const RbfOptions& options)
    : points_(std::move(points)), opt_(options), phi_{options.support_radius} {
  if (!(opt_.support_radius > 0.0))
    throw InputError("RBF deformation: the support radius must be positive");
  if (!(opt_.tolerance > 0.0)) throw InputError("RBF deformation: the tolerance must be positive");
  if (points_.empty()) throw InputError("RBF deformation: the grid has no wall nodes");
  if (opt_.symmetry) {
    Vec3& n = opt_.symmetry->normal;
    const double l = std::sqrt(dot(n, n));
    FLAPWING_ASSERT(l > 0.0);
    for (double& c : n) c /= l;
  }
  is_centre_.assign(points_.size(), 0);
}

Vec3 RbfInterpolant::mirror(const Vec3& x) const {
  if (!opt_.symmetry) return x;
  const auto& s = *opt_.symmetry;
  const double h = dot({x[0] - s.point[0], x[1] - s.point[1], x[2] - s.point[2]}, s.normal);
  return {x[0] - 2 * h * s.normal[0], x[1] - 2 * h * s.normal[1], x[2] - 2 * h * s.normal[2]};
}

const RbfInterpolant::Factors& RbfInterpolant::factors() {
  if (factors_ && factors_->centres == centres_) return *factors_;
  const int n = int(centres_.size());
  const bool sym = opt_.symmetry.has_value();
  factors_.reset();  // the factors of the old set go before the new ones are built
  auto f = std::make_shared<Factors>();
  f->centres = centres_;
  for (int a = 0; a < n; ++a) {
    const Vec3& xa = points_[centres_[a]];
    if (sym && dist(xa, mirror(xa)) > 1e-9 * opt_.support_radius) f->off.push_back(a);
  }
  f->even.emplace(n, [&](Eigen::MatrixXd& even) {
    for (int a = 0; a < n; ++a) {
      const Vec3& xa = points_[centres_[a]];
      for (int b = 0; b < n; ++b) {
        const Vec3& xb = points_[centres_[b]];
        even(a, b) = phi_(dist(xa, xb)) + (sym ? phi_(dist(xa, mirror(xb))) : 0.0);
      }
    }
  });
  if (!f->off.empty()) {
    const int m = int(f->off.size());
    f->odd.emplace(m, [&](Eigen::MatrixXd& odd) {
      for (int a = 0; a < m; ++a) {
        const Vec3& xa = points_[centres_[f->off[a]]];
        for (int b = 0; b < m; ++b) {
          const Vec3& xb = points_[centres_[f->off[b]]];
          odd(a, b) = phi_(dist(xa, xb)) - phi_(dist(xa, mirror(xb)));
        }
      }
    });
  }
  factors_ = std::move(f);
  return *factors_;
}

void RbfInterpolant::solve(const std::vector<Vec3>& d) {
  const int n = int(centres_.size());
  const bool sym = opt_.symmetry.has_value();
  const Vec3 nrm = sym ? opt_.symmetry->normal : Vec3{0, 0, 0};
  const Factors& f = factors();
  Eigen::MatrixXd rhs(n, 3);
  for (int a = 0; a < n; ++a) {
    const Vec3& da = d[centres_[a]];
    const double dn = dot(da, nrm);
    for (int c = 0; c < 3; ++c) rhs(a, c) = da[c] - dn * nrm[c];
  }
  const Eigen::MatrixXd alpha = f.even->solve(rhs);
  std::vector<double> beta(n, 0.0);
  if (!f.off.empty()) {
    const int m = int(f.off.size());
    Eigen::MatrixXd rn(m, 1);
    for (int a = 0; a < m; ++a) rn(a, 0) = dot(d[centres_[f.off[a]]], nrm);
    const Eigen::MatrixXd b = f.odd->solve(rn);
    for (int a = 0; a < m; ++a) beta[f.off[a]] = b(a, 0);
  }
  cx_.resize(n), cy_.resize(n), cz_.resize(n), mx_.resize(n), my_.resize(n), mz_.resize(n);
  ax_.resize(n), ay_.resize(n), az_.resize(n), an_.resize(n);
  for (int c = 0; c < 3; ++c) lo_[c] = 1e300, hi_[c] = -1e300;
  for (int a = 0; a < n; ++a) {
    const Vec3& x = points_[centres_[a]];
    const Vec3 y = mirror(x);
    cx_[a] = x[0], cy_[a] = x[1], cz_[a] = x[2];
    mx_[a] = y[0], my_[a] = y[1], mz_[a] = y[2];
    ax_[a] = alpha(a, 0), ay_[a] = alpha(a, 1), az_[a] = alpha(a, 2), an_[a] = beta[a];
    for (int c = 0; c < 3; ++c) {
      lo_[c] = std::min({lo_[c], x[c], y[c]});
      hi_[c] = std::max({hi_[c], x[c], y[c]});
    }
  }
  for (int c = 0; c < 3; ++c) lo_[c] -= opt_.support_radius, hi_[c] += opt_.support_radius;
}

namespace {

// The sources (centres and mirror images) within R of a box, structure of arrays: each adds
// phi (ax, ay, az) to the in-plane part and phi an to the normal part of the displacement.
struct Sources {
  std::vector<double> x, y, z, ax, ay, az, an;
  void clear() {
    for (auto* v : {&x, &y, &z, &ax, &ay, &az, &an}) v->clear();
  }
  void add(double px, double py, double pz, double a0, double a1, double a2, double a3) {
    x.push_back(px), y.push_back(py), z.push_back(pz);
    ax.push_back(a0), ay.push_back(a1), az.push_back(a2), an.push_back(a3);
  }
};

double box_dist2(const double* lo, const double* hi, double x, double y, double z) {
  const double dx = std::max({lo[0] - x, 0.0, x - hi[0]});
  const double dy = std::max({lo[1] - y, 0.0, y - hi[1]});
  const double dz = std::max({lo[2] - z, 0.0, z - hi[2]});
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

void RbfInterpolant::evaluate(const double* xyz, long n, double* out) const {
  const int nc = int(cx_.size());
  const bool sym = opt_.symmetry.has_value();
  const double R = opt_.support_radius, r2max = R * R, inv = 1.0 / R;
  const Vec3 nrm = sym ? opt_.symmetry->normal : Vec3{0, 0, 0};
  constexpr long kChunk = 64;  // consecutive nodes (neighbours along i) share one source list
  Sources src;
  for (long p0 = 0; p0 < n; p0 += kChunk) {
    const long p1 = std::min(n, p0 + kChunk);
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (long p = p0; p < p1; ++p)
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], xyz[3 * p + c]);
        hi[c] = std::max(hi[c], xyz[3 * p + c]);
      }
    src.clear();
    for (int c = 0; c < nc; ++c) {
      if (box_dist2(lo, hi, cx_[c], cy_[c], cz_[c]) < r2max)
        src.add(cx_[c], cy_[c], cz_[c], ax_[c], ay_[c], az_[c], an_[c]);
      if (sym && box_dist2(lo, hi, mx_[c], my_[c], mz_[c]) < r2max)
        src.add(mx_[c], my_[c], mz_[c], ax_[c], ay_[c], az_[c], -an_[c]);
    }
    const int ns = int(src.x.size());
    const double *sx = src.x.data(), *sy = src.y.data(), *sz = src.z.data();
    const double *a0 = src.ax.data(), *a1 = src.ay.data(), *a2 = src.az.data(), *a3 = src.an.data();
    for (long p = p0; p < p1; ++p) {
      const double x = xyz[3 * p], y = xyz[3 * p + 1], z = xyz[3 * p + 2];
      double ex = 0.0, ey = 0.0, ez = 0.0, en = 0.0;
      // Branch-free Wendland C2: q = min(r / R, 1) gives phi = 0 outside the support.
      for (int s = 0; s < ns; ++s) {
        const double r2 =
            (x - sx[s]) * (x - sx[s]) + (y - sy[s]) * (y - sy[s]) + (z - sz[s]) * (z - sz[s]);
        const double q = std::sqrt(std::min(r2, r2max)) * inv, a = 1.0 - q, aa = a * a;
        const double phi = aa * aa * (4.0 * q + 1.0);
        ex += a0[s] * phi;
        ey += a1[s] * phi;
        ez += a2[s] * phi;
        en += a3[s] * phi;
      }
      out[3 * p] = ex + en * nrm[0];
      out[3 * p + 1] = ey + en * nrm[1];
      out[3 * p + 2] = ez + en * nrm[2];
    }
  }
}

Vec3 RbfInterpolant::evaluate(const Vec3& x) const {
  Vec3 s;
  evaluate(x.data(), 1, s.data());
  return s;
}

void RbfInterpolant::wall_errors(const std::vector<Vec3>& d, std::vector<double>& err) const {
  std::vector<double> s(3 * points_.size());
  evaluate(points_.data()->data(), long(points_.size()), s.data());
  err.resize(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i)
    err[i] = dist({s[3 * i], s[3 * i + 1], s[3 * i + 2]}, d[i]);
}

void RbfInterpolant::set_centres(const std::vector<int>& centres) {
  std::fill(is_centre_.begin(), is_centre_.end(), 0);
  centres_.clear();
  for (int c : centres) {
    if (c < 0 || c >= int(points_.size()) || is_centre_[c])
      throw InputError("RBF deformation: restored centre " + std::to_string(c) +
                       " is not a distinct wall node (0.." + std::to_string(points_.size() - 1) +
                       ")");
    centres_.push_back(c);
    is_centre_[c] = 1;
  }
}

RbfFitStats RbfInterpolant::fit(const std::vector<Vec3>& d) {
  FLAPWING_ASSERT(d.size() == points_.size());
  RbfFitStats st;
  for (const Vec3& v : d) st.max_displacement = std::max(st.max_displacement, std::sqrt(dot(v, v)));
  const double tol = opt_.tolerance * st.max_displacement;
  if (centres_.empty()) {
    const auto big = std::max_element(
        d.begin(), d.end(), [](const Vec3& a, const Vec3& b) { return dot(a, a) < dot(b, b); });
    const int first = int(big - d.begin());
    centres_.push_back(first);
    is_centre_[first] = 1;
    st.reselected = true;
  }
  std::vector<double> err;
  std::vector<int> order(points_.size());
  for (;;) {
    solve(d);
    ++st.passes;
    wall_errors(d, err);
    st.max_error = *std::max_element(err.begin(), err.end());
    if (st.max_error <= tol) break;
    // Greedy step: add the worst nodes, a third of the current count at a time.
    std::iota(order.begin(), order.end(), 0);
    const int batch = 1 + int(centres_.size()) / 3;
    std::partial_sort(order.begin(), order.begin() + std::min<std::size_t>(order.size(), 4 * batch),
                      order.end(), [&](int a, int b) { return err[a] > err[b]; });
    int added = 0;
    for (int q = 0; q < int(order.size()) && added < batch && err[order[q]] > tol; ++q) {
      if (is_centre_[order[q]]) continue;
      centres_.push_back(order[q]);
      is_centre_[order[q]] = 1;
      ++added;
    }
    st.reselected = true;
    if (added == 0 || int(centres_.size()) > opt_.max_centres)
      throw RunError("RBF deformation: " + std::to_string(centres_.size()) +
                     " centres do not reach the tolerance " + std::to_string(opt_.tolerance) +
                     " (max wall error " + std::to_string(st.max_error) + " m)");
  }
  st.centres = int(centres_.size());
  return st;
}

}  // namespace flapwing::mesh

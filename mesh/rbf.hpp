#pragma once
// Radial basis function interpolation of wall displacements into the volume, after
// Rendall & Allen, "Efficient mesh motion using radial basis functions with data reduction
// algorithms", J. Comput. Phys. 228 (2009) 6231-6249:
//   s(x) = sum_c alpha_c phi(|x - x_c|),  phi = Wendland C2 with compact support R
// (Wendland 1995: phi(r) = (1 - r/R)^4 (4 r/R + 1) for r < R, else 0; positive definite in 3D),
// no polynomial term, so nodes farther than R from every centre do not move. The centres are
// a subset of the wall nodes chosen greedily: start from the node of largest displacement, then
// repeatedly add the nodes where the interpolation error is largest (1 + n/3 of them per pass
// for n centres, so the passes grow geometrically) until the error at every wall node is below
// tolerance * max |d|; the interpolation is exact at the centres (dense Cholesky solve).
//
// Symmetry plane (the root, y = 0): every centre has a mirror image; the in-plane components
// of the displacement use phi(|x - x_c|) + phi(|x - x~_c|) (even), the normal component
// phi(|x - x_c|) - phi(|x - x~_c|) (odd), so the normal displacement vanishes on the plane
// and the field is smooth across it.
#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace flapwing::mesh {

using Vec3 = std::array<double, 3>;

struct WendlandC2 {
  double radius = 1.0;
  double operator()(double r) const {
    const double q = r / radius;
    if (q >= 1.0) return 0.0;
    const double a = 1.0 - q, a2 = a * a;
    return a2 * a2 * (4.0 * q + 1.0);
  }
};

struct SymmetryPlane {
  Vec3 point{0.0, 0.0, 0.0};
  Vec3 normal{0.0, 1.0, 0.0};  // unit
};

struct RbfOptions {
  double support_radius = 0.5;  // R, m
  double tolerance = 1e-3;      // max wall error / max wall displacement
  int max_centres = 3000;
  std::optional<SymmetryPlane> symmetry;
};

struct RbfFitStats {
  int centres = 0;
  int passes = 0;          // greedy passes (linear solves) of this fit
  double max_error = 0.0;  // max over the wall nodes of |s(x_i) - d_i|
  double max_displacement = 0.0;
  bool reselected = false;  // centres were added in this fit
};

class RbfInterpolant {
 public:
  // `points`: the candidate centres (the wall nodes, without duplicates).
  RbfInterpolant(std::vector<Vec3> points, const RbfOptions& options);

  // Interpolates d[i] at points[i]. Keeps the current centres if the fit with them is within
  // tolerance, else adds centres greedily. Throws RunError if max_centres do not suffice.
  RbfFitStats fit(const std::vector<Vec3>& d);

  Vec3 evaluate(const Vec3& x) const;
  // n points, interleaved xyz, into out (interleaved), out = s(x).
  void evaluate(const double* xyz, long n, double* out) const;

  const std::vector<int>& centres() const { return centres_; }
  // Restores the centre set of an earlier run (checkpoint): the next fit starts from it, as the
  // uninterrupted run would. InputError for an index that is not a wall node.
  void set_centres(const std::vector<int>& centres);
  const std::vector<Vec3>& points() const { return points_; }
  const RbfOptions& options() const { return opt_; }

 private:
  // Cholesky factors of the even and odd systems of a centre set. The systems depend on the
  // centres alone (their reference positions), so the factors are kept until the set changes:
  // a fit whose centres suffice costs two triangular solves, not a factorisation (n^3 / 3).
  struct Factors;
  const Factors& factors();
  void solve(const std::vector<Vec3>& d);  // coefficients for the current centres
  void wall_errors(const std::vector<Vec3>& d, std::vector<double>& err) const;
  Vec3 mirror(const Vec3& x) const;

  std::vector<Vec3> points_;
  RbfOptions opt_;
  WendlandC2 phi_;
  std::vector<int> centres_;
  std::vector<char> is_centre_;
  std::shared_ptr<const Factors> factors_;  // of the centres they name, or null
  // Centre data, structure of arrays: positions, mirror images, coefficients.
  std::vector<double> cx_, cy_, cz_, mx_, my_, mz_;
  std::vector<double> ax_, ay_, az_, an_;  // even (in-plane) and odd (normal) coefficients
  Vec3 lo_{}, hi_{};                       // bounding box of centres and images, grown by R
};

}  // namespace flapwing::mesh

// Derived output fields (solver/output_fields.hpp) of analytic velocity fields on box grids.
// References: for a linear field u = u0 + A x the Green-Gauss gradient with two-cell face
// averages is exact on a uniform grid, so vorticity and Q must equal their analytic values to
// round-off: solid-body rotation u = Omega x r has vorticity 2 Omega and Q = |Omega|^2 (S = 0,
// |W|^2 = 2 |Omega|^2); the shear u = (g y, 0, 0) has vorticity (0, 0, -g) and Q = 0; the plane
// strain u = (a x, -a y, 0) has no vorticity and Q = -a^2 (Hunt, Wray & Moin 1988).
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "mesh/box_grid.hpp"
#include "mesh/metrics.hpp"
#include "solver/output_fields.hpp"
#include "tests/solver/random_states.hpp"

namespace flapwing::solver {
namespace {

using Field = std::function<Vec3(const Vec3&)>;

struct Result {
  std::vector<std::string> names;
  mesh::CellField out;
  mesh::BlockMetrics m;
};

// One-block box grid (uneven spacing per direction; axes optionally permuted and flipped), the
// state p, T uniform and u = f(x) in every cell and in the first ghost layer.
Result evaluate(const Field& f, const OutputScales& scales, bool permuted) {
  mesh::BoxGridSpec spec;
  spec.lo = {-0.3, 0.1, -0.5};
  spec.hi = {0.5, 0.4, 0.7};
  spec.cells = {6, 5, 7};
  if (permuted) spec.orientation = [](int, int, int) { return mesh::Transform{{-2, 3, 1}}; };
  const mesh::MultiBlock zones = mesh::make_box_grid(spec);
  Result r;
  r.m = mesh::compute_metrics(zones.blocks[0]);
  const GasModel gas = test::gas_at(0.05);
  mesh::CellField q(r.m.cells, 5);
  const mesh::Ijk n = r.m.cells;
  for (int k = -1; k <= n[2]; ++k)
    for (int j = -1; j <= n[1]; ++j)
      for (int i = -1; i <= n[0]; ++i) {
        const int outside = (i < 0 || i >= n[0]) + (j < 0 || j >= n[1]) + (k < 0 || k >= n[2]);
        if (outside > 1) continue;  // edge and corner ghosts are not read
        const Vec3 x(r.m.centre(i, j, k, 0), r.m.centre(i, j, k, 1), r.m.centre(i, j, k, 2));
        const Vec3 u = f(x);
        double* c = q(i, j, k);
        c[kP] = gas.free_stream_pressure() + 0.25;  // C_p = 0.5
        c[kU] = u[0];
        c[kV] = u[1];
        c[kW] = u[2];
        c[kT] = 1.0;
      }
  OutputFieldSet set = OutputFieldSet::parse({"vorticity", "q_criterion", "pressure_coefficient"});
  r.names = output_field_names(set);
  r.out = mesh::CellField(n, int(r.names.size()), 0.0, 0);
  output_fields(gas, r.m, q.view(), set, scales, r.out.view());
  return r;
}

// Checks every interior cell: VorticityX/Y/Z, VorticitySpan, QCriterion, CoefPressure.
void check(const Result& r, const Vec3& w, double span_w, double qc) {
  REQUIRE(r.names == std::vector<std::string>{"VorticityX", "VorticityY", "VorticityZ",
                                              "VorticitySpan", "QCriterion", "CoefPressure"});
  const double tol = 1e-11 * std::max(1.0, w.norm() * w.norm() + std::abs(qc));
  for (int k = 0; k < r.m.cells[2]; ++k)
    for (int j = 0; j < r.m.cells[1]; ++j)
      for (int i = 0; i < r.m.cells[0]; ++i) {
        const double* o = r.out(i, j, k);
        for (int x = 0; x < 3; ++x) REQUIRE(std::abs(o[x] - w[x]) < tol);
        REQUIRE(std::abs(o[3] - span_w) < tol);
        REQUIRE(std::abs(o[4] - qc) < tol);
        REQUIRE(std::abs(o[5] - 0.5) < 1e-12);
      }
}

TEST_CASE("output fields: solid-body rotation has vorticity 2 Omega and Q = |Omega|^2",
          "[solver][output]") {
  const Vec3 omega(0.3, -0.7, 1.1), u0(1.0, 0.2, -0.1);
  const Field f = [&](const Vec3& x) -> Vec3 { return u0 + omega.cross(x); };
  for (bool permuted : {false, true}) {
    OutputScales sc;
    sc.rate = 3.0;  // U / L: vorticity scales with it, Q with its square
    sc.span = Vec3(0.0, 0.6, 0.8);
    const Result r = evaluate(f, sc, permuted);
    check(r, 2.0 * sc.rate * omega, 2.0 * sc.rate * omega.dot(sc.span),
          sc.rate * sc.rate * omega.squaredNorm());
  }
}

TEST_CASE("output fields: linear shear and plane strain", "[solver][output]") {
  const double g = 2.5, a = 1.5;
  OutputScales sc;  // rate 1, span +y
  const Result shear = evaluate(
      [&](const Vec3& x) -> Vec3 {
        return {g * x[1], 0.0, 0.0};
      },
      sc, true);
  check(shear, Vec3(0.0, 0.0, -g), 0.0, 0.0);
  const Result strain = evaluate(
      [&](const Vec3& x) -> Vec3 {
        return {a * x[0], -a * x[1], 0.0};
      },
      sc, false);
  check(strain, Vec3::Zero(), 0.0, -a * a);
  // Shear in the x-z plane: spanwise (y) vorticity du/dz.
  const Result xz = evaluate(
      [&](const Vec3& x) -> Vec3 {
        return {g * x[2], 0.0, 0.0};
      },
      sc, false);
  check(xz, Vec3(0.0, g, 0.0), g, 0.0);
}

TEST_CASE("output fields: Mach number and the names of output.fields", "[solver][output]") {
  const GasModel gas = test::gas_at(0.2);
  mesh::BoxGridSpec spec;
  spec.cells = {2, 2, 2};
  const mesh::BlockMetrics m = mesh::compute_metrics(mesh::make_box_grid(spec).blocks[0]);
  mesh::CellField q(m.cells, 5);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        double* c = q(i, j, k);
        c[kP] = gas.free_stream_pressure();
        c[kU] = 0.6;
        c[kV] = 0.0;
        c[kW] = 0.8;  // |u| = 1
        c[kT] = 4.0;  // c = sqrt(T) / M = 10: Mach 0.1
      }
  const OutputFieldSet set = OutputFieldSet::parse({"mach"});
  REQUIRE(output_field_names(set) == std::vector<std::string>{"Mach"});
  mesh::CellField out(m.cells, 1, 0.0, 0);
  output_fields(gas, m, q.view(), set, OutputScales{}, out.view());
  REQUIRE(std::abs(out(1, 1, 1, 0) - 0.1) < 1e-14);
  REQUIRE(OutputFieldSet::parse({}).empty());
  REQUIRE_THROWS_WITH(OutputFieldSet::parse({"vorticty"}),
                      Catch::Contains("output.fields") && Catch::Contains("vorticty"));
}

}  // namespace
}  // namespace flapwing::solver

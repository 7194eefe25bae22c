#include "solver/output_fields.hpp"

#include <cmath>

#include "mesh/error.hpp"
#include "solver/block_data.hpp"
#include "solver/residual.hpp"
#include "solver/surface_loads.hpp"

namespace flapwing::solver {

OutputFieldSet OutputFieldSet::parse(const std::vector<std::string>& words) {
  OutputFieldSet s;
  for (const std::string& w : words) {
    if (w == "vorticity")
      s.vorticity = true;
    else if (w == "q_criterion")
      s.q_criterion = true;
    else if (w == "pressure_coefficient")
      s.pressure_coefficient = true;
    else if (w == "mach")
      s.mach = true;
    else
      throw InputError("output.fields: unknown field '" + w +
                       "' (vorticity, q_criterion, pressure_coefficient, mach)");
  }
  return s;
}

std::vector<std::string> output_field_names(const OutputFieldSet& set) {
  std::vector<std::string> n;
  if (set.vorticity) n.insert(n.end(), {"VorticityX", "VorticityY", "VorticityZ", "VorticitySpan"});
  if (set.q_criterion) n.push_back("QCriterion");
  if (set.pressure_coefficient) n.push_back("CoefPressure");
  if (set.mach) n.push_back("Mach");
  return n;
}

void output_fields(const GasModel& gas, const mesh::BlockMetrics& m, const mesh::CellView& q,
                   const OutputFieldSet& set, const OutputScales& scales,
                   const mesh::CellView& out) {
  const int nvar = int(output_field_names(set).size());
  FLAPWING_ASSERT(out.nvar == nvar && out.ni == m.cells[0] && out.nj == m.cells[1] &&
                  out.nk == m.cells[2]);
  const bool need_gradient = set.vorticity || set.q_criterion;
  mesh::CellField grad;
  if (need_gradient) {
    grad = mesh::CellField(m.cells, kNumGradients, 0.0, 0);
    cell_gradients(m, q, grad.view());
  }
  const double rate = scales.rate;
  for (int k = 0; k < m.cells[2]; ++k)
    for (int j = 0; j < m.cells[1]; ++j)
      for (int i = 0; i < m.cells[0]; ++i) {
        const double* p = q(i, j, k);
        double* o = out(i, j, k);
        int v = 0;
        if (need_gradient) {
          // G(a, b) = d u_a / d x_b: grad holds grad u, grad v, grad w (x, y, z each).
          const double* g = grad(i, j, k);
          auto G = [g](int a, int b) { return g[3 * a + b]; };
          const Vec3 w(G(2, 1) - G(1, 2), G(0, 2) - G(2, 0), G(1, 0) - G(0, 1));
          if (set.vorticity) {
            for (int x = 0; x < 3; ++x) o[v++] = rate * w[x];
            o[v++] = rate * w.dot(scales.span);
          }
          if (set.q_criterion) {
            // |W|^2 - |S|^2 = -sum_ab G(a,b) G(b,a)  (S, W the (anti)symmetric parts of G)
            double gg = 0.0;
            for (int a = 0; a < 3; ++a)
              for (int b = 0; b < 3; ++b) gg += G(a, b) * G(b, a);
            o[v++] = -0.5 * gg * rate * rate;
          }
        }
        if (set.pressure_coefficient) o[v++] = pressure_coefficient(gas, p[kP]);
        if (set.mach) {
          const double speed = std::sqrt(p[kU] * p[kU] + p[kV] * p[kV] + p[kW] * p[kW]);
          o[v++] = speed / sound_speed(gas, p[kT]);
        }
      }
}

}  // namespace flapwing::solver

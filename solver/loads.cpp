#include "solver/loads.hpp"

#include <Eigen/Geometry>

#include "solver/residual.hpp"
#include "solver/surface_loads.hpp"

namespace flapwing::solver {

std::vector<WallFaceLoad> wall_face_loads(const FlowSolver& flow, const mesh::Partition& part,
                                          const std::vector<mesh::BlockMetrics>& metrics) {
  const FlowConfig& cfg = flow.config();
  const double p_inf = cfg.gas.free_stream_pressure();
  std::vector<WallFaceLoad> out;
  for (std::size_t l = 0; l < part.local.size(); ++l) {
    const mesh::Block& b = part.pieces.blocks[part.local[l]];
    const mesh::BlockMetrics& m = metrics[l];
    const BlockFlow& bf = flow.blocks()[l];
    mesh::CellView q = const_cast<mesh::CellField&>(bf.q).view();
    mesh::CellView g = const_cast<mesh::CellField&>(bf.grad).view();
    for (std::size_t pi = 0; pi < b.patches.size(); ++pi) {
      const mesh::Patch& p = b.patches[pi];
      if (p.kind != mesh::BcKind::Wall) continue;
      const int d = mesh::face_dir(p.face);
      const bool hi = mesh::face_is_max(p.face);
      const int t0 = d == 0 ? 1 : 0, t1 = d == 2 ? 1 : 2;
      for (int c1 = p.range.lo[t1]; c1 < p.range.hi[t1]; ++c1)
        for (int c0 = p.range.lo[t0]; c0 < p.range.hi[t0]; ++c0) {
          mesh::Ijk f{0, 0, 0}, in{0, 0, 0};
          f[d] = hi ? b.cells[d] : 0;
          f[t0] = in[t0] = c0;
          f[t1] = in[t1] = c1;
          in[d] = hi ? b.cells[d] - 1 : 0;
          const long ci = q.cell(in[0], in[1], in[2]);
          const long cg = ci + (hi ? 1 : -1) * q.stride(d);
          const Vec3 S = (hi ? 1.0 : -1.0) * Eigen::Map<const Vec3>(m.face(d, f[0], f[1], f[2]));
          const Eigen::Map<const Vec5> qi(q.data + 5 * ci), qg(q.data + 5 * cg);
          WallFaceLoad w;
          w.zone = b.zone;
          w.zone_patch = p.zone_patch >= 0 ? p.zone_patch : int(pi);
          for (int c = 0; c < 3; ++c) w.zone_cell[c] = in[c] + b.zone_offset[c];
          w.area = S;
          const double* xc = m.centre.raw().data();
          w.centre =
              0.5 * (Eigen::Map<const Vec3>(xc + 3 * ci) + Eigen::Map<const Vec3>(xc + 3 * cg));
          w.pressure = pressure_force(0.5 * (qi[kP] + qg[kP]), p_inf, S);
          w.viscous = Vec3::Zero();
          if (cfg.viscous) {
            const PrimitiveGradient gr =
                hi ? face_gradient(m, q, g, ci, cg) : face_gradient(m, q, g, cg, ci);
            w.viscous = viscous_force(cfg.gas, 0.5 * (qi + qg), gr, S);
          }
          out.push_back(w);
        }
    }
  }
  return out;
}

Loads integrate_loads(const std::vector<WallFaceLoad>& faces, const Vec3& about,
                      const mesh::Comm& comm) {
  std::vector<double> s(9, 0.0);
  for (const WallFaceLoad& w : faces) {
    const Vec3 m = (w.centre - about).cross(w.pressure + w.viscous);
    for (int c = 0; c < 3; ++c) {
      s[c] += w.pressure[c];
      s[3 + c] += w.viscous[c];
      s[6 + c] += m[c];
    }
  }
  const std::vector<double> t = comm.sum_ordered(s);
  Loads l;
  l.pressure = Vec3(t[0], t[1], t[2]);
  l.viscous = Vec3(t[3], t[4], t[5]);
  l.moment = Vec3(t[6], t[7], t[8]);
  return l;
}

}  // namespace flapwing::solver

#pragma once
// Wall loads: pressure and skin friction integrated over the wall faces (Cho et al. 2016 sec.
// 2: "distributed loads are obtained by integrating the pressures and the skin friction over the
// surface grid points"). Per-face tractions with face centres feed the coupling; totals give the
// force and moment coefficients. Call after FlowSolver::residual() (ghosts and gradients fresh).
#include <vector>

#include "mesh/comm.hpp"
#include "mesh/metrics.hpp"
#include "mesh/partition.hpp"
#include "solver/flow_solver.hpp"

namespace flapwing::solver {

// Force of the fluid on the body through one wall face (non-dimensional: rho U^2 L^2).
struct WallFaceLoad {
  int zone = -1;                 // input zone of the face
  int zone_patch = -1;           // patch index in that zone
  mesh::Ijk zone_cell{0, 0, 0};  // the wall cell in zone indices (with zone and patch: a
                                 // key of the face independent of the partition)
  Vec3 centre;                   // face centre
  Vec3 area;                     // area vector out of the fluid (into the body)
  Vec3 pressure;                 // (p - p_inf) S
  Vec3 viscous;                  // -tau S
};

// Every wall face of the local pieces (faces of Wall patches), in a fixed order.
std::vector<WallFaceLoad> wall_face_loads(const FlowSolver& flow, const mesh::Partition& part,
                                          const std::vector<mesh::BlockMetrics>& metrics);

struct Loads {
  Vec3 pressure = Vec3::Zero(), viscous = Vec3::Zero();  // forces
  Vec3 moment = Vec3::Zero();                            // total moment about `about`
  Vec3 total() const { return pressure + viscous; }
};

// Global totals (ordered reduction, identical on every rank and for any rank count).
Loads integrate_loads(const std::vector<WallFaceLoad>& faces, const Vec3& about,
                      const mesh::Comm& comm);

}  // namespace flapwing::solver

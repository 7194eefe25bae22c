#pragma once
// The moving wing of a run (paper Fig. 1): the prescribed rigid motion of the grid and,
// for a flexible wing, the implicit partitioned coupling with the beam. Per physical step:
//   fluid pseudo-time iterations (all ranks) -> wall face forces gathered to rank 0 -> beam
//   HHT-alpha step with those loads (rank 0) -> interface residual and accelerator update ->
//   beam displacements broadcast -> wall nodes follow their beam sections -> RBF deformation
//   -> next sub-iteration, until the interface residual and the fluid residual are converged.
// The interface vector x holds, per beam node, the elastic displacement in the frame of the
// prescribed motion over the reference length and the elastic rotation vector
// (coupling/transfer.hpp); the accelerators (coupling/accelerator.hpp) act on it.
#include <Eigen/Dense>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <tuple>
#include <vector>

#include "coupling/accelerator.hpp"
#include "coupling/flow_setup.hpp"
#include "coupling/setup.hpp"
#include "coupling/transfer.hpp"
#include "coupling/wing_beam.hpp"
#include "io/checkpoint.hpp"
#include "mesh/zone_data.hpp"
#include "solver/flow_solver.hpp"
#include "solver/loads.hpp"

namespace flapwing::coupling {

struct CoupledStep {
  int subiterations = 0;
  int pseudo_iterations = 0;        // over all sub-iterations
  double interface_residual = 0.0;  // relative, last sub-iteration (0: rigid wing)
  double fluid_drop = 0.0;          // decades below the first fluid residual of the step
  double residual_first = 0.0, residual_last = 0.0;
  bool converged = false;
  solver::Loads loads;     // non-dimensional, about the loads.moment_centre
  double tip_z = 0.0;      // absolute vertical position of the wing tip (beam tip node), m
  double tip_twist = 0.0;  // elastic twist of the tip section about the beam axis, rad
};

class WingCoupling {
 public:
  WingCoupling(CaseSetup& setup, solver::FlowSolver& flow, const mesh::Comm& comm);
  WingCoupling(const WingCoupling&) = delete;
  WingCoupling& operator=(const WingCoupling&) = delete;

  bool moving() const { return moving_; }  // prescribed motion or a flexible wing
  bool flexible() const { return beam_ != nullptr; }
  // The last restore continued a rigid wing's checkpoint as a flexible wing.
  bool started_from_rigid() const { return started_from_rigid_; }
  // A fresh start at t0 (s): the grid is placed at t0, the beam moves rigidly with its root.
  void start(double t0);
  // One physical step t -> t + dt (s); the flow solver's time step was started by the caller.
  CoupledStep step(double t, double dt, std::ostream* log);

  // Beam line output (rank 0, flexible wings): legacy-VTK polyline <base>.beam_<step>.vtk with
  // displacement, rotation vector and warping, a file series ParaView opens. Returns the path.
  std::string write_beam(const std::string& base, long step, double t) const;

  // Checkpoints (collective): adds the grid levels (as gathers the writer calls zone by zone),
  // the beam and accelerator state; restores them.
  void save(io::Checkpoint& c, std::map<std::string, mesh::ZoneGather>& zone_fields) const;
  void restore(const io::Checkpoint& c, double dt);

 private:
  struct FaceKey {
    int zone, patch, i, j, k;
    auto tie() const { return std::tie(zone, patch, i, j, k); }
    bool operator<(const FaceKey& o) const { return tie() < o.tie(); }
  };
  // Stages the ALE grid at t + dt: rigid placement, or with the wall following the beam state
  // of interface vector x, whose configuration goes into beam_x, beam_R.
  void stage_grid(double t_new, double dt, const Eigen::VectorXd* x,
                  std::vector<beam::Vec3>* beam_x = nullptr,
                  std::vector<beam::Mat3>* beam_R = nullptr);
  Eigen::VectorXd gathered_beam_loads(const std::vector<solver::WallFaceLoad>& faces,
                                      const std::vector<beam::Vec3>& beam_x);
  beam::Vec3 reference_face_centre(const FaceKey& k) const;  // from the zones' coordinates
  void set_face_stations();  // rank 0: the station of every wall face of the zones
  // Tip position and elastic twist at time t (flexible: of the interface vector x).
  void set_tip(double t, const Eigen::VectorXd* x);

  CaseSetup& setup_;
  solver::FlowSolver& flow_;
  mesh::Comm comm_;
  StepOptions options_;                       // the settings of a step, read once
  double length_, force_scale_, time_scale_;  // reference length m, force N, time s
  bool moving_ = false;
  mesh::RigidMotion motion_;
  mesh::Vec3 tip_;  // structure.tip, m (body frame)
  mesh::MovingGrid* ale_ = nullptr;           // *setup_.grid, once it moves
  std::unique_ptr<WingBeam> beam_;            // every rank has the geometry; rank 0 solves
  std::unique_ptr<Accelerator> accelerator_;  // rank 0
  std::vector<beam::Vec3> wall_reference_;    // ale_->wall_points() as beam vectors
  std::vector<Station> wall_stations_;        // of the wall points
  std::map<FaceKey, Station> face_stations_;  // rank 0, of every wall face
  Eigen::VectorXd x_n_, x_nm1_;               // accepted interface vectors
  double tip_z_ = 0.0, tip_twist_ = 0.0;
  bool started_from_rigid_ = false;
};

}  // namespace flapwing::coupling

#pragma once
// Standalone beam runs (`flapwing-beam case.toml`): the TOML case schema (documented in
// beam/README.md), its validation (InputError naming the key) and the static, dynamic and
// modal drivers that write CSV histories and legacy-VTK polylines.
#include <ostream>
#include <string>
#include <vector>

#include "beam/hht.hpp"
#include "beam/section.hpp"
#include "beam/structure.hpp"

namespace flapwing::beam {

struct CaseSpec {
  std::string type;             // "static", "dynamic" or "modal"
  std::string output = "beam";  // path prefix of the output files
  Section section;
  Vec3 start = Vec3::Zero(), end = Vec3::Zero(), y_axis = Vec3(0.0, 1.0, 0.0);
  int elements = 0;
  struct Support {
    int node = 0;
    std::vector<int> dofs;
  };
  std::vector<Support> supports;
  struct Load {
    int node = 0;
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    double bimoment = 0.0;
  };
  std::vector<Load> loads;
  Vec3 distributed = Vec3::Zero();  // uniform load per unit length
  // static
  int load_steps = 10;
  // dynamic
  double dt = 0.0, end_time = 0.0, alpha = -0.05;
  int output_every = 1;
  MassModel mass = MassModel::corotated;  // analysis.mass (default "corotated")
  bool root_motion = false;
  bool floating_frame = false;  // root_motion.frame = "floating" (eq. 34) or "absolute"
  RootMotion motion;
  // modal
  int modes = 6;
};

// Parses and validates a case; `source` names the file in messages.
CaseSpec parse_case_text(const std::string& text, const std::string& source);
CaseSpec parse_case_file(const std::string& path);

Structure build_structure(const CaseSpec& c);
Eigen::VectorXd nodal_loads(const CaseSpec& c, const Structure& st);

// Runs the analysis and writes <output>_*.csv and <output>*.vtk; progress goes to log.
void run_case(const CaseSpec& c, std::ostream& log);

// Legacy VTK polyline of the deformed beam with displacement, rotation vector and warping.
void write_vtk(const std::string& path, const Structure& st, const BeamState& s,
               const std::string& title);

}  // namespace flapwing::beam

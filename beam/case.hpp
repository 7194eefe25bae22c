#pragma once
// Standalone beam runs (`flapwing-beam case.toml`): the TOML case schema (documented in
// beam/README.md), its validation (InputError naming the key) and the static, dynamic, modal
// and buckling drivers that write CSV histories and VTK files.
#include <ostream>
#include <string>
#include <vector>

#include "beam/hht.hpp"
#include "beam/section.hpp"
#include "beam/structure.hpp"
#include "beam/time_function.hpp"

namespace flapwing::beam {

struct CaseSpec {
  std::string type;             // "static", "dynamic", "modal" or "buckling"
  std::string output = "beam";  // path prefix of the output files
  Section section;              // the first section (of [section], else of [[sections]])
  std::vector<Section> sections;
  std::vector<std::string> section_names;  // "" for [section]
  // Geometry: nodes (members' joints merged) and elements with their section and y axis.
  std::vector<Vec3> nodes;
  struct Element {
    int n1 = 0, n2 = 0, section = 0;
    Vec3 y_axis = Vec3(0.0, 1.0, 0.0);
  };
  std::vector<Element> elements;
  Vec3 start = Vec3::Zero();  // node 0 (the default root-motion pivot)
  struct Support {
    int node = 0;
    std::vector<int> dofs;
  };
  std::vector<Support> supports;
  struct Load {
    int node = 0;
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    double bimoment = 0.0;
    TimeFunction function;  // dynamic: the load is f(t) times the amplitudes
  };
  std::vector<Load> loads;
  Vec3 distributed = Vec3::Zero();  // uniform load per unit length on every element
  TimeFunction distributed_function;
  // Prescribed motion of one DOF: value times the load factor (static) or f(t) (dynamic);
  // translations in length, rotations as components of the nodal rotation vector (rad),
  // warping amplitudes.
  struct Prescribed {
    int node = 0, dof = 0;
    double value = 0.0;
    TimeFunction function;
  };
  std::vector<Prescribed> prescribed;
  int monitor = -1;  // node of the load-displacement / tip columns (default the last node)
  // static
  std::string control = "load";  // "load", "displacement" or "arc_length"
  int load_steps = 10;           // load control: first and largest increment 1 / load_steps
  double min_increment = 1e-6;   // load control: step cutting stops below it
  int control_node = 0, control_dof = 0;  // displacement control: the driven DOF
  double control_value = 0.0;             // and its final displacement
  double arc_length = 0.0;                // arc length: first arc length
  int max_steps = 100;                    // arc length: step limit
  double max_load_factor = 1e300;
  double max_displacement = 1e300;  // of the monitor DOF
  int monitor_dof = 2;              // arc length stop criterion DOF of the monitor node
  int vtk_every = 0;                // VTK (.vtp) series with a .pvd index every k steps (0: none)
  // dynamic
  double dt = 0.0, end_time = 0.0, alpha = -0.05;
  int output_every = 1;
  MassModel mass = MassModel::corotated;                 // analysis.mass (default "corotated")
  double rayleigh_mass = 0.0, rayleigh_stiffness = 0.0;  // analysis.damping_mass / _stiffness
  bool root_motion = false;
  bool floating_frame = false;  // root_motion.frame = "floating" (eq. 34) or "absolute"
  RootMotion motion;
  // modal, buckling
  int modes = 6;
};

// Parses and validates a case; `source` names the file in messages.
CaseSpec parse_case_text(const std::string& text, const std::string& source);
CaseSpec parse_case_file(const std::string& path);

Structure build_structure(const CaseSpec& c);
// Nodal loads at time t (dynamic; the time functions applied) or of the load pattern (t < 0).
Eigen::VectorXd nodal_loads(const CaseSpec& c, const Structure& st, double t = -1.0);
// Number of steps of length dt to end_time: end_time / dt rounded when it is an integer to
// 1e-9 relative (dt and end_time written to 12 digits), else rounded up.
int step_count(double end_time, double dt);

// Runs the analysis and writes <output>_*.csv and <output>*.vtk; progress goes to log.
void run_case(const CaseSpec& c, std::ostream& log);

// Extra point array of write_vtk: `components` (1 or 3) values per node.
struct VtkPointArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

// Legacy VTK polyline of the deformed beam with displacement, rotation vector and warping, and
// the `extra` point arrays.
void write_vtk(const std::string& path, const Structure& st, const BeamState& s,
               const std::string& title, const std::vector<VtkPointArray>& extra = {});
// The same as VTK XML PolyData (.vtp), for series.
void write_vtp(const std::string& path, const Structure& st, const BeamState& s);
// ParaView collection (.pvd) of the files with their times (paths relative to the .pvd).
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& files);

}  // namespace flapwing::beam

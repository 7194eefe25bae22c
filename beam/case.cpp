#include "beam/case.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "beam/case_toml.hpp"
#include "beam/modal.hpp"
#include "beam/statics.hpp"
#include "mesh/error.hpp"

namespace flapwing::beam {

namespace {
using namespace case_toml;

Section parse_section(const toml::table& t, const std::string& n, const std::string& src) {
  const std::string shape = t["shape"].value_or(std::string("general"));
  std::set<std::string> keys = {"shape",  "E",      "G",  "nu", "rho", "rho_Ix",
                                "rho_Iy", "rho_Iz", "yc", "zc", "ys",  "zs"};
  if (n != "section") keys.insert("name");
  Section s;
  if (shape == "general") {
    keys.insert({"A", "Iy", "Iz", "J", "Iw", "Ip", "Irr"});
    check_keys(t, n, keys, src);
    const double zero = 0.0;
    s.A = get_double(t, "A", n, src);
    s.Iy = get_double(t, "Iy", n, src);
    s.Iz = get_double(t, "Iz", n, src);
    s.J = get_double(t, "J", n, src);
    s.Iw = get_double(t, "Iw", n, src, &zero);
    s.Ip = get_double(t, "Ip", n, src, &zero);
    s.Irr = get_double(t, "Irr", n, src, &zero);
  } else {
    auto dim = [&](const char* k) {
      const double v = get_double(t, k, n, src);
      if (!(v > 0.0)) fail(src, "'" + n + "." + std::string(k) + "' must be positive");
      return v;
    };
    if (shape == "rectangle") {
      keys.insert({"b", "t"});
      check_keys(t, n, keys, src);
      const double b = dim("b"), th = dim("t");
      if (th > b) fail(src, "'" + n + ".t' must not exceed '" + n + ".b' (thin rectangle)");
      s = thin_rectangle(b, th);
    } else if (shape == "naca") {
      keys.insert({"chord", "thickness"});
      check_keys(t, n, keys, src);
      const double tau = dim("thickness");
      if (tau >= 0.5) fail(src, "'" + n + ".thickness' is a ratio t/c below 0.5");
      s = naca00xx(dim("chord"), tau);
    } else if (shape == "i") {
      keys.insert({"h", "b", "tf", "tw"});
      check_keys(t, n, keys, src);
      s = i_section(dim("h"), dim("b"), dim("tf"), dim("tw"));
    } else if (shape == "box") {
      keys.insert({"h", "b", "tf", "tw"});
      check_keys(t, n, keys, src);
      s = thin_walled_box(dim("b"), dim("h"), dim("tf"), dim("tw"));
    } else {
      fail(src,
           "'" + n + ".shape' = '" + shape + "' is not one of general, rectangle, naca, i, box");
    }
  }
  if (!t.get("E")) fail(src, "missing material: key '" + n + ".E'");
  s.E = get_double(t, "E", n, src);
  if (t.get("G") && t.get("nu")) fail(src, "give either '" + n + ".G' or '" + n + ".nu', not both");
  if (t.get("G")) {
    s.G = get_double(t, "G", n, src);
  } else if (t.get("nu")) {
    const double nu = get_double(t, "nu", n, src);
    if (!(nu > -1.0 && nu < 0.5)) fail(src, "'" + n + ".nu' must lie in (-1, 0.5)");
    s.set_poisson(nu);
  } else {
    fail(src, "missing material: key '" + n + ".G' or '" + n + ".nu'");
  }
  const double zero = 0.0, neg = -1.0;
  s.rho = get_double(t, "rho", n, src, &zero);
  s.rho_Ix = get_double(t, "rho_Ix", n, src, &neg);
  s.rho_Iy = get_double(t, "rho_Iy", n, src, &neg);
  s.rho_Iz = get_double(t, "rho_Iz", n, src, &neg);
  s.yc = get_double(t, "yc", n, src, &zero);
  s.zc = get_double(t, "zc", n, src, &zero);
  s.ys = get_double(t, "ys", n, src, &zero);
  s.zs = get_double(t, "zs", n, src, &zero);
  try {
    s.validate(n + ".");
  } catch (const InputError& e) {
    fail(src, e.what());
  }
  return s;
}

std::vector<int> parse_dofs(const toml::node* n, const std::string& name, const std::string& src) {
  static const char* names[] = {"ux", "uy", "uz", "rx", "ry", "rz", "warp"};
  std::vector<int> dofs;
  if (n && n->value<std::string>() && *n->value<std::string>() == "all") {
    for (int d = 0; d < kNodeDofs; ++d) dofs.push_back(d);
    return dofs;
  }
  const toml::array* a = n ? n->as_array() : nullptr;
  if (!a) fail(src, "'" + name + ".dofs' must be \"all\" or an array of dof names");
  for (const auto& e : *a) {
    const auto s = e.value<std::string>();
    int found = -1;
    for (int d = 0; d < kNodeDofs; ++d)
      if (s && *s == names[d]) found = d;
    if (found < 0)
      fail(src, "'" + name + ".dofs' entry '" + (s ? *s : "?") +
                    "' is not one of ux, uy, uz, rx, ry, rz, warp");
    dofs.push_back(found);
  }
  return dofs;
}

int parse_dof(const toml::table& t, const std::string& key, const std::string& name,
              const std::string& src) {
  static const char* names[] = {"ux", "uy", "uz", "rx", "ry", "rz", "warp"};
  const std::string s = get_string(t, key, name, src, "");
  for (int d = 0; d < kNodeDofs; ++d)
    if (s == names[d]) return d;
  fail(src, "'" + name + "." + key + "' = '" + s + "' is not one of ux, uy, uz, rx, ry, rz, warp");
}

void parse_analysis(const toml::table& root, CaseSpec& c, const std::string& src) {
  const toml::table& a = get_table(root, "analysis", src);
  const auto type = a["type"].value<std::string>();
  if (!type) fail(src, "missing key 'analysis.type'");
  c.type = *type;
  c.output = a["output"].value_or(c.output);
  c.vtk_every = get_int(a, "vtk_every", "analysis", src, 0);
  if (c.vtk_every < 0) fail(src, "'analysis.vtk_every' must be 0 (none) or positive");
  if (c.type == "static") {
    check_keys(a, "analysis",
               {"type", "output", "load_steps", "control", "min_increment", "vtk_every"}, src);
    c.load_steps = get_int(a, "load_steps", "analysis", src, c.load_steps);
    if (c.load_steps < 1) fail(src, "'analysis.load_steps' must be at least 1");
    c.control = get_string(a, "control", "analysis", src, c.control);
    if (c.control != "load" && c.control != "displacement" && c.control != "arc_length")
      fail(src,
           "'analysis.control' = '" + c.control + "' is not one of load, displacement, arc_length");
    c.min_increment = get_double(a, "min_increment", "analysis", src, &c.min_increment);
    if (!(c.min_increment > 0.0)) fail(src, "'analysis.min_increment' must be positive");
  } else if (c.type == "dynamic") {
    check_keys(a, "analysis",
               {"type", "output", "dt", "end_time", "alpha", "output_every", "mass", "damping_mass",
                "damping_stiffness", "vtk_every"},
               src);
    const std::string mass = a["mass"].value_or(std::string("corotated"));
    if (mass != "consistent" && mass != "corotated" && mass != "constant")
      fail(src, "'analysis.mass' = '" + mass + "' is not one of consistent, corotated, constant");
    c.mass = parse_mass_model(mass, "analysis.mass");
    c.dt = get_double(a, "dt", "analysis", src);
    c.end_time = get_double(a, "end_time", "analysis", src);
    c.alpha = get_double(a, "alpha", "analysis", src, &c.alpha);
    c.output_every = get_int(a, "output_every", "analysis", src, 1);
    const double zero = 0.0;
    c.rayleigh_mass = get_double(a, "damping_mass", "analysis", src, &zero);
    c.rayleigh_stiffness = get_double(a, "damping_stiffness", "analysis", src, &zero);
    if (!(c.dt > 0.0)) fail(src, "'analysis.dt' must be positive");
    if (!(c.end_time > 0.0)) fail(src, "'analysis.end_time' must be positive");
    if (!(c.alpha >= -1.0 / 3.0 && c.alpha <= 0.0))
      fail(src, "'analysis.alpha' must lie in [-1/3, 0]");
    if (c.output_every < 1) fail(src, "'analysis.output_every' must be at least 1");
    if (c.rayleigh_mass < 0.0) fail(src, "'analysis.damping_mass' must not be negative");
    if (c.rayleigh_stiffness < 0.0) fail(src, "'analysis.damping_stiffness' must not be negative");
  } else if (c.type == "modal" || c.type == "buckling") {
    check_keys(a, "analysis", {"type", "output", "modes"}, src);
    c.modes = get_int(a, "modes", "analysis", src, c.modes);
    if (c.modes < 1) fail(src, "'analysis.modes' must be at least 1");
  } else {
    fail(src, "'analysis.type' = '" + c.type + "' is not one of static, dynamic, modal, buckling");
  }
}

void parse_sections(const toml::table& root, CaseSpec& c, const std::string& src) {
  if (const toml::node* n = root.get("section")) {
    if (!n->is_table()) fail(src, "'section' must be a table ([section])");
    c.sections.push_back(parse_section(*n->as_table(), "section", src));
    c.section_names.push_back("");
  }
  const auto list = table_array(root, "sections", src);
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string name = "sections[" + std::to_string(i) + "]";
    const std::string id = get_string(*list[i], "name", name, src, "");
    if (id.empty()) fail(src, "missing key '" + name + ".name'");
    for (const std::string& other : c.section_names)
      if (other == id) fail(src, "'" + name + ".name' = '" + id + "' is used twice");
    c.sections.push_back(parse_section(*list[i], name, src));
    c.section_names.push_back(id);
  }
  if (c.sections.empty()) fail(src, "missing table [section]");
  c.section = c.sections[0];
  if (c.type == "static" || c.type == "buckling") return;
  for (size_t i = 0; i < c.sections.size(); ++i) {
    const size_t k = c.section_names[0].empty() ? i - 1 : i;  // index in [[sections]]
    const std::string key =
        c.section_names[i].empty() ? "section" : "sections[" + std::to_string(k) + "]";
    if (!(c.sections[i].rho > 0.0))
      fail(src, "'" + key + ".rho' must be positive for a " + c.type + " analysis");
  }
}

void parse_loads(const toml::table& root, CaseSpec& c, const std::string& src) {
  const auto sup = table_array(root, "supports", src);
  for (size_t i = 0; i < sup.size(); ++i) {
    const std::string name = "supports[" + std::to_string(i) + "]";
    check_keys(*sup[i], name, {"node", "at", "dofs"}, src);
    const std::vector<int> dofs = parse_dofs(sup[i]->get("dofs"), name, src);
    if ((*sup[i])["node"].value<std::string>() == std::optional<std::string>("all")) {
      for (int n = 0; n < static_cast<int>(c.nodes.size()); ++n) c.supports.push_back({n, dofs});
      continue;  // node = "all": every node (e.g. the out-of-plane DOFs of a plane frame)
    }
    c.supports.push_back({node_of(*sup[i], name, src, c), dofs});
  }
  const bool dynamic = c.type == "dynamic";
  auto function = [&](const toml::table& t, const std::string& name) {
    if (t.get("time_function") && !dynamic)
      fail(src, "'" + name + ".time_function' is only valid in a dynamic analysis");
    return time_function(t, name, src);
  };
  const auto ld = table_array(root, "loads", src);
  for (size_t i = 0; i < ld.size(); ++i) {
    const std::string name = "loads[" + std::to_string(i) + "]";
    const toml::table& t = *ld[i];
    check_keys(t, name, {"node", "at", "force", "moment", "bimoment", "time_function"}, src);
    CaseSpec::Load l;
    l.node = node_of(t, name, src, c);
    const Vec3 zero = Vec3::Zero();
    const double z = 0.0;
    l.force = get_vec3(t, "force", name, src, &zero);
    l.moment = get_vec3(t, "moment", name, src, &zero);
    l.bimoment = get_double(t, "bimoment", name, src, &z);
    l.function = function(t, name);
    c.loads.push_back(l);
  }
  if (const toml::table* d = root["distributed_load"].as_table()) {
    check_keys(*d, "distributed_load", {"force", "time_function"}, src);
    c.distributed = get_vec3(*d, "force", "distributed_load", src);
    c.distributed_function = function(*d, "distributed_load");
  }
  const auto pr = table_array(root, "prescribed", src);
  for (size_t i = 0; i < pr.size(); ++i) {
    const std::string name = "prescribed[" + std::to_string(i) + "]";
    const toml::table& t = *pr[i];
    check_keys(t, name, {"node", "at", "dof", "value", "time_function"}, src);
    if (c.type == "modal" || c.type == "buckling" || (c.type == "static" && c.control != "load"))
      fail(src, "'" + name +
                    "': prescribed motions need a dynamic or load-controlled static "
                    "analysis");
    CaseSpec::Prescribed p;
    p.node = node_of(t, name, src, c);
    p.dof = parse_dof(t, "dof", name, src);
    p.value = get_double(t, "value", name, src);
    p.function = function(t, name);
    c.prescribed.push_back(p);
  }
  // A prescribed rotation sets the nodal rotation vector: the node's other rotations must be
  // held too (supports or prescribed).
  for (size_t i = 0; i < c.prescribed.size(); ++i) {
    const auto& p = c.prescribed[i];
    if (p.dof < 3 || p.dof > 5) continue;
    for (int d = 3; d < 6; ++d) {
      bool held = false;
      for (const auto& s : c.supports)
        held = held || (s.node == p.node && std::count(s.dofs.begin(), s.dofs.end(), d));
      for (const auto& q : c.prescribed) held = held || (q.node == p.node && q.dof == d);
      if (!held)
        fail(src, "'prescribed[" + std::to_string(i) +
                      "]': a prescribed rotation needs the other "
                      "rotations of node " +
                      std::to_string(p.node) + " supported or prescribed");
    }
  }
}

void parse_control(const toml::table& root, CaseSpec& c, const std::string& src) {
  if (const toml::table* m = root["monitor"].as_table()) {
    check_keys(*m, "monitor", {"node", "at"}, src);
    c.monitor = node_of(*m, "monitor", src, c);
  } else if (root.get("monitor")) {
    fail(src, "'monitor' must be a table ([monitor])");
  }
  if (c.monitor < 0) c.monitor = static_cast<int>(c.nodes.size()) - 1;
  const toml::table* t = root["control"].as_table();
  if (c.type != "static" || c.control == "load") {
    if (root.get("control"))
      fail(src,
           "[control] is only valid with analysis.control = \"displacement\" or "
           "\"arc_length\"");
    return;
  }
  if (!t) fail(src, "missing table [control] (analysis.control = \"" + c.control + "\")");
  if (c.control == "displacement") {
    check_keys(*t, "control", {"node", "at", "dof", "value"}, src);
    c.control_node = node_of(*t, "control", src, c);
    c.control_dof = parse_dof(*t, "dof", "control", src);
    c.control_value = get_double(*t, "value", "control", src);
    for (const auto& s : c.supports)
      if (s.node == c.control_node && std::count(s.dofs.begin(), s.dofs.end(), c.control_dof))
        fail(src, "'control.dof' is a supported DOF of node " + std::to_string(c.control_node));
    return;
  }
  check_keys(
      *t, "control",
      {"arc_length", "max_steps", "max_load_factor", "node", "at", "dof", "max_displacement"}, src);
  c.arc_length = get_double(*t, "arc_length", "control", src);
  if (!(c.arc_length > 0.0)) fail(src, "'control.arc_length' must be positive");
  c.max_steps = get_int(*t, "max_steps", "control", src, c.max_steps);
  if (c.max_steps < 1) fail(src, "'control.max_steps' must be at least 1");
  c.max_load_factor = get_double(*t, "max_load_factor", "control", src, &c.max_load_factor);
  if (t->get("max_displacement")) {
    c.control_node = node_of(*t, "control", src, c);
    c.control_dof = parse_dof(*t, "dof", "control", src);
    c.max_displacement = get_double(*t, "max_displacement", "control", src);
  } else {
    c.control_dof = -1;
  }
}

void parse_root_motion(const toml::table& root, CaseSpec& c, const std::string& src) {
  const toml::table* r = root["root_motion"].as_table();
  if (!r) return;
  if (c.type != "dynamic") fail(src, "'root_motion' is only valid for a dynamic analysis");
  check_keys(*r, "root_motion",
             {"plunge_amplitude", "pitch_amplitude_deg", "frequency", "plunge_direction",
              "pitch_axis", "pivot", "pitch_phase_deg", "frame"},
             src);
  const double z = 0.0;
  c.root_motion = true;
  c.motion.z0 = get_double(*r, "plunge_amplitude", "root_motion", src, &z);
  c.motion.theta0 = get_double(*r, "pitch_amplitude_deg", "root_motion", src, &z) * M_PI / 180;
  c.motion.phase_theta = get_double(*r, "pitch_phase_deg", "root_motion", src, &z) * M_PI / 180;
  c.motion.frequency = get_double(*r, "frequency", "root_motion", src);
  const std::string frame = (*r)["frame"].value_or(std::string("absolute"));
  if (frame != "absolute" && frame != "floating")
    fail(src, "'root_motion.frame' = '" + frame + "' is not one of absolute, floating");
  c.floating_frame = frame == "floating";
  if (!(c.motion.frequency > 0.0)) fail(src, "'root_motion.frequency' must be positive");
  c.motion.direction = get_vec3(*r, "plunge_direction", "root_motion", src, &c.motion.direction);
  c.motion.axis = get_vec3(*r, "pitch_axis", "root_motion", src, &c.motion.axis);
  c.motion.pivot = get_vec3(*r, "pivot", "root_motion", src, &c.start);
  if (!(c.motion.direction.norm() > 0.0) || !(c.motion.axis.norm() > 0.0))
    fail(src, "'root_motion.plunge_direction' and 'root_motion.pitch_axis' must be non-zero");
  if (c.floating_frame && !c.prescribed.empty())
    fail(src, "[[prescribed]] motions are not available with root_motion.frame = \"floating\"");
}
}  // namespace

CaseSpec parse_case_text(const std::string& text, const std::string& src) {
  toml::table root;
  try {
    root = toml::parse(text, src);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << e.description() << " at line " << e.source().begin.line;
    fail(src, m.str());
  }
  check_keys(root, "",
             {"analysis", "section", "sections", "mesh", "members", "supports", "loads",
              "distributed_load", "prescribed", "root_motion", "control", "monitor"},
             src);
  CaseSpec c;
  parse_analysis(root, c, src);
  parse_sections(root, c, src);
  parse_geometry(root, c, src);
  parse_loads(root, c, src);
  parse_control(root, c, src);
  parse_root_motion(root, c, src);
  if (c.supports.empty() && c.prescribed.empty() && !c.root_motion && c.type != "dynamic")
    fail(src, "no [[supports]]: a " + c.type + " analysis needs the structure supported");
  return c;
}

CaseSpec parse_case_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the case file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_case_text(ss.str(), path);
}

Structure build_structure(const CaseSpec& c) {
  Structure st;
  for (const Vec3& X : c.nodes) st.add_node(X);
  for (const auto& e : c.elements) st.add_element(e.n1, e.n2, c.sections[e.section], e.y_axis);
  for (const auto& s : c.supports)
    for (int d : s.dofs) st.fix(s.node, d);
  for (const auto& p : c.prescribed) st.fix(p.node, p.dof);
  return st;
}

Eigen::VectorXd nodal_loads(const CaseSpec& c, const Structure& st, double t) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  for (const auto& l : c.loads) {
    const double g = t < 0.0 ? 1.0 : l.function(t);
    f.segment<3>(kNodeDofs * l.node) += g * l.force;
    f.segment<3>(kNodeDofs * l.node + 3) += g * l.moment;
    f[kNodeDofs * l.node + 6] += g * l.bimoment;
  }
  if (c.distributed.norm() > 0.0) {
    const double g = t < 0.0 ? 1.0 : c.distributed_function(t);
    for (int e = 0; e < st.elements(); ++e) st.add_distributed_load(e, g * c.distributed, f);
  }
  return f;
}

int step_count(double end_time, double dt) {
  const double r = end_time / dt, n = std::round(r);
  if (n >= 1.0 && std::abs(r - n) <= 1e-9 * n) return static_cast<int>(n);
  return static_cast<int>(std::ceil(r));
}
}  // namespace flapwing::beam

#include "beam/case.hpp"

#include <toml++/toml.h>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "beam/modal.hpp"
#include "beam/statics.hpp"
#include "mesh/error.hpp"

namespace flapwing::beam {

namespace {
[[noreturn]] void fail(const std::string& source, const std::string& msg) {
  throw InputError(source + ": " + msg);
}

// Rejects keys outside `allowed` in table `t` (named `name` in messages).
void check_keys(const toml::table& t, const std::string& name, const std::set<std::string>& allowed,
                const std::string& src) {
  for (const auto& [k, v] : t) {
    (void)v;
    if (!allowed.count(std::string(k.str())))
      fail(src, "unknown key '" + (name.empty() ? "" : name + ".") + std::string(k.str()) + "'");
  }
}

double get_double(const toml::table& t, const std::string& key, const std::string& name,
                  const std::string& src, const double* fallback = nullptr) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (fallback) return *fallback;
    fail(src, "missing key '" + name + "." + key + "'");
  }
  const auto v = n->value<double>();
  if (!v || !std::isfinite(*v)) fail(src, "'" + name + "." + key + "' must be a number");
  return *v;
}

int get_int(const toml::table& t, const std::string& key, const std::string& name,
            const std::string& src, int fallback) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  const auto v = n->value<int64_t>();
  if (!v || !n->is_integer()) fail(src, "'" + name + "." + key + "' must be an integer");
  return static_cast<int>(*v);
}

Vec3 get_vec3(const toml::table& t, const std::string& key, const std::string& name,
              const std::string& src, const Vec3* fallback = nullptr) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (fallback) return *fallback;
    fail(src, "missing key '" + name + "." + key + "'");
  }
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3) fail(src, "'" + name + "." + key + "' must be an array of 3 numbers");
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    const auto x = (*a)[i].value<double>();
    if (!x) fail(src, "'" + name + "." + key + "' must be an array of 3 numbers");
    v[i] = *x;
  }
  return v;
}

const toml::table& get_table(const toml::table& root, const std::string& key,
                             const std::string& src) {
  const toml::node* n = root.get(key);
  if (!n || !n->is_table()) fail(src, "missing table [" + key + "]");
  return *n->as_table();
}

Section parse_section(const toml::table& t, const std::string& src) {
  const std::string shape = t["shape"].value_or(std::string("general"));
  std::set<std::string> keys = {"shape",  "E",      "G",  "nu", "rho", "rho_Ix",
                                "rho_Iy", "rho_Iz", "yc", "zc", "ys",  "zs"};
  Section s;
  const std::string n = "section";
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
      if (!(v > 0.0)) fail(src, "'section." + std::string(k) + "' must be positive");
      return v;
    };
    if (shape == "rectangle") {
      keys.insert({"b", "t"});
      check_keys(t, n, keys, src);
      const double b = dim("b"), th = dim("t");
      if (th > b) fail(src, "'section.t' must not exceed 'section.b' (thin rectangle)");
      s = thin_rectangle(b, th);
    } else if (shape == "naca") {
      keys.insert({"chord", "thickness"});
      check_keys(t, n, keys, src);
      const double tau = dim("thickness");
      if (tau >= 0.5) fail(src, "'section.thickness' is a ratio t/c below 0.5");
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
      fail(src, "'section.shape' = '" + shape + "' is not one of general, rectangle, naca, i, box");
    }
  }
  if (!t.get("E")) fail(src, "missing material: key 'section.E'");
  s.E = get_double(t, "E", n, src);
  if (t.get("G") && t.get("nu")) fail(src, "give either 'section.G' or 'section.nu', not both");
  if (t.get("G")) {
    s.G = get_double(t, "G", n, src);
  } else if (t.get("nu")) {
    const double nu = get_double(t, "nu", n, src);
    if (!(nu > -1.0 && nu < 0.5)) fail(src, "'section.nu' must lie in (-1, 0.5)");
    s.set_poisson(nu);
  } else {
    fail(src, "missing material: key 'section.G' or 'section.nu'");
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
    s.validate("section.");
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

int node_index(const toml::table& t, const std::string& name, const std::string& src, int nodes) {
  const int n = get_int(t, "node", name, src, -1000000);
  if (n == -1000000) fail(src, "missing key '" + name + ".node'");
  const int idx = n < 0 ? nodes + n : n;
  if (idx < 0 || idx >= nodes)
    fail(src, "'" + name + ".node' = " + std::to_string(n) + " is outside 0.." +
                  std::to_string(nodes - 1) + " (negative counts from the end)");
  return idx;
}

void parse_analysis(const toml::table& root, CaseSpec& c, const std::string& src) {
  const toml::table& a = get_table(root, "analysis", src);
  const auto type = a["type"].value<std::string>();
  if (!type) fail(src, "missing key 'analysis.type'");
  c.type = *type;
  c.output = a["output"].value_or(c.output);
  if (c.type == "static") {
    check_keys(a, "analysis", {"type", "output", "load_steps"}, src);
    c.load_steps = get_int(a, "load_steps", "analysis", src, c.load_steps);
    if (c.load_steps < 1) fail(src, "'analysis.load_steps' must be at least 1");
  } else if (c.type == "dynamic") {
    check_keys(a, "analysis", {"type", "output", "dt", "end_time", "alpha", "output_every", "mass"},
               src);
    const std::string mass = a["mass"].value_or(std::string("corotated"));
    if (mass != "consistent" && mass != "corotated" && mass != "constant")
      fail(src, "'analysis.mass' = '" + mass + "' is not one of consistent, corotated, constant");
    c.mass = parse_mass_model(mass, "analysis.mass");
    c.dt = get_double(a, "dt", "analysis", src);
    c.end_time = get_double(a, "end_time", "analysis", src);
    c.alpha = get_double(a, "alpha", "analysis", src, &c.alpha);
    c.output_every = get_int(a, "output_every", "analysis", src, 1);
    if (!(c.dt > 0.0)) fail(src, "'analysis.dt' must be positive");
    if (!(c.end_time > 0.0)) fail(src, "'analysis.end_time' must be positive");
    if (!(c.alpha >= -1.0 / 3.0 && c.alpha <= 0.0))
      fail(src, "'analysis.alpha' must lie in [-1/3, 0]");
    if (c.output_every < 1) fail(src, "'analysis.output_every' must be at least 1");
  } else if (c.type == "modal") {
    check_keys(a, "analysis", {"type", "output", "modes"}, src);
    c.modes = get_int(a, "modes", "analysis", src, c.modes);
    if (c.modes < 1) fail(src, "'analysis.modes' must be at least 1");
  } else {
    fail(src, "'analysis.type' = '" + c.type + "' is not one of static, dynamic, modal");
  }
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
  check_keys(
      root, "",
      {"analysis", "section", "mesh", "supports", "loads", "distributed_load", "root_motion"}, src);
  CaseSpec c;
  parse_analysis(root, c, src);
  c.section = parse_section(get_table(root, "section", src), src);
  if (c.type != "static" && !(c.section.rho > 0.0))
    fail(src, "'section.rho' must be positive for a " + c.type + " analysis");
  const toml::table& m = get_table(root, "mesh", src);
  check_keys(m, "mesh", {"start", "end", "elements", "y_axis"}, src);
  c.start = get_vec3(m, "start", "mesh", src);
  c.end = get_vec3(m, "end", "mesh", src);
  c.y_axis = get_vec3(m, "y_axis", "mesh", src, &c.y_axis);
  c.elements = get_int(m, "elements", "mesh", src, 0);
  if (c.elements < 1) fail(src, "'mesh.elements' must be at least 1");
  if (!((c.end - c.start).norm() > 0.0))
    fail(src, "'mesh.end' equals 'mesh.start': zero-length elements");
  if ((c.end - c.start).normalized().cross(c.y_axis).norm() < 1e-8)
    fail(src, "'mesh.y_axis' is parallel to the beam axis");
  const int nodes = c.elements + 1;
  if (const toml::array* sup = root["supports"].as_array()) {
    for (size_t i = 0; i < sup->size(); ++i) {
      const std::string name = "supports[" + std::to_string(i) + "]";
      const toml::table* t = (*sup)[i].as_table();
      if (!t) fail(src, "'" + name + "' must be a table ([[supports]])");
      check_keys(*t, name, {"node", "dofs"}, src);
      c.supports.push_back(
          {node_index(*t, name, src, nodes), parse_dofs(t->get("dofs"), name, src)});
    }
  } else if (root.get("supports")) {
    fail(src, "'supports' must be an array of tables ([[supports]])");
  }
  if (const toml::array* ld = root["loads"].as_array()) {
    for (size_t i = 0; i < ld->size(); ++i) {
      const std::string name = "loads[" + std::to_string(i) + "]";
      const toml::table* t = (*ld)[i].as_table();
      if (!t) fail(src, "'" + name + "' must be a table ([[loads]])");
      check_keys(*t, name, {"node", "force", "moment", "bimoment"}, src);
      CaseSpec::Load l;
      l.node = node_index(*t, name, src, nodes);
      const Vec3 zero = Vec3::Zero();
      const double z = 0.0;
      l.force = get_vec3(*t, "force", name, src, &zero);
      l.moment = get_vec3(*t, "moment", name, src, &zero);
      l.bimoment = get_double(*t, "bimoment", name, src, &z);
      c.loads.push_back(l);
    }
  } else if (root.get("loads")) {
    fail(src, "'loads' must be an array of tables ([[loads]])");
  }
  if (const toml::table* d = root["distributed_load"].as_table()) {
    check_keys(*d, "distributed_load", {"force"}, src);
    c.distributed = get_vec3(*d, "force", "distributed_load", src);
  }
  if (const toml::table* r = root["root_motion"].as_table()) {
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
  }
  if (c.supports.empty() && !c.root_motion && c.type != "dynamic")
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
  for (int i = 0; i <= c.elements; ++i)
    st.add_node(c.start + (c.end - c.start) * (double(i) / c.elements));
  for (int i = 0; i < c.elements; ++i) st.add_element(i, i + 1, c.section, c.y_axis);
  for (const auto& s : c.supports)
    for (int d : s.dofs) st.fix(s.node, d);
  return st;
}

Eigen::VectorXd nodal_loads(const CaseSpec& c, const Structure& st) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(st.dofs());
  for (const auto& l : c.loads) {
    f.segment<3>(kNodeDofs * l.node) += l.force;
    f.segment<3>(kNodeDofs * l.node + 3) += l.moment;
    f[kNodeDofs * l.node + 6] += l.bimoment;
  }
  if (c.distributed.norm() > 0.0)
    for (int e = 0; e < st.elements(); ++e) st.add_distributed_load(e, c.distributed, f);
  return f;
}

void write_vtk(const std::string& path, const Structure& st, const BeamState& s,
               const std::string& title) {
  std::ofstream o(path);
  if (!o) throw RunError("cannot write " + path);
  o.precision(10);
  const int n = st.nodes();
  o << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\n";
  o << "POINTS " << n << " double\n";
  for (const Vec3& x : s.x) o << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
  o << "LINES " << st.elements() << ' ' << 3 * st.elements() << '\n';
  for (int e = 0; e < st.elements(); ++e)
    o << "2 " << st.connectivity(e)[0] << ' ' << st.connectivity(e)[1] << '\n';
  o << "POINT_DATA " << n << "\nVECTORS displacement double\n";
  for (int i = 0; i < n; ++i) {
    const Vec3 u = s.x[i] - st.initial_position(i);
    o << u.x() << ' ' << u.y() << ' ' << u.z() << '\n';
  }
  o << "VECTORS rotation_vector double\n";
  for (int i = 0; i < n; ++i) {
    const Vec3 r = log_so3(s.R[i]);
    o << r.x() << ' ' << r.y() << ' ' << r.z() << '\n';
  }
  o << "SCALARS warping double 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < n; ++i) o << s.alpha[i] << '\n';
}
}  // namespace flapwing::beam

// flapwing-beam case geometry: [mesh] and [[members]] into nodes and elements (case.hpp).
#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include "beam/case.hpp"
#include "beam/case_toml.hpp"
#include "beam/rotation.hpp"
#include "mesh/error.hpp"

namespace flapwing::beam::case_toml {

namespace {
// One member segment: a straight line a -> b or an arc from a about `center` by `angle`
// around `normal`, with n elements graded by `grading` (last / first element length).
struct Segment {
  std::string name;  // for messages, e.g. "members[1]"
  Vec3 a = Vec3::Zero(), b = Vec3::Zero(), center = Vec3::Zero(), normal = Vec3::UnitZ();
  bool arc = false;
  double angle = 0.0, grading = 1.0;
  int n = 1, section = 0;
  Vec3 y_axis = Vec3(0.0, 1.0, 0.0);
  Vec3 point(double s) const {
    if (!arc) return a + s * (b - a);
    return center + exp_so3(s * angle * normal) * (a - center);
  }
};

// Fractions 0 = s_0 < ... < s_n = 1 with element lengths in geometric progression, the last
// `grading` times the first.
std::vector<double> graded(int n, double grading) {
  std::vector<double> s(n + 1);
  const double q = n > 1 ? std::pow(grading, 1.0 / (n - 1)) : 1.0;
  for (int k = 0; k <= n; ++k)
    s[k] =
        std::abs(q - 1.0) < 1e-14 ? double(k) / n : (std::pow(q, k) - 1.0) / (std::pow(q, n) - 1.0);
  return s;
}

int section_index(const toml::table& t, const std::string& name, const std::string& src,
                  const CaseSpec& c) {
  const std::string s = get_string(t, "section", name, src, "");
  for (size_t i = 0; i < c.section_names.size(); ++i)
    if (c.section_names[i] == s) return static_cast<int>(i);
  if (s.empty()) {
    if (c.sections.size() == 1) return 0;
    fail(src, "'" + name + ".section' is required: there is no [section] and several [[sections]]");
  }
  fail(src, "'" + name + ".section' = '" + s + "' is not the name of a [[sections]] entry");
}

// Nodes with coincident points merged (joints).
struct NodeSet {
  std::vector<Vec3>& nodes;
  double tol;
  int add(const Vec3& p) {
    for (size_t i = 0; i < nodes.size(); ++i)
      if ((nodes[i] - p).norm() <= tol) return static_cast<int>(i);
    nodes.push_back(p);
    return static_cast<int>(nodes.size()) - 1;
  }
};

void add_element(CaseSpec& c, int n1, int n2, int section, const Vec3& y, const std::string& name,
                 const std::string& src) {
  const Vec3 d = c.nodes[n2] - c.nodes[n1];
  if (n1 == n2 || !(d.norm() > 0.0)) fail(src, "'" + name + "': zero-length element");
  if (d.normalized().cross(y).norm() < 1e-8)
    fail(src, "'" + name + ".y_axis' is parallel to the element axis (nodes " + std::to_string(n1) +
                  ", " + std::to_string(n2) + ")");
  c.elements.push_back({n1, n2, section, y});
}

Segment straight_mesh(const toml::table& m, const std::string& src, const CaseSpec& c) {
  Segment g;
  g.name = "mesh";
  g.a = get_vec3(m, "start", "mesh", src);
  g.b = get_vec3(m, "end", "mesh", src);
  g.y_axis = get_vec3(m, "y_axis", "mesh", src, &g.y_axis);
  g.n = get_int(m, "elements", "mesh", src, 0);
  const double one = 1.0;
  g.grading = get_double(m, "grading", "mesh", src, &one);
  g.section = section_index(m, "mesh", src, c);
  if (g.n < 1) fail(src, "'mesh.elements' must be at least 1");
  if (!((g.b - g.a).norm() > 0.0))
    fail(src, "'mesh.end' equals 'mesh.start': zero-length elements");
  if ((g.b - g.a).normalized().cross(g.y_axis).norm() < 1e-8)
    fail(src, "'mesh.y_axis' is parallel to the beam axis");
  return g;
}

// The segments of member t: a polyline (`points`, `elements` per segment) or an arc.
std::vector<Segment> member_segments(const toml::table& t, const std::string& name,
                                     const std::string& src, const CaseSpec& c) {
  const std::string type = get_string(t, "type", name, src, "line");
  Segment g;
  g.name = name;
  g.n = get_int(t, "elements", name, src, 0);
  if (g.n < 1) fail(src, "'" + name + ".elements' must be at least 1");
  const double one = 1.0;
  g.grading = get_double(t, "grading", name, src, &one);
  if (!(g.grading > 0.0)) fail(src, "'" + name + ".grading' must be positive");
  g.section = section_index(t, name, src, c);
  std::vector<Segment> out;
  if (type == "line") {
    check_keys(t, name, {"type", "points", "elements", "grading", "section", "y_axis"}, src);
    g.y_axis = get_vec3(t, "y_axis", name, src, &g.y_axis);
    const toml::array* pts = t["points"].as_array();
    if (!pts || pts->size() < 2)
      fail(src, "'" + name + ".points' must be an array of 2 or more points");
    std::vector<Vec3> p;
    for (size_t i = 0; i < pts->size(); ++i)
      p.push_back(to_vec3((*pts)[i], name + ".points[" + std::to_string(i) + "]", src));
    for (size_t i = 0; i + 1 < p.size(); ++i) {
      Segment s = g;
      s.a = p[i];
      s.b = p[i + 1];
      if (!((s.b - s.a).norm() > 0.0))
        fail(src, "'" + name + ".points' " + std::to_string(i) + " and " + std::to_string(i + 1) +
                      " coincide: zero-length elements");
      out.push_back(s);
    }
  } else if (type == "arc") {
    check_keys(t, name,
               {"type", "start", "center", "angle_deg", "normal", "elements", "grading", "section",
                "y_axis"},
               src);
    g.arc = true;
    g.a = get_vec3(t, "start", name, src);
    g.center = get_vec3(t, "center", name, src);
    g.angle = get_double(t, "angle_deg", name, src) * M_PI / 180.0;
    g.normal = get_vec3(t, "normal", name, src);
    const double r = (g.a - g.center).norm();
    if (!(r > 0.0)) fail(src, "'" + name + ".start' equals '" + name + ".center'");
    if (!(g.normal.norm() > 0.0)) fail(src, "'" + name + ".normal' must be non-zero");
    g.normal.normalize();
    if (std::abs(g.normal.dot(g.a - g.center)) > 1e-9 * r)
      fail(src, "'" + name + ".normal' is not perpendicular to start - center");
    if (!(std::abs(g.angle) > 0.0) || std::abs(g.angle) > 2.0 * M_PI)
      fail(src, "'" + name + ".angle_deg' must be non-zero and at most 360 in magnitude");
    g.y_axis = get_vec3(t, "y_axis", name, src, &g.normal);
    out.push_back(g);
  } else {
    fail(src, "'" + name + ".type' = '" + type + "' is not one of line, arc");
  }
  return out;
}
}  // namespace

void parse_geometry(const toml::table& root, CaseSpec& c, const std::string& src) {
  std::vector<Segment> segs;
  std::vector<Vec3> explicit_nodes;
  std::vector<std::array<int, 2>> connectivity;
  std::vector<int> explicit_sections;
  Vec3 explicit_y(0.0, 1.0, 0.0);
  if (root.get("mesh") && !root["mesh"].as_table())
    fail(src, "'mesh' must be one table [mesh]; give several members as [[members]]");
  const toml::table* m = root["mesh"].as_table();
  const auto members = table_array(root, "members", src);
  if (!m && members.empty()) fail(src, "missing table [mesh] (or [[members]])");
  if (m && m->get("nodes")) {
    check_keys(*m, "mesh", {"nodes", "connectivity", "y_axis", "section", "element_sections"}, src);
    const toml::array* nodes = (*m)["nodes"].as_array();
    const toml::array* conn = (*m)["connectivity"].as_array();
    if (!nodes || nodes->size() < 2) fail(src, "'mesh.nodes' must be an array of 2 or more points");
    if (!conn || conn->empty()) fail(src, "'mesh.connectivity' must be an array of [n1, n2] pairs");
    for (size_t i = 0; i < nodes->size(); ++i)
      explicit_nodes.push_back(to_vec3((*nodes)[i], "mesh.nodes[" + std::to_string(i) + "]", src));
    const int sec = section_index(*m, "mesh", src, c);
    const toml::array* es = (*m)["element_sections"].as_array();
    if ((*m).get("element_sections") && (!es || es->size() != conn->size()))
      fail(src, "'mesh.element_sections' must be an array of one section name per element");
    for (size_t i = 0; i < conn->size(); ++i) {
      const std::string name = "mesh.connectivity[" + std::to_string(i) + "]";
      const toml::array* e = (*conn)[i].as_array();
      std::array<int, 2> ij{};
      for (int k = 0; k < 2; ++k) {
        const auto v = e && e->size() == 2 ? (*e)[k].value<int64_t>() : std::nullopt;
        if (!v) fail(src, "'" + name + "' must be a pair of node indices");
        if (*v < 0 || *v >= int64_t(explicit_nodes.size()))
          fail(src, "'" + name + "' node " + std::to_string(*v) + " is outside 0.." +
                        std::to_string(explicit_nodes.size() - 1));
        ij[k] = static_cast<int>(*v);
      }
      connectivity.push_back(ij);
      int s = sec;
      if (es) {
        toml::table one;
        one.insert("section", (*es)[i].value_or(std::string("?")));
        s = section_index(one, "mesh.element_sections[" + std::to_string(i) + "]", src, c);
      }
      explicit_sections.push_back(s);
    }
    explicit_y = get_vec3(*m, "y_axis", "mesh", src, &explicit_y);
  } else if (m) {
    check_keys(*m, "mesh", {"start", "end", "elements", "y_axis", "grading", "section"}, src);
    segs.push_back(straight_mesh(*m, src, c));
  }
  for (size_t i = 0; i < members.size(); ++i) {
    const auto s = member_segments(*members[i], "members[" + std::to_string(i) + "]", src, c);
    segs.insert(segs.end(), s.begin(), s.end());
  }
  // Joint tolerance relative to the size of the model.
  double size = 0.0;
  Vec3 ref = segs.empty() ? explicit_nodes[0] : segs[0].a;
  for (const Vec3& p : explicit_nodes) size = std::max(size, (p - ref).norm());
  for (const Segment& g : segs)
    size = std::max({size, (g.a - ref).norm(), (g.b - ref).norm(),
                     (g.center - ref).norm() + (g.a - g.center).norm()});
  NodeSet set{c.nodes, 1e-9 * std::max(size, 1e-300)};
  std::vector<int> map;
  for (const Vec3& p : explicit_nodes) map.push_back(set.add(p));
  for (size_t i = 0; i < connectivity.size(); ++i)
    add_element(c, map[connectivity[i][0]], map[connectivity[i][1]], explicit_sections[i],
                explicit_y, "mesh.connectivity[" + std::to_string(i) + "]", src);
  for (const Segment& g : segs) {
    const std::vector<double> s = graded(g.n, g.grading);
    int prev = set.add(g.point(0.0));
    for (int k = 1; k <= g.n; ++k) {
      const int next = set.add(g.point(s[k]));
      add_element(c, prev, next, g.section, g.y_axis, g.name, src);
      prev = next;
    }
  }
  c.start = c.nodes[0];
}

int node_of(const toml::table& t, const std::string& name, const std::string& src,
            const CaseSpec& c) {
  const int nodes = static_cast<int>(c.nodes.size());
  if (t.get("node") && t.get("at"))
    fail(src, "give either '" + name + ".node' or '" + name + ".at'");
  if (t.get("at")) {
    const Vec3 p = get_vec3(t, "at", name, src);
    double size = 0.0, best = 1e300;
    int k = 0;
    for (int i = 0; i < nodes; ++i) {
      size = std::max(size, (c.nodes[i] - c.nodes[0]).norm());
      if ((c.nodes[i] - p).norm() < best) {
        best = (c.nodes[i] - p).norm();
        k = i;
      }
    }
    if (best > 1e-6 * std::max(size, 1e-300)) {
      std::ostringstream m;
      m << "'" << name << ".at' = (" << p.x() << ", " << p.y() << ", " << p.z()
        << ") is not a node (the nearest, node " << k << ", is " << best << " away)";
      fail(src, m.str());
    }
    return k;
  }
  const int n = get_int(t, "node", name, src, -1000000);
  if (n == -1000000) fail(src, "missing key '" + name + ".node' (or '" + name + ".at')");
  const int idx = n < 0 ? nodes + n : n;
  if (idx < 0 || idx >= nodes)
    fail(src, "'" + name + ".node' = " + std::to_string(n) + " is outside 0.." +
                  std::to_string(nodes - 1) + " (negative counts from the end)");
  return idx;
}

TimeFunction time_function(const toml::table& t, const std::string& name, const std::string& src) {
  TimeFunction f;
  const toml::node* n = t.get("time_function");
  if (!n) return f;
  const std::string key = name + ".time_function";
  const toml::table* tf = n->as_table();
  if (!tf) fail(src, "'" + key + "' must be a table, e.g. { type = \"ramp\", duration = 0.1 }");
  const std::string type = get_string(*tf, "type", key, src, "");
  const double zero = 0.0;
  f.start = get_double(*tf, "start", key, src, &zero);
  if (type == "constant") {
    check_keys(*tf, key, {"type"}, src);
  } else if (type == "ramp" || type == "pulse") {
    check_keys(*tf, key, {"type", "start", "duration"}, src);
    f.kind = type == "ramp" ? TimeFunction::Kind::ramp : TimeFunction::Kind::pulse;
    f.duration = get_double(*tf, "duration", key, src);
  } else if (type == "sine") {
    check_keys(*tf, key, {"type", "start", "frequency", "phase_deg"}, src);
    f.kind = TimeFunction::Kind::sine;
    f.frequency = get_double(*tf, "frequency", key, src);
    f.phase = get_double(*tf, "phase_deg", key, src, &zero) * M_PI / 180.0;
  } else if (type == "table") {
    check_keys(*tf, key, {"type", "times", "values"}, src);
    f.kind = TimeFunction::Kind::table;
    f.times = get_doubles(*tf, "times", key, src);
    f.values = get_doubles(*tf, "values", key, src);
  } else {
    fail(src,
         "'" + key + ".type' = '" + type + "' is not one of constant, ramp, pulse, sine, table");
  }
  try {
    f.validate(key);
  } catch (const InputError& e) {
    fail(src, e.what());
  }
  return f;
}

}  // namespace flapwing::beam::case_toml

#include "tools/case_builder.hpp"

#include <filesystem>
#include <sstream>
#include <toml++/toml.h>

#include "io/cgns_case.hpp"
#include "io/settings.hpp"
#include "mesh/box_grid.hpp"
#include "mesh/deform_connect.hpp"
#include "mesh/error.hpp"

namespace flapwing::tools {

namespace {

struct Ctx {
  std::string source;
  std::string at(const std::string& key) const { return source + ": [grid] " + key; }
};

const toml::node& need(const toml::table& t, const std::string& key, const Ctx& c) {
  const toml::node* n = t.get(key);
  if (!n) throw InputError(c.at(key) + " is missing");
  return *n;
}

template <class T>
std::array<T, 3> triple(const toml::table& t, const std::string& key, std::array<T, 3> def,
                        const Ctx& c) {
  const toml::node* n = t.get(key);
  if (!n) return def;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3) throw InputError(c.at(key) + " must be an array of 3 numbers");
  std::array<T, 3> out;
  for (int i = 0; i < 3; ++i) {
    auto v = (*a)[i].value<T>();
    if (!v) throw InputError(c.at(key) + " must be an array of 3 numbers");
    out[i] = *v;
  }
  return out;
}

mesh::BcKind bc_kind(const std::string& s, const std::string& where) {
  if (s == "wall") return mesh::BcKind::Wall;
  if (s == "farfield") return mesh::BcKind::Farfield;
  if (s == "symmetry") return mesh::BcKind::Symmetry;
  if (s == "outlet") return mesh::BcKind::Outlet;
  if (s == "inlet") return mesh::BcKind::Inlet;
  throw InputError(where + " = \"" + s +
                   "\" is not a BC kind (wall, farfield, symmetry, outlet, inlet)");
}

mesh::Face face_from(const std::string& s, const std::string& where) {
  for (int f = 0; f < 6; ++f)
    if (s == mesh::face_name(static_cast<mesh::Face>(f))) return static_cast<mesh::Face>(f);
  throw InputError(where + " = \"" + s + "\" is not a face (imin, imax, jmin, jmax, kmin, kmax)");
}

// A BC given as "kind" (family named like the kind) or {kind = "...", family = "..."}.
mesh::Patch bc_entry(const toml::node& n, const std::string& where) {
  mesh::Patch p;
  if (auto s = n.value<std::string>()) {
    p.kind = bc_kind(*s, where);
    p.family = *s;
  } else if (const toml::table* t = n.as_table()) {
    const auto kind = (*t)["kind"].value<std::string>();
    if (!kind) throw InputError(where + ".kind is missing");
    p.kind = bc_kind(*kind, where + ".kind");
    p.family = (*t)["family"].value_or(*kind);
  } else {
    throw InputError(where + " must be a BC kind or a table {kind, family}");
  }
  p.name = p.family;
  return p;
}

mesh::MultiBlock box_grid(const toml::table& g, const Ctx& c) {
  mesh::BoxGridSpec s;
  s.lo = triple<double>(g, "lo", s.lo, c);
  s.hi = triple<double>(g, "hi", s.hi, c);
  s.cells = triple<int>(g, "cells", s.cells, c);
  s.blocks = triple<int>(g, "blocks", s.blocks, c);
  s.stretch = triple<double>(g, "stretch", s.stretch, c);
  for (int d = 0; d < 3; ++d) {
    if (s.cells[d] < 1) throw InputError(c.at("cells") + " must be positive");
    if (!(s.hi[d] > s.lo[d])) throw InputError(c.at("hi") + " must exceed [grid] lo");
    if (!(s.stretch[d] > 0.0)) throw InputError(c.at("stretch") + " must be positive");
  }
  const toml::table* bc = g["bc"].as_table();
  if (!bc) throw InputError(c.at("bc") + " is missing: give a BC for each of the six faces");
  for (auto&& [k, n] : *bc) {
    const std::string key(k.str());
    const mesh::Face f = face_from(key, c.at("bc"));
    const mesh::Patch p = bc_entry(n, c.at("bc." + key));
    s.bc[static_cast<int>(f)] = {p.kind, p.family};
  }
  for (int f = 0; f < 6; ++f)
    if (!bc->get(mesh::face_name(static_cast<mesh::Face>(f))))
      throw InputError(c.at("bc." + std::string(mesh::face_name(static_cast<mesh::Face>(f)))) +
                       " is missing");
  return mesh::make_box_grid(s);
}

// An existing CGNS grid; [[grid.patch]] entries add BCs the file lacks.
mesh::MultiBlock file_grid(const toml::table& g, const Ctx& c, const std::string& base_dir) {
  const auto path = need(g, "path", c).value<std::string>();
  if (!path) throw InputError(c.at("path") + " must be a string");
  std::filesystem::path p(*path);
  if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
  io::CaseFile f = io::read_case_unchecked(p.string());
  if (const toml::array* patches = g["patch"].as_array()) {
    int idx = 0;
    for (const toml::node& n : *patches) {
      const std::string w = c.at("patch[" + std::to_string(idx++) + "]");
      const toml::table* t = n.as_table();
      if (!t) throw InputError(w + " must be a table");
      const auto zone = (*t)["zone"].value<std::string>();
      if (!zone) throw InputError(w + ".zone is missing");
      mesh::Block* blk = nullptr;
      for (auto& b : f.grid.blocks)
        if (b.name == *zone) blk = &b;
      if (!blk) throw InputError(w + ".zone = \"" + *zone + "\" is not a zone of " + p.string());
      const auto face = (*t)["face"].value<std::string>();
      if (!face) throw InputError(w + ".face is missing");
      mesh::Patch patch = bc_entry(n, w);
      patch.face = face_from(*face, w + ".face");
      patch.range = {{0, 0, 0}, blk->cells};
      const int d = mesh::face_dir(patch.face);
      patch.range.lo[d] = patch.range.hi[d] = mesh::face_is_max(patch.face) ? blk->cells[d] : 0;
      patch.name = patch.family + "_" + *face;
      blk->patches.push_back(patch);
    }
  }
  // Grid generators' Plot3D exports carry no connectivity: find coincident faces (full-face
  // matches) that the file does not connect already.
  bool has_interfaces = false;
  for (const auto& b : f.grid.blocks) has_interfaces |= !b.interfaces.empty();
  const double tol = g["connect_tolerance"].value_or(1e-9);
  if (!(tol >= 0.0)) throw InputError(c.at("connect_tolerance") + " must be >= 0");
  if (!has_interfaces) mesh::connect_matching_faces(f.grid, tol);
  mesh::complete_interfaces(f.grid);
  mesh::validate_topology(f.grid, p.string());
  return f.grid;
}

}  // namespace

BuiltCase build_case(const std::string& toml_text, const std::string& source,
                     const std::string& base_dir, const std::vector<std::string>& overrides) {
  toml::table doc;
  try {
    doc = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << source << ":" << e.source().begin.line << ": invalid TOML: " << e.description();
    throw InputError(s.str());
  }
  const Ctx c{source};
  const toml::table* g = doc["grid"].as_table();
  if (!g) throw InputError(source + ": the [grid] table is missing");
  const auto gen = (*g)["generator"].value<std::string>();
  if (!gen) throw InputError(c.at("generator") + " is missing (box or file)");
  for (auto&& [k, n] : *g) {
    const std::string key(k.str());
    static const char* known[] = {"generator", "lo", "hi", "cells", "blocks", "stretch",
                                  "bc", "path", "patch", "connect_tolerance"};
    if (std::find(std::begin(known), std::end(known), key) == std::end(known))
      throw InputError(c.at(key) + ": unknown grid key");
  }
  BuiltCase out;
  if (*gen == "box") {
    out.grid = box_grid(*g, c);
  } else if (*gen == "file") {
    out.grid = file_grid(*g, c, base_dir);
  } else {
    throw InputError(c.at("generator") + " = \"" + *gen + "\" is not known (box or file)");
  }
  doc.erase("grid");
  std::ostringstream rest;
  rest << doc;
  out.settings_toml = io::Settings::parse(rest.str(), source, overrides).to_toml();
  return out;
}

}  // namespace flapwing::tools

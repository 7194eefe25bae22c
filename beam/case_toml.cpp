#include "beam/case_toml.hpp"

#include <cmath>

#include "mesh/error.hpp"

namespace flapwing::beam::case_toml {

void fail(const std::string& source, const std::string& msg) {
  throw InputError(source + ": " + msg);
}

void check_keys(const toml::table& t, const std::string& name, const std::set<std::string>& allowed,
                const std::string& src) {
  for (const auto& [k, v] : t) {
    (void)v;
    if (!allowed.count(std::string(k.str())))
      fail(src, "unknown key '" + (name.empty() ? "" : name + ".") + std::string(k.str()) + "'");
  }
}

namespace {
// The node of `key` in table `name`; nullptr when it is absent and may be (a fallback exists),
// an error naming the key when it is absent and may not.
const toml::node* find_key(const toml::table& t, const std::string& key, const std::string& name,
                           const std::string& src, bool optional) {
  const toml::node* n = t.get(key);
  if (!n && !optional) fail(src, "missing key '" + name + "." + key + "'");
  return n;
}
}  // namespace

double get_double(const toml::table& t, const std::string& key, const std::string& name,
                  const std::string& src, const double* fallback) {
  const toml::node* n = find_key(t, key, name, src, fallback != nullptr);
  if (!n) return *fallback;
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

Vec3 to_vec3(const toml::node& n, const std::string& name, const std::string& src) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) fail(src, "'" + name + "' must be an array of 3 numbers");
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    const auto x = (*a)[i].value<double>();
    if (!x || !std::isfinite(*x)) fail(src, "'" + name + "' must be an array of 3 numbers");
    v[i] = *x;
  }
  return v;
}

Vec3 get_vec3(const toml::table& t, const std::string& key, const std::string& name,
              const std::string& src, const Vec3* fallback) {
  const toml::node* n = find_key(t, key, name, src, fallback != nullptr);
  if (!n) return *fallback;
  return to_vec3(*n, name + "." + key, src);
}

std::vector<double> get_doubles(const toml::table& t, const std::string& key,
                                const std::string& name, const std::string& src) {
  const toml::node* n = t.get(key);
  if (!n) fail(src, "missing key '" + name + "." + key + "'");
  const toml::array* a = n->as_array();
  if (!a) fail(src, "'" + name + "." + key + "' must be an array of numbers");
  std::vector<double> v;
  for (const auto& e : *a) {
    const auto x = e.value<double>();
    if (!x || !std::isfinite(*x))
      fail(src, "'" + name + "." + key + "' must be an array of numbers");
    v.push_back(*x);
  }
  return v;
}

std::string get_string(const toml::table& t, const std::string& key, const std::string& name,
                       const std::string& src, const std::string& fallback) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  const auto v = n->value<std::string>();
  if (!v) fail(src, "'" + name + "." + key + "' must be a string");
  return *v;
}

const toml::table& get_table(const toml::table& root, const std::string& key,
                             const std::string& src) {
  const toml::node* n = root.get(key);
  if (!n || !n->is_table()) fail(src, "missing table [" + key + "]");
  return *n->as_table();
}

std::vector<const toml::table*> table_array(const toml::table& root, const std::string& key,
                                            const std::string& src) {
  std::vector<const toml::table*> out;
  const toml::node* n = root.get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(src, "'" + key + "' must be an array of tables ([[" + key + "]])");
  for (size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = (*a)[i].as_table();
    if (!t) fail(src, "'" + key + "[" + std::to_string(i) + "]' must be a table ([[" + key + "]])");
    out.push_back(t);
  }
  return out;
}

}  // namespace flapwing::beam::case_toml

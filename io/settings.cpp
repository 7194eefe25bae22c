#include "io/settings.hpp"

#include <algorithm>
#include <charconv>
#include <functional>
#include <cmath>
#include <map>
#include <sstream>
#include <toml++/toml.h>

#include "mesh/error.hpp"

namespace flapwing::io {

namespace {

const char* type_name(KeyType t) {
  switch (t) {
    case KeyType::Real: return "a number";
    case KeyType::Integer: return "an integer";
    case KeyType::Boolean: return "true or false";
    case KeyType::String: return "a string";
    case KeyType::Vec3: return "an array of 3 numbers";
    case KeyType::StringList: return "an array of strings";
    case KeyType::RealList: return "an array of numbers";
  }
  return "?";
}

const KeySpec* find_spec(std::string_view key) {
  for (const KeySpec& s : settings_schema())
    if (s.key == key) return &s;
  return nullptr;
}

// Edit distance for "did you mean" hints.
std::size_t distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return row[b.size()];
}

std::string unknown_key(const std::string& where, const std::string& key) {
  std::string best;
  std::size_t best_d = 4;
  for (const KeySpec& s : settings_schema()) {
    const std::size_t d = distance(key, s.key);
    if (d < best_d) {
      best_d = d;
      best = s.key;
    }
  }
  std::string msg = where + ": unknown setting '" + key + "'";
  if (!best.empty()) msg += " (did you mean '" + best + "'?)";
  return msg;
}

std::string format_real(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof(buf), x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      q += '\\';
      q += c;
    } else if (c == '\n') {
      q += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      q += buf;
    } else {
      q += c;
    }
  }
  return q + "\"";
}

std::string describe(const toml::node& n) {
  if (auto v = n.value_exact<std::string>()) return quote(*v);
  if (auto v = n.value_exact<bool>()) return *v ? "true" : "false";
  if (auto v = n.value_exact<std::int64_t>()) return std::to_string(*v);
  if (auto v = n.value_exact<double>()) return format_real(*v);
  if (n.is_array()) return "an array of " + std::to_string(n.as_array()->size());
  if (n.is_table()) return "a table";
  return "a date or time";
}

}  // namespace

// A converted value (the fields of Settings::Value that convert fills).
using Converted = SettingValue;

// Converts one TOML node to a checked value of `spec`; `where` prefixes every message.
static void convert(const toml::node& n, const KeySpec& spec, const std::string& where,
                    Converted& out) {
  double& number = out.number;
  bool& boolean = out.boolean;
  std::string& str = out.str;
  std::array<double, 3>& vec = out.vec;
  const std::string at = where + ": setting '" + spec.key + "'";
  auto bad_type = [&]() {
    std::ostringstream s;
    s << at << " must be " << type_name(spec.type) << ", got " << describe(n);
    return InputError(s.str());
  };
  auto check_range = [&](double x) {
    if (!(x >= spec.min && x <= spec.max)) {
      std::ostringstream s;
      s << at << " = " << format_real(x) << " is out of range [" << format_real(spec.min)
        << ", " << format_real(spec.max) << "]";
      throw InputError(s.str());
    }
  };
  auto check_choice = [&](const std::string& x) {
    if (!spec.choices.empty() &&
        std::find(spec.choices.begin(), spec.choices.end(), x) == spec.choices.end()) {
      std::string allowed;
      for (const auto& c : spec.choices) allowed += (allowed.empty() ? "" : ", ") + c;
      throw InputError(at + " = \"" + x + "\" is not one of: " + allowed);
    }
  };
  auto array_of = [&](const toml::node& node) -> const toml::array& {
    if (const toml::array* a = node.as_array()) return *a;
    throw bad_type();
  };
  switch (spec.type) {
    case KeyType::Real:
      if (auto v = n.value<double>(); v && (n.is_floating_point() || n.is_integer())) {
        number = *v;
        check_range(number);
        return;
      }
      throw bad_type();
    case KeyType::Integer:
      if (n.is_integer()) {
        number = double(*n.value<std::int64_t>());
        check_range(number);
        return;
      }
      throw bad_type();
    case KeyType::Boolean:
      if (n.is_boolean()) {
        boolean = *n.value<bool>();
        return;
      }
      throw bad_type();
    case KeyType::String:
      if (n.is_string()) {
        str = *n.value<std::string>();
        check_choice(str);
        return;
      }
      throw bad_type();
    case KeyType::Vec3:
      if (const toml::array* a = n.as_array(); a && a->size() == 3) {
        for (int i = 0; i < 3; ++i) {
          auto v = (*a)[i].value<double>();
          if (!v) throw bad_type();
          vec[i] = *v;
          check_range(vec[i]);
        }
        return;
      }
      throw bad_type();
    case KeyType::StringList:
      out.strs.clear();
      for (const toml::node& e : array_of(n)) {
        if (!e.is_string()) throw bad_type();
        out.strs.push_back(*e.value<std::string>());
        check_choice(out.strs.back());
      }
      return;
    case KeyType::RealList:
      out.list.clear();
      for (const toml::node& e : array_of(n)) {
        auto v = e.value<double>();
        if (!v || !(e.is_floating_point() || e.is_integer())) throw bad_type();
        out.list.push_back(*v);
        check_range(*v);
      }
      return;
  }
}

Settings Settings::parse(const std::string& toml_text, const std::string& source,
                         const std::vector<std::string>& overrides) {
  toml::table doc;
  try {
    doc = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << source << ":" << e.source().begin.line << ":" << e.source().begin.column
      << ": invalid TOML: " << e.description();
    throw InputError(s.str());
  }
  Settings out;
  for (const KeySpec& spec : settings_schema()) {
    Value v;
    v.key = spec.key;
    v.type = spec.type;
    const toml::table def = toml::parse("v = " + spec.def);
    convert(*def.get("v"), spec, "schema default", v);
    out.values_.push_back(v);
  }
  auto assign = [&](const std::string& key, const toml::node& n, const std::string& where) {
    const KeySpec* spec = find_spec(key);
    if (!spec) throw InputError(unknown_key(where, key));
    for (Value& v : out.values_)
      if (v.key == key) {
        Converted c = v;  // v changes only when the conversion succeeds
        convert(n, *spec, where, c);
        static_cast<SettingValue&>(v) = c;
      }
  };
  // Every leaf of the document must be a known key.
  std::function<void(const toml::table&, const std::string&)> walk =
      [&](const toml::table& t, const std::string& prefix) {
        for (auto&& [k, node] : t) {
          const std::string key = prefix + std::string(k.str());
          if (const toml::table* sub = node.as_table()) {
            bool is_section = false;
            for (const KeySpec& s : settings_schema())
              if (s.key.rfind(key + ".", 0) == 0) is_section = true;
            if (!is_section) throw InputError(unknown_key(source, key));
            walk(*sub, key + ".");
          } else {
            assign(key, node, source);
          }
        }
      };
  walk(doc, "");
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set " + o + ": expected section.key=value");
    const std::string key = o.substr(0, eq), value = o.substr(eq + 1);
    const KeySpec* spec = find_spec(key);
    if (!spec) throw InputError(unknown_key("--set " + o, key));
    toml::table t;
    try {
      t = toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
      if (spec->type == KeyType::StringList) {
        toml::array words;  // bare words separated by commas: "vorticity,mach"
        std::stringstream in(value);
        for (std::string w; std::getline(in, w, ',');) words.push_back(w);
        t.insert("v", words);
      } else if (spec->type == KeyType::String) {
        t.insert("v", value);  // a bare word for a string key
      } else {
        throw InputError("--set " + o + ": setting '" + key + "' must be " +
                         type_name(spec->type) + ", got '" + value + "'");
      }
    }
    assign(key, *t.get("v"), "--set " + o);
  }
  return out;
}

const Settings::Value& Settings::find(std::string_view key, KeyType type) const {
  for (const Value& v : values_)
    if (v.key == key) {
      FLAPWING_ASSERT(v.type == type);
      return v;
    }
  FLAPWING_ASSERT(!"setting not in the schema");
  return values_.front();
}

double Settings::real(std::string_view key) const { return find(key, KeyType::Real).number; }
long Settings::integer(std::string_view key) const {
  return long(find(key, KeyType::Integer).number);
}
bool Settings::flag(std::string_view key) const { return find(key, KeyType::Boolean).boolean; }
std::string Settings::text(std::string_view key) const { return find(key, KeyType::String).str; }
std::array<double, 3> Settings::vec3(std::string_view key) const {
  return find(key, KeyType::Vec3).vec;
}
std::vector<std::string> Settings::texts(std::string_view key) const {
  return find(key, KeyType::StringList).strs;
}
std::vector<double> Settings::reals(std::string_view key) const {
  return find(key, KeyType::RealList).list;
}

std::string Settings::to_toml() const {
  std::ostringstream s;
  std::string section;
  for (const Value& v : values_) {
    const auto dot = v.key.find('.');
    const std::string sec = v.key.substr(0, dot), name = v.key.substr(dot + 1);
    if (sec != section) {
      s << (section.empty() ? "" : "\n") << "[" << sec << "]\n";
      section = sec;
    }
    s << name << " = ";
    switch (v.type) {
      case KeyType::Real: s << format_real(v.number); break;
      case KeyType::Integer: s << static_cast<long long>(v.number); break;
      case KeyType::Boolean: s << (v.boolean ? "true" : "false"); break;
      case KeyType::String: s << quote(v.str); break;
      case KeyType::Vec3:
        s << "[" << format_real(v.vec[0]) << ", " << format_real(v.vec[1]) << ", "
          << format_real(v.vec[2]) << "]";
        break;
      case KeyType::StringList:
        s << "[";
        for (std::size_t i = 0; i < v.strs.size(); ++i) s << (i ? ", " : "") << quote(v.strs[i]);
        s << "]";
        break;
      case KeyType::RealList:
        s << "[";
        for (std::size_t i = 0; i < v.list.size(); ++i)
          s << (i ? ", " : "") << format_real(v.list[i]);
        s << "]";
        break;
    }
    s << "\n";
  }
  return s.str();
}

std::string Settings::schema_markdown() {
  std::ostringstream s;
  s << "| key | type | default | range / choices | meaning |\n|---|---|---|---|---|\n";
  for (const KeySpec& k : settings_schema()) {
    std::string range;
    if (!k.choices.empty()) {
      for (const auto& c : k.choices) range += (range.empty() ? "" : ", ") + c;
    } else if (k.type == KeyType::Real || k.type == KeyType::Integer || k.type == KeyType::Vec3 ||
               k.type == KeyType::RealList) {
      std::ostringstream r;
      r << "[" << format_real(k.min) << ", " << format_real(k.max) << "]";
      range = r.str();
    }
    s << "| `" << k.key << "` | " << type_name(k.type) << " | `" << k.def << "` | " << range
      << " | " << k.help << " |\n";
  }
  return s.str();
}

}  // namespace flapwing::io

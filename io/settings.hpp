#pragma once
// Case settings: a TOML document (stored in input.cgns as a Descriptor_t) checked against one
// schema. Unknown keys, wrong types and out-of-range values are InputErrors naming the key;
// absent keys take the schema default; the complete settings a run used are written back into
// its outputs (to_toml). Overrides "section.key=value" come from `flapwing --set`.
#include <array>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace flapwing::io {

// StringList: an array of strings, each one of `choices`; RealList: an array of numbers, each in
// [min, max] (both may be empty).
enum class KeyType { Real, Integer, Boolean, String, Vec3, StringList, RealList };

struct KeySpec {
  std::string key;  // "section.name"
  KeyType type;
  std::string def;  // default as a TOML value ("0.05", "true", "\"none\"", "[0, 0, 0]")
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  // allowed values of a String key (empty: any)
  std::string help;                  // one line, with the unit
};

// The schema of every setting flapwing knows (io/settings_schema.cpp).
const std::vector<KeySpec>& settings_schema();

// The value of one setting, in the field of its type.
struct SettingValue {
  double number = 0.0;
  bool boolean = false;
  std::string str;
  std::array<double, 3> vec{0, 0, 0};
  std::vector<std::string> strs;  // StringList
  std::vector<double> list;       // RealList
};

class Settings {
 public:
  // Parses `toml_text` (named `source` in messages), applies `overrides` ("a.b=value", the value
  // a TOML value or a bare word for string keys), validates and fills defaults.
  static Settings parse(const std::string& toml_text, const std::string& source,
                        const std::vector<std::string>& overrides = {});

  double real(std::string_view key) const;
  long integer(std::string_view key) const;
  bool flag(std::string_view key) const;
  std::string text(std::string_view key) const;
  std::array<double, 3> vec3(std::string_view key) const;
  std::vector<std::string> texts(std::string_view key) const;  // StringList
  std::vector<double> reals(std::string_view key) const;       // RealList

  // The full settings (every key of the schema with its value), as a TOML document.
  std::string to_toml() const;
  // Markdown table of the schema, for the README.
  static std::string schema_markdown();

 private:
  struct Value : SettingValue {
    std::string key;
    KeyType type;
  };
  const Value& find(std::string_view key, KeyType type) const;
  std::vector<Value> values_;  // schema order
};

}  // namespace flapwing::io

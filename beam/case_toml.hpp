#pragma once
// TOML access helpers of the flapwing-beam case reader (case.cpp, case_geometry.cpp): every
// failure is an InputError "<file>: <message naming the key>".
#include <toml++/toml.h>

#include <set>
#include <string>
#include <vector>

#include "beam/element_config.hpp"

namespace flapwing::beam::case_toml {

[[noreturn]] void fail(const std::string& source, const std::string& msg);
// Rejects keys outside `allowed` in table `t` (named `name` in messages).
void check_keys(const toml::table& t, const std::string& name, const std::set<std::string>& allowed,
                const std::string& src);
double get_double(const toml::table& t, const std::string& key, const std::string& name,
                  const std::string& src, const double* fallback = nullptr);
int get_int(const toml::table& t, const std::string& key, const std::string& name,
            const std::string& src, int fallback);
Vec3 get_vec3(const toml::table& t, const std::string& key, const std::string& name,
              const std::string& src, const Vec3* fallback = nullptr);
Vec3 to_vec3(const toml::node& n, const std::string& name, const std::string& src);
std::vector<double> get_doubles(const toml::table& t, const std::string& key,
                                const std::string& name, const std::string& src);
std::string get_string(const toml::table& t, const std::string& key, const std::string& name,
                       const std::string& src, const std::string& fallback);
const toml::table& get_table(const toml::table& root, const std::string& key,
                             const std::string& src);
// The tables of an array of tables `key` ([[key]]); empty if absent.
std::vector<const toml::table*> table_array(const toml::table& root, const std::string& key,
                                            const std::string& src);

}  // namespace flapwing::beam::case_toml

namespace flapwing::beam {
struct CaseSpec;
struct TimeFunction;
}  // namespace flapwing::beam

namespace flapwing::beam::case_toml {
// [mesh] (a straight member, or explicit nodes and connectivity) and [[members]] (polylines
// and arcs with element counts and grading); coincident points become shared joints. Needs
// c.sections / c.section_names.
void parse_geometry(const toml::table& root, CaseSpec& c, const std::string& src);
// The node of table t: `node` (index, negative from the end) or `at` (a position).
int node_of(const toml::table& t, const std::string& name, const std::string& src,
            const CaseSpec& c);
// Optional `time_function` inline table of t (constant when absent).
TimeFunction time_function(const toml::table& t, const std::string& name, const std::string& src);
}  // namespace flapwing::beam::case_toml

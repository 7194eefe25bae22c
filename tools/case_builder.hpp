#pragma once
// flapwing-case: builds input.cgns from a TOML description. The [grid] table says where the grid
// comes from (a generator, or an existing CGNS grid plus patches for its missing BCs); every
// other table is the case settings, checked against the schema and stored in the file.
#include <string>
#include <vector>

#include "mesh/block.hpp"

namespace flapwing::tools {

struct BuiltCase {
  mesh::MultiBlock grid;
  std::string settings_toml;  // complete, validated settings
};

// `source` names the TOML text in messages; `base_dir` resolves relative grid file paths.
BuiltCase build_case(const std::string& toml_text, const std::string& source,
                     const std::string& base_dir, const std::vector<std::string>& overrides);

}  // namespace flapwing::tools

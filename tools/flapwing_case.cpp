// flapwing-case: writes a flapwing case file (input.cgns) from a TOML description.
//   flapwing-case case.toml -o input.cgns [--set section.key=value]...
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "flapwing_version.hpp"
#include "io/cgns_case.hpp"
#include "mesh/error.hpp"
#include "tools/case_builder.hpp"

int main(int argc, char** argv) {
  CLI::App app{"flapwing-case " FLAPWING_VERSION
               ": build a flapwing case file (CGNS grid + BCs + settings) from TOML"};
  std::string input, output = "input.cgns";
  std::vector<std::string> overrides;
  app.add_option("description", input, "case description (TOML)")->required();
  app.add_option("-o,--output", output, "case file to write")->capture_default_str();
  app.add_option("--set", overrides, "override a setting: section.key=value (repeatable)");
  CLI11_PARSE(app, argc, argv);
  try {
    std::error_code ec;
    if (std::filesystem::equivalent(input, output, ec))
      throw flapwing::InputError(output + ": is the case description itself; choose another -o");
    std::ifstream f(input);
    if (!f) throw flapwing::InputError(input + ": cannot open the case description");
    std::stringstream text;
    text << f.rdbuf();
    const auto dir = std::filesystem::absolute(input).parent_path().string();
    const auto built = flapwing::tools::build_case(text.str(), input, dir, overrides);
    flapwing::io::write_case(output, built.grid, built.settings_toml);
    std::cout << "flapwing-case: wrote " << output << " (" << built.grid.blocks.size() << " zones, "
              << built.grid.num_cells() << " cells)\n";
  } catch (const flapwing::InputError& e) {
    std::cerr << "flapwing-case: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

// flapwing-beam: standalone static, dynamic, modal and buckling runs of the co-rotational beam.
#include <CLI/CLI.hpp>
#include <iostream>

#include "beam/case.hpp"
#include "mesh/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"flapwing-beam: co-rotational beam with warping (static, dynamic, modal, buckling)"};
  std::string path;
  std::string output;
  app.add_option("case", path, "case file (TOML, schema in beam/README.md)")->required();
  app.add_option("-o,--output", output, "output path prefix (overrides analysis.output)");
  CLI11_PARSE(app, argc, argv);
  try {
    flapwing::beam::CaseSpec c = flapwing::beam::parse_case_file(path);
    if (!output.empty()) c.output = output;
    flapwing::beam::run_case(c, std::cout);
  } catch (const flapwing::InputError& e) {
    std::cerr << "flapwing-beam: input error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "flapwing-beam: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

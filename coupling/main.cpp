// flapwing: fluid-structure interaction of flexible flapping wings.
//   mpirun -np 2 flapwing input.cgns [--restart FILE] [--set section.key=value]...
#include <CLI/CLI.hpp>
#include <iostream>

#include "coupling/run.hpp"
#include "flapwing_version.hpp"
#include "io/settings.hpp"

int main(int argc, char** argv) {
  flapwing::mesh::MpiSession mpi(argc, argv);
  const auto comm = flapwing::mesh::Comm::world();
  flapwing::coupling::RunOptions opt;
  CLI::App app{
      "flapwing " FLAPWING_VERSION
      ": fluid-structure interaction of flexible flapping wings.\n"
      "Runs the case stored in a CGNS file (grid, boundary conditions and the TOML settings)."};
  app.set_version_flag("--version", "flapwing " FLAPWING_VERSION);
  app.add_option("input", opt.input, "case file (CGNS/HDF5) written by flapwing-case")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--restart", opt.restart, "continue from this HDF5 checkpoint")
      ->check(CLI::ExistingFile);
  app.add_option("--set", opt.overrides, "override a setting: section.key=value (repeatable)");
  app.add_flag("--check", opt.check_only, "read and check the case, partition it, then stop");
  bool schema = false;
  app.add_flag("--list-settings", schema, "print every setting with its default and range");
  // --list-settings needs no input file.
  app.preparse_callback([&](std::size_t) {
    for (int i = 1; i < argc; ++i)
      if (std::string(argv[i]) == "--list-settings") app.get_option("input")->required(false);
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return comm.is_root() ? app.exit(e) : (e.get_exit_code());
  }
  if (schema) {
    if (comm.is_root()) std::cout << flapwing::io::Settings::schema_markdown();
    return 0;
  }
  return flapwing::coupling::run(opt, comm, std::cout);
}

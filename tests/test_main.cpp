// Catch2 main for flapwing tests: MPI is initialised around the session so that tests can use
// mesh::Comm. Under mpiexec every rank runs the same test cases; only rank 0 reports.
// --param NAME[=VALUE] (repeatable) sets the diagnosis parameters of tests/test_params.hpp.
#define CATCH_CONFIG_RUNNER
#include <mpi.h>

#include <catch2/catch.hpp>
#include <map>
#include <string>
#include <vector>

#include "tests/test_params.hpp"

namespace {
std::map<std::string, std::string>& params() {
  static std::map<std::string, std::string> p;
  return p;
}
}  // namespace

const char* flapwing::test::param(const char* name) {
  const auto it = params().find(name);
  return it == params().end() ? nullptr : it->second.c_str();
}

int main(int argc, char* argv[]) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  Catch::Session session;
  if (rank != 0) session.configData().reporterName = "compact";
  std::vector<std::string> given;  // NAME or NAME=VALUE
  session.cli(session.cli() | Catch::clara::Opt(given, "name[=value]")["--param"](
                                  "a diagnosis parameter (tests/test_params.hpp)"));
  int rc = session.applyCommandLine(argc, argv);
  for (const std::string& p : given) {
    const auto eq = p.find('=');
    params()[p.substr(0, eq)] = eq == std::string::npos ? "1" : p.substr(eq + 1);
  }
  if (rc == 0) rc = session.run();
  // A failure on any rank fails the test on every rank.
  int worst = 0;
  MPI_Allreduce(&rc, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return worst;
}

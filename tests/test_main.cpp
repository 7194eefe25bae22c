// Catch2 main for flapwing tests: MPI is initialised around the session so that tests can use
// mesh::Comm. Under mpiexec every rank runs the same test cases; only rank 0 reports.
#define CATCH_CONFIG_RUNNER
#include <mpi.h>

#include <catch2/catch.hpp>

int main(int argc, char* argv[]) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  Catch::Session session;
  if (rank != 0) session.configData().reporterName = "compact";
  int rc = session.applyCommandLine(argc, argv);
  if (rc == 0) rc = session.run();
  // A failure on any rank fails the test on every rank.
  int worst = 0;
  MPI_Allreduce(&rc, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return worst;
}

// Error agreement (mesh::together, Comm::agree): an error raised on one rank is thrown on every
// rank with that rank's message and kind; the lowest failing rank wins; no error, no throw.
#include <catch2/catch.hpp>

#include "mesh/comm.hpp"

using namespace flapwing;

TEST_CASE("an error on one rank is thrown on every rank with its message", "[mesh][mpi]") {
  const mesh::Comm comm = mesh::Comm::world();
  const int last = comm.size() - 1;
  CHECK_NOTHROW(mesh::together(comm, [] {}));
  try {
    mesh::together(comm, [&] {
      if (comm.rank() == last)
        throw InputError("file.csv: cannot write (rank " + std::to_string(last) + ")");
    });
    FAIL("no rank threw");
  } catch (const AgreedInputError& e) {
    CHECK(std::string(e.what()) == "file.csv: cannot write (rank " + std::to_string(last) + ")");
  }
  // Several failing ranks: the lowest one's message and kind, a RunError from anything else.
  try {
    mesh::together(comm, [&] {
      if (comm.rank() == 0) throw std::runtime_error("rank 0: beam diverged");
      throw InputError("every other rank");
    });
    FAIL("no rank threw");
  } catch (const AgreedRunError& e) {
    CHECK(std::string(e.what()) == "rank 0: beam diverged");
  }
  // on_root: only the root works; its error reaches all.
  int calls = 0;
  CHECK_THROWS_AS(mesh::on_root(comm,
                                [&] {
                                  ++calls;
                                  throw InputError("root only");
                                }),
                  AgreedInputError);
  CHECK(calls == (comm.is_root() ? 1 : 0));
  // An error agreed inside is passed through without a second agreement.
  CHECK_THROWS_AS(mesh::together(comm, [&] { mesh::on_root(comm, [] { throw RunError("x"); }); }),
                  AgreedRunError);
  // The computation's communicator is untouched: a collective still pairs up.
  CHECK(comm.sum(1L) == comm.size());
}

#pragma once
// Thin communication helpers: the only place (with halo.cpp) that calls MPI directly. Kernels
// never communicate; global reductions go through these functions.
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "mesh/error.hpp"

namespace flapwing::mesh {

// Initialises MPI for the lifetime of the object (the program's main).
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  [[noreturn]] static void abort(int code);  // ends every rank (after a message was printed)
};

class Comm {
 public:
  static Comm world();  // MPI_COMM_WORLD (MPI must be initialised)
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }
  void* handle() const { return comm_; }  // the MPI_Comm, for halo.cpp

  void barrier() const;
  double sum(double x) const;
  double max(double x) const;
  double min(double x) const;
  long sum(long x) const;
  long max(long x) const;
  int max(int x) const;
  // Element-wise sums of a vector (same length on every rank), in rank order on the root and
  // then broadcast, so the result is identical on all ranks and independent of MPI's algorithm.
  std::vector<double> sum_ordered(const std::vector<double>& x) const;

  // Sums of per-piece vectors in ascending piece order, whichever rank owns which piece: x holds
  // n values for each id in ids (this rank's pieces); the result (n values) is bitwise the same
  // for any rank count and identical on all ranks.
  std::vector<double> sum_by_piece(const std::vector<double>& x, const std::vector<int>& ids,
                                   int n) const;

  void broadcast(std::vector<double>& x, int root = 0) const;
  void broadcast(std::string& s, int root = 0) const;
  // Concatenation of every rank's vector on `root` (empty elsewhere); counts per rank returned.
  std::vector<double> gather(const std::vector<double>& x, std::vector<int>* counts,
                             int root = 0) const;

  // True on every rank if `failed` is true on any.
  bool any(bool failed) const;
  // Returns the message of the lowest failing rank on every rank ("" if none failed), so that
  // all ranks stop together with the same text.
  std::string first_message(const std::string& msg, bool failed) const;

  // Error agreement on a communicator of its own (it never pairs with a collective of the
  // computation). Every rank calls it at the same point; all get the kind and message of the
  // lowest failing rank (kind None: nobody failed). A failing rank waits at most
  // kAgreeSeconds for the others: when they do not come (they wait in a collective for this
  // rank, which left the computation elsewhere), it prints its message on stderr and ends
  // every rank with exit code 1 (MPI_Abort). So an error on one rank never hangs the run.
  enum class Failure { None = 0, Input = 1, Run = 2 };
  struct Outcome {
    Failure kind = Failure::None;
    std::string message;
  };
  static constexpr double kAgreeSeconds = 10.0;
  Outcome agree(const Outcome& mine) const;

 private:
  void* comm_ = nullptr;
  void* errors_ = nullptr;  // duplicate of comm_ for agree()
  int rank_ = 0;
  int size_ = 1;
};

// Runs `fn` (rank-local work: files, the beam on rank 0, ...) on this rank and agrees on its
// outcome: an exception on any rank is thrown on every rank, with the message of the lowest
// failing rank, as AgreedInputError (for an InputError) or AgreedRunError (anything else).
// Every rank must reach the call; `fn` must not communicate on `comm` unless it cannot fail
// before doing so.
template <class Fn>
void together(const Comm& comm, Fn&& fn) {
  Comm::Outcome mine;
  try {
    fn();
  } catch (const AgreedError&) {
    throw;  // agreed inside fn: every rank throws it already
  } catch (const InputError& e) {
    mine = {Comm::Failure::Input, e.what()};
  } catch (const std::exception& e) {
    mine = {Comm::Failure::Run, e.what()};
  }
  const Comm::Outcome all = comm.agree(mine);
  if (all.kind == Comm::Failure::Input) throw AgreedInputError(all.message);
  if (all.kind == Comm::Failure::Run) throw AgreedRunError(all.message);
}

// together() for work that only the root does (its output files, the beam).
template <class Fn>
void on_root(const Comm& comm, Fn&& fn) {
  together(comm, [&] {
    if (comm.is_root()) fn();
  });
}

}  // namespace flapwing::mesh

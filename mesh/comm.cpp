#include "mesh/comm.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <type_traits>
#include <utility>

#include "mesh/error.hpp"

namespace flapwing::mesh {

namespace {
MPI_Comm mpi(void* h) {
  return static_cast<MPI_Comm>(h);
}

// MPI_Allreduce of one value of type double, long or int with op.
template <class T>
T allreduce(void* comm, T x, MPI_Op op) {
  const MPI_Datatype type = std::is_same_v<T, double> ? MPI_DOUBLE
                            : std::is_same_v<T, long> ? MPI_LONG
                                                      : MPI_INT;
  T r;
  MPI_Allreduce(&x, &r, 1, type, op, mpi(comm));
  return r;
}
}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  MPI_Init(&argc, &argv);
}
MpiSession::~MpiSession() {
  MPI_Finalize();
}
void MpiSession::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();
}

Comm Comm::world() {
  int init = 0;
  MPI_Initialized(&init);
  FLAPWING_ASSERT(init);
  // The error channel: created once, collectively, by the first call (main, on every rank).
  static MPI_Comm errors = [] {
    MPI_Comm dup = MPI_COMM_NULL;
    MPI_Comm_dup(MPI_COMM_WORLD, &dup);
    return dup;
  }();
  Comm c;
  c.comm_ = static_cast<void*>(MPI_COMM_WORLD);
  c.errors_ = static_cast<void*>(errors);
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
  return c;
}

void Comm::barrier() const {
  MPI_Barrier(mpi(comm_));
}

double Comm::sum(double x) const {
  // Ordered: gather to root, add in rank order, broadcast (bitwise reproducible).
  std::vector<double> v{x};
  return sum_ordered(v)[0];
}
double Comm::max(double x) const {
  return allreduce(comm_, x, MPI_MAX);
}
double Comm::min(double x) const {
  return allreduce(comm_, x, MPI_MIN);
}
long Comm::sum(long x) const {
  return allreduce(comm_, x, MPI_SUM);
}
long Comm::max(long x) const {
  return allreduce(comm_, x, MPI_MAX);
}
int Comm::max(int x) const {
  return allreduce(comm_, x, MPI_MAX);
}

std::vector<double> Comm::sum_ordered(const std::vector<double>& x) const {
  const int n = static_cast<int>(x.size());
  std::vector<double> all;
  if (rank_ == 0) all.resize(std::size_t(n) * size_);
  MPI_Gather(x.data(), n, MPI_DOUBLE, all.data(), n, MPI_DOUBLE, 0, mpi(comm_));
  std::vector<double> r(n, 0.0);
  if (rank_ == 0)
    for (int p = 0; p < size_; ++p)
      for (int i = 0; i < n; ++i) r[i] += all[std::size_t(p) * n + i];
  MPI_Bcast(r.data(), n, MPI_DOUBLE, 0, mpi(comm_));
  return r;
}

void Comm::broadcast(std::vector<double>& x, int root) const {
  long n = static_cast<long>(x.size());
  MPI_Bcast(&n, 1, MPI_LONG, root, mpi(comm_));
  x.resize(n);
  MPI_Bcast(x.data(), static_cast<int>(n), MPI_DOUBLE, root, mpi(comm_));
}

void Comm::broadcast(std::string& s, int root) const {
  long n = static_cast<long>(s.size());
  MPI_Bcast(&n, 1, MPI_LONG, root, mpi(comm_));
  s.resize(n);
  MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, root, mpi(comm_));
}

std::vector<double> Comm::gather(const std::vector<double>& x, std::vector<int>* counts,
                                 int root) const {
  int n = static_cast<int>(x.size());
  std::vector<int> cnt(size_, 0), displ(size_, 0);
  MPI_Gather(&n, 1, MPI_INT, cnt.data(), 1, MPI_INT, root, mpi(comm_));
  std::vector<double> all;
  if (rank_ == root) {
    long total = 0;
    for (int p = 0; p < size_; ++p) {
      displ[p] = static_cast<int>(total);
      total += cnt[p];
    }
    all.resize(total);
  }
  MPI_Gatherv(x.data(), n, MPI_DOUBLE, all.data(), cnt.data(), displ.data(), MPI_DOUBLE, root,
              mpi(comm_));
  if (counts) *counts = cnt;
  return all;
}

std::vector<double> Comm::sum_by_piece(const std::vector<double>& x, const std::vector<int>& ids,
                                       int n) const {
  std::vector<double> packed;
  packed.reserve(ids.size() * (n + 1));
  for (std::size_t p = 0; p < ids.size(); ++p) {
    packed.push_back(double(ids[p]));
    packed.insert(packed.end(), x.begin() + long(p) * n, x.begin() + long(p + 1) * n);
  }
  const std::vector<double> all = gather(packed, nullptr);
  std::vector<double> r(n, 0.0);
  if (rank_ == 0) {
    std::vector<std::pair<int, std::size_t>> order;  // (piece id, offset of its values)
    for (std::size_t o = 0; o < all.size(); o += n + 1) order.emplace_back(int(all[o]), o + 1);
    std::sort(order.begin(), order.end());
    for (const auto& [id, o] : order)
      for (int i = 0; i < n; ++i) r[i] += all[o + i];
  }
  broadcast(r);
  return r;
}

bool Comm::any(bool failed) const {
  int f = failed ? 1 : 0, r = 0;
  MPI_Allreduce(&f, &r, 1, MPI_INT, MPI_MAX, mpi(comm_));
  return r != 0;
}

std::string Comm::first_message(const std::string& msg, bool failed) const {
  int me = failed ? rank_ : size_, first = 0;
  MPI_Allreduce(&me, &first, 1, MPI_INT, MPI_MIN, mpi(comm_));
  if (first == size_) return {};
  std::string s = (rank_ == first) ? msg : std::string();
  broadcast(s, first);
  return s;
}

Comm::Outcome Comm::agree(const Outcome& mine) const {
  const bool failed = mine.kind != Failure::None;
  // Lowest failing rank and its kind in one reduction: rank * 4 + kind (size * 4: none).
  int code = failed ? rank_ * 4 + int(mine.kind) : size_ * 4, first = 0;
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Iallreduce(&code, &first, 1, MPI_INT, MPI_MIN, mpi(errors_), &request);
  if (!failed) {
    MPI_Wait(&request, MPI_STATUS_IGNORE);
  } else {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(kAgreeSeconds);
    int done = 0;
    while (MPI_Test(&request, &done, MPI_STATUS_IGNORE) == MPI_SUCCESS && !done) {
      if (std::chrono::steady_clock::now() > deadline) {
        std::fprintf(stderr, "flapwing: %s%s\n(rank %d of %d; the other ranks did not stop)\n",
                     mine.kind == Failure::Input ? "error: " : "run stopped: ",
                     mine.message.c_str(), rank_, size_);
        std::fflush(stderr);
        MpiSession::abort(1);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  if (first == size_ * 4) return {};
  Outcome out{static_cast<Failure>(first % 4), rank_ == first / 4 ? mine.message : ""};
  long n = static_cast<long>(out.message.size());
  MPI_Bcast(&n, 1, MPI_LONG, first / 4, mpi(errors_));
  out.message.resize(n);
  MPI_Bcast(out.message.data(), static_cast<int>(n), MPI_CHAR, first / 4, mpi(errors_));
  return out;
}

}  // namespace flapwing::mesh

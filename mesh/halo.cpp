#include "mesh/halo.hpp"
#include "mesh/profile.hpp"

#include <mpi.h>

#include <algorithm>
#include <map>

namespace flapwing::mesh {

long cell_offset(const Ijk& cells, int i, int j, int k) {
  const long sj = cells[0] + 2 * kGhost;
  const long sk = sj * (cells[1] + 2 * kGhost);
  return (i + kGhost) + (j + kGhost) * sj + (k + kGhost) * sk;
}

HaloExchange::HaloExchange(const Partition& part, const Comm& comm) : comm_(comm) {
  const auto& blocks = part.pieces.blocks;
  std::vector<int> slot(blocks.size(), -1);
  for (int l = 0; l < int(part.local.size()); ++l) slot[part.local[l]] = l;
  const int me = comm.rank();
  std::map<int, Channel> chan;
  // Walk every piece in id order; both sides of a rank pair enumerate the same cells in the same
  // order, so packed buffers match without exchanging index lists.
  for (const Block& b : blocks) {
    const int recv_rank = part.owner[b.id];
    for (const Interface& itf : b.interfaces) {
      const int donor_rank = part.owner[itf.donor];
      if (recv_rank != me && donor_rank != me) continue;
      const Ijk& dc = blocks[itf.donor].cells;
      for_each_ghost(b.cells, itf, dc, [&](const Ijk& g, const Ijk& d) {
        const long gc = cell_offset(b.cells, g[0], g[1], g[2]);
        const long donor = cell_offset(dc, d[0], d[1], d[2]);
        if (recv_rank == me && donor_rank == me) {
          local_.push_back({slot[b.id], gc, slot[itf.donor], donor});
        } else if (recv_rank == me) {
          Channel& c = chan[donor_rank];
          c.rank = donor_rank;
          c.recv.emplace_back(slot[b.id], gc);
        } else {
          Channel& c = chan[recv_rank];
          c.rank = recv_rank;
          c.send.emplace_back(slot[itf.donor], donor);
        }
      });
    }
  }
  for (auto& [r, c] : chan) channels_.push_back(std::move(c));
}

long HaloExchange::ghost_cells() const {
  long n = long(local_.size());
  for (const Channel& c : channels_) n += long(c.recv.size());
  return n;
}

void HaloExchange::exchange(std::vector<CellField>& fields) const {
  std::vector<CellField*> p;
  for (auto& f : fields) p.push_back(&f);
  exchange(p);
}

void HaloExchange::exchange(std::vector<CellField*>& fields) const {
  if (fields.empty() && channels_.empty()) return;
  const ProfileScope scope(Phase::Halo);
  const int nv = fields.empty() ? 0 : fields[0]->nvar();
  for (auto* f : fields) FLAPWING_ASSERT(f->nvar() == nv);
  MPI_Comm mc = static_cast<MPI_Comm>(comm_.handle());
  const int nch = int(channels_.size());
  std::vector<std::vector<double>> sbuf(nch), rbuf(nch);
  std::vector<MPI_Request> req(2 * std::size_t(nch));
  for (int c = 0; c < nch; ++c) {
    rbuf[c].resize(channels_[c].recv.size() * nv);
    MPI_Irecv(rbuf[c].data(), int(rbuf[c].size()), MPI_DOUBLE, channels_[c].rank, 71, mc,
              &req[2 * c]);
  }
  for (int c = 0; c < nch; ++c) {
    auto& buf = sbuf[c];
    buf.resize(channels_[c].send.size() * nv);
    double* out = buf.data();
    for (const auto& [s, cell] : channels_[c].send) {
      const double* src = fields[s]->raw().data() + cell * nv;
      out = std::copy(src, src + nv, out);
    }
    MPI_Isend(buf.data(), int(buf.size()), MPI_DOUBLE, channels_[c].rank, 71, mc,
              &req[2 * c + 1]);
  }
  for (const Copy& c : local_) {
    const double* src = fields[c.donor_slot]->raw().data() + c.donor_cell * nv;
    std::copy(src, src + nv, fields[c.recv_slot]->raw().data() + c.recv_cell * nv);
  }
  MPI_Waitall(int(req.size()), req.data(), MPI_STATUSES_IGNORE);
  for (int c = 0; c < nch; ++c) {
    const double* in = rbuf[c].data();
    for (const auto& [s, cell] : channels_[c].recv) {
      std::copy(in, in + nv, fields[s]->raw().data() + cell * nv);
      in += nv;
    }
  }
}

}  // namespace flapwing::mesh

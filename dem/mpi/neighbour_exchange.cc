#include "dem/mpi/neighbour_exchange.h"

#include <stdexcept>

namespace beltsim::dem::mpi {

NeighbourExchange::NeighbourExchange(MPI_Comm comm, int lower_rank, int upper_rank)
    : comm_(comm), neighbour_{lower_rank, upper_rank}
{
}

void NeighbourExchange::exchange(const SideBuffers& send, SideBuffers& recv, bool sizes_known)
{
  const double start = MPI_Wtime();
  // Both sides at once, so that an exchange waits once.  A message's tag is the side it is sent
  // to, and a rank receives from its lower neighbour what that one sent up: on two periodic
  // ranks both neighbours are the same rank, and the tags keep its two messages apart.
  const auto swap = [&](const void* const out[2], const int out_count[2], void* const in[2],
                        const int in_count[2], MPI_Datatype type) {
    MPI_Request requests[4];
    for (Side s : {lower, upper}) {
      const Side opposite = s == lower ? upper : lower;
      MPI_Irecv(in[s], in_count[s], type, neighbour_[s], opposite, comm_, &requests[s]);
      MPI_Isend(out[s], out_count[s], type, neighbour_[s], s, comm_, &requests[2 + s]);
    }
    if (MPI_Waitall(4, requests, MPI_STATUSES_IGNORE) != MPI_SUCCESS)
      throw std::runtime_error("NeighbourExchange: MPI_Waitall failed");
  };
  if (!sizes_known) {
    long n_send[2] = {static_cast<long>(send[lower].size()), static_cast<long>(send[upper].size())},
         n_recv[2] = {0, 0};
    const void* out[2] = {&n_send[lower], &n_send[upper]};
    void* in[2] = {&n_recv[lower], &n_recv[upper]};
    const int one[2] = {1, 1};
    swap(out, one, in, one, MPI_LONG);
    for (Side s : {lower, upper})
      recv[s].resize(static_cast<std::size_t>(n_recv[s]));
  }
  const void* out[2] = {send[lower].data(), send[upper].data()};
  void* in[2] = {recv[lower].data(), recv[upper].data()};
  const int out_count[2] = {static_cast<int>(send[lower].size()),
                            static_cast<int>(send[upper].size())},
            in_count[2] = {static_cast<int>(recv[lower].size()),
                           static_cast<int>(recv[upper].size())};
  swap(out, out_count, in, in_count, MPI_DOUBLE);
  seconds_ += MPI_Wtime() - start;
}

void NeighbourExchange::allreduce(double* values, int n, MPI_Op op)
{
  const double start = MPI_Wtime();
  MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, op, comm_);
  seconds_ += MPI_Wtime() - start;
}

void NeighbourExchange::broadcast(double* values, int n, int root)
{
  const double start = MPI_Wtime();
  MPI_Bcast(values, n, MPI_DOUBLE, root, comm_);
  seconds_ += MPI_Wtime() - start;
}

} // namespace beltsim::dem::mpi

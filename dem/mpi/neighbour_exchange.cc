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
  // Two phases, each a shift along x: first everyone sends up and receives from below, then the
  // reverse.  On two periodic ranks both neighbours are the same rank, and the phases (tags)
  // keep its two messages apart.
  for (int phase = 0; phase < 2; ++phase) {
    const Side to = phase == 0 ? upper : lower, from = phase == 0 ? lower : upper;
    if (!sizes_known) {
      long n_send = static_cast<long>(send[to].size()), n_recv = 0;
      MPI_Sendrecv(&n_send, 1, MPI_LONG, neighbour_[to], 2 * phase, &n_recv, 1, MPI_LONG,
                   neighbour_[from], 2 * phase, comm_, MPI_STATUS_IGNORE);
      recv[from].resize(static_cast<std::size_t>(n_recv));
    }
    const int rc =
        MPI_Sendrecv(send[to].data(), static_cast<int>(send[to].size()), MPI_DOUBLE, neighbour_[to],
                     2 * phase + 1, recv[from].data(), static_cast<int>(recv[from].size()),
                     MPI_DOUBLE, neighbour_[from], 2 * phase + 1, comm_, MPI_STATUS_IGNORE);
    if (rc != MPI_SUCCESS)
      throw std::runtime_error("NeighbourExchange: MPI_Sendrecv failed");
  }
  seconds_ += MPI_Wtime() - start;
}

void NeighbourExchange::allreduce(double* values, int n, MPI_Op op)
{
  const double start = MPI_Wtime();
  MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, op, comm_);
  seconds_ += MPI_Wtime() - start;
}

} // namespace beltsim::dem::mpi

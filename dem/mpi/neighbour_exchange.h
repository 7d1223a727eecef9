#pragma once

#include <array>
#include <mpi.h>
#include <vector>

namespace beltsim::dem::mpi {

// The two neighbours of a slab along x.
enum Side : int
{
  lower = 0,
  upper = 1
};

using SideBuffers = std::array<std::vector<double>, 2>;

// Swaps buffers of doubles with the lower and upper neighbouring ranks of a slab (MPI_PROC_NULL
// where there is none), and books the time spent in MPI.  Every message is a run of doubles, so
// that one exchange serves particles, ghosts, forces and histories alike.
class NeighbourExchange
{
public:
  NeighbourExchange(MPI_Comm comm, int lower_rank, int upper_rank);

  // send[s] goes to the neighbour on side s, recv[s] comes from it.  With sizes_known the
  // receive buffers already have the sizes their senders send (a refresh of a built halo);
  // otherwise the sizes are exchanged first.
  void exchange(const SideBuffers& send, SideBuffers& recv, bool sizes_known = false);
  // Element-wise reductions over all ranks, booked like the exchanges.
  void allreduce(double* values, int n, MPI_Op op);
  // Rank `root`'s values to all ranks, booked likewise.
  void broadcast(double* values, int n, int root);

  MPI_Comm comm() const { return comm_; }
  int neighbour(Side s) const { return neighbour_[s]; }
  // Wall-clock seconds spent in MPI calls so far.
  double seconds() const { return seconds_; }

private:
  MPI_Comm comm_;
  std::array<int, 2> neighbour_;
  double seconds_ = 0.0;
};

} // namespace beltsim::dem::mpi

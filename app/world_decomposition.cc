#include "app/world_decomposition.h"

#include "dem/mpi/slab_decomposition.h"

namespace beltsim::app {
namespace {

// Moving the faces costs one reduction of 64 doubles per rank; every tenth rebuild follows a
// pour or a wave along the trough closely enough.
constexpr int balance_every_rebuilds = 10;

} // namespace

dem::MakeDecomposition world_decomposition(const RunContext& context)
{
  if (context.ranks <= 1)
    return {};
  return [](double x_lower, double x_upper, bool periodic) {
    return std::make_unique<dem::mpi::SlabDecomposition>(MPI_COMM_WORLD, x_lower, x_upper, periodic,
                                                         balance_every_rebuilds);
  };
}

} // namespace beltsim::app

#pragma once

#include "app/command.h"
#include "dem/system/domain_decomposition.h"

namespace beltsim::app {

// The DEM's slabs along x on MPI_COMM_WORLD (dem::mpi::SlabDecomposition) for a run on more
// than one rank; empty, i.e. the serial DEM unchanged, on one.
dem::MakeDecomposition world_decomposition(const RunContext& context);

} // namespace beltsim::app

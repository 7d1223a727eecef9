#pragma once
// What the DEM's MPI tests share: the world's size and rank, a slab decomposition of a scene,
// and a field of the owned particles gathered by id.

#include "dem/mpi/slab_decomposition.h"
#include "dem/system/dem_system.h"

#include <mpi.h>
#include <vector>

namespace beltsim::dem::test {

inline int world_size()
{
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

inline bool rank_zero()
{
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank == 0;
}

// `balance_every`: neighbour rebuilds between moves of the slab faces (0: equal slabs).
inline const mpi::SlabDecomposition& decompose(DemSystem& dem, double x_lower, double x_upper,
                                               int balance_every = 0,
                                               MPI_Comm comm = MPI_COMM_WORLD)
{
  dem.set_decomposition(std::make_unique<mpi::SlabDecomposition>(
      comm, x_lower, x_upper, dem.settings().periodic_x, balance_every));
  return static_cast<const mpi::SlabDecomposition&>(*dem.decomposition());
}

// A field of the owned particles gathered on every rank of `comm`, indexed by id (zero for
// absent ids).
inline std::vector<Vec3> gather_by_id(const DemSystem& dem, const std::vector<Vec3>& field,
                                      std::size_t n_ids, MPI_Comm comm = MPI_COMM_WORLD)
{
  std::vector<Vec3> out(n_ids, Vec3::Zero());
  for (std::size_t i = 0; i < dem.particles().n_owned(); ++i)
    out[dem.particles().id[i]] = field[i];
  MPI_Allreduce(MPI_IN_PLACE, out.data()->data(), static_cast<int>(3 * n_ids), MPI_DOUBLE, MPI_SUM,
                comm);
  return out;
}

} // namespace beltsim::dem::test

#pragma once

#include "dem/core/binary_archive.h"
#include "dem/core/vec3.h"
#include "dem/neighbour/verlet_list.h"
#include "dem/particles/particle_store.h"

#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace beltsim::dem {

// How a scene's particles are split over processes.  A DemSystem without one owns every particle
// (the serial run, unchanged).  The one implementation, dem::mpi::SlabDecomposition
// (dem/mpi/slab_decomposition.h), cuts the conveyor axis x into slabs, one per MPI rank; this
// interface keeps MPI out of the DEM core, which then builds and tests without an MPI runtime.
//
// All functions but rank(), ranks(), owns() and those of the restart state (write_state,
// read_state, split) are collective: every rank calls them, in the same order.
class DomainDecomposition
{
public:
  virtual ~DomainDecomposition() = default;

  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  // True if the particle at x (wrapped along x where periodic) belongs to this rank.
  virtual bool owns(const Vec3& x) const = 0;

  // Element-wise maximum and sum over the ranks, in place.
  virtual void max(std::span<double> values) const = 0;
  virtual void sum(std::span<double> values) const = 0;
  // Rank `root`'s values on every rank, in place: a result computed on one rank only (the
  // coupled span's serial FE belt) that all must act on alike.
  virtual void broadcast(std::span<double> values, int root) const = 0;

  // At a neighbour rebuild, with the periodic wrap done and no ghosts: hands the owned particles
  // outside this rank's slab to their new owners, with their wall-contact history and the pair
  // histories whose smaller id they carry (the rank owning a pair's smaller id computes it),
  // and takes in the arriving ones.
  virtual void migrate(ParticleStore& p, std::vector<VerletList::Entry>& pair_history) = 0;
  // Appends, as remote ghosts, the neighbouring ranks' particles within `halo` of this slab
  // (periodic images included).
  virtual void build_halo(ParticleStore& p, double halo) = 0;
  // Refreshes the remote ghosts' positions, velocities and spins from their owners.
  virtual void update_halo(ParticleStore& p) = 0;
  // Adds the remote ghosts' forces and torques to their owners on the other ranks.
  virtual void fold_halo_forces(ParticleStore& p) = 0;

  // Wall-clock seconds this rank has spent communicating so far.
  virtual double communication_seconds() const = 0;

  // Restart files (restart.h).  Every rank's `bytes`, in rank order, on rank 0; empty on the
  // others.
  virtual std::vector<std::string> gather(const std::string& bytes) const = 0;
  // What the decomposition adds to the particles' state (its faces and balancing counters),
  // the same on every rank; read_state() takes the state of as many ranks as this one.
  virtual void write_state(OutputArchive& out) const = 0;
  virtual void read_state(InputArchive& in) = 0;
  // On a restart from another rank count, where every rank sees every particle's x: faces that
  // give the ranks equal counts, each slab at least `halo` wide.
  virtual void split(std::span<const double> x, double halo) = 0;
};

// Thrown by every rank alike when the scene is too short along x for the rank count: a slab
// must be at least a halo wide.  Bad input (the CLI exits 2), as it names the usable maximum.
struct TooManyRanks : std::invalid_argument
{
  using std::invalid_argument::invalid_argument;
};

// How a scene that knows its extent along x gets a decomposition from the caller (the CLI
// passes dem::mpi::SlabDecomposition on MPI_COMM_WORLD); empty for a serial run.
using MakeDecomposition = std::function<std::unique_ptr<DomainDecomposition>(
    double x_lower, double x_upper, bool periodic)>;

} // namespace beltsim::dem

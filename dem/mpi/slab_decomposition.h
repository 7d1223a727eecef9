#pragma once

#include "dem/mpi/halo_exchange.h"
#include "dem/mpi/neighbour_exchange.h"
#include "dem/mpi/particle_migration.h"
#include "dem/system/domain_decomposition.h"

#include <mpi.h>
#include <string>
#include <vector>

namespace beltsim::dem::mpi {

// The DEM's domain decomposition on MPI: [x_lower, x_upper) cut into slabs along the conveyor
// axis, one per rank of `comm`, rank r holding [x_r, x_r+1); equal at first, and with
// balance_every > 0 moved every so many neighbour rebuilds to equal particle counts
// (slab_balance.h), never narrower than the halo of the rebuild before.  Particles below the first
// or above the last slab belong to the first or last rank; with periodic set, the last rank's
// upper neighbour is rank 0 and the halo between them carries the periodic images.  Walls are
// not split: every rank holds all of them.
class SlabDecomposition final : public DomainDecomposition
{
public:
  SlabDecomposition(MPI_Comm comm, double x_lower, double x_upper, bool periodic,
                    int balance_every = 0);

  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }
  bool owns(const Vec3& x) const override { return owner(x.x()) == rank_; }
  void max(std::span<double> values) const override;
  void sum(std::span<double> values) const override;
  void broadcast(std::span<double> values, int root) const override;
  void migrate(ParticleStore& p, std::vector<VerletList::Entry>& pair_history) override;
  void build_halo(ParticleStore& p, double halo) override;
  void update_halo(ParticleStore& p) override;
  void fold_halo_forces(ParticleStore& p) override;

  const std::vector<double>& faces() const { return bounds_; }
  double slab_lower() const { return bounds_[rank_]; }
  double slab_upper() const { return bounds_[rank_ + 1]; }
  // In MPI: exchanges and reductions.
  double communication_seconds() const override { return exchange_.seconds(); }
  // MPI_Gatherv of the bytes.
  std::vector<std::string> gather(const std::string& bytes) const override;
  // Faces, rebuild counter and halo width: the balancer then moves the faces at the same
  // rebuilds as the run that wrote them.
  void write_state(OutputArchive& out) const override;
  void read_state(InputArchive& in) override;
  void split(std::span<const double> x, double halo) override;

private:
  int owner(double x) const;
  // Moves the inner faces to equal particle counts; collective.
  void balance(const ParticleStore& p);
  // The particles at `x` in 64 equal bins per slab between the outer faces.
  std::vector<double> bin_counts(std::span<const double> x) const;
  // The side towards rank `to` (the shorter way round when periodic).
  Side side_towards(int to) const;

  int rank_ = 0, ranks_ = 1;
  bool periodic_;
  int balance_every_;
  long rebuilds_ = 0;
  double halo_width_ = 0.0;    // of the last build_halo
  std::vector<double> bounds_; // ranks_ + 1 slab faces
  // Reductions are logically const; the exchange books their time.
  mutable NeighbourExchange exchange_;
  ParticleMigration migration_;
  HaloExchange halo_;
};

} // namespace beltsim::dem::mpi

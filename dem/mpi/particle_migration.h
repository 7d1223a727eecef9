#pragma once

#include "dem/mpi/neighbour_exchange.h"
#include "dem/neighbour/verlet_list.h"
#include "dem/particles/particle_store.h"

#include <functional>

namespace beltsim::dem::mpi {

// One hop of particle migration between neighbouring slabs.  A leaving particle travels with
// everything the store keeps for it (force and torque included, as restart files do) and its
// wall-contact slots; the pair histories whose smaller id it carries travel with it, because the
// rank owning a pair's smaller id is the one that lists and computes the pair.
class ParticleMigration
{
public:
  // Side to send owned particle i to, or -1 to keep it.
  using Destination = std::function<int(const Vec3& x)>;

  // Sends and receives one hop; returns the number of particles this rank sent.
  std::size_t hop(ParticleStore& p, std::vector<VerletList::Entry>& pair_history,
                  const Destination& destination, NeighbourExchange& exchange);

private:
  SideBuffers out_, in_;
};

} // namespace beltsim::dem::mpi

#pragma once

#include "dem/mpi/neighbour_exchange.h"
#include "dem/particles/particle_store.h"

#include <array>
#include <cstddef>
#include <vector>

namespace beltsim::dem::mpi {

// The ghost halo of one slab: the neighbours' particles within the halo width of its faces,
// received as remote ghosts at a neighbour rebuild, refreshed every step, and their forces sent
// back to the owners.  The send lists stay fixed between rebuilds like the Verlet list, so a
// refresh and a fold move fixed-size runs in a fixed order: the same rank count gives the same
// sums, bit for bit.
class HaloExchange
{
public:
  // Sends the owned particles within `halo` of the slab [lower, upper) to the neighbour on that
  // side, their x displaced by shift[side] (the periodic wrap), and appends what arrives.
  void build(ParticleStore& p, double lower, double upper, double halo,
             const std::array<double, 2>& shift, NeighbourExchange& exchange);
  // Positions, velocities and spins from the owners into the ghosts.
  void update(ParticleStore& p, NeighbourExchange& exchange);
  // Ghost forces and torques added to their owners, in send-list order.
  void fold(ParticleStore& p, NeighbourExchange& exchange);

  // Owned particles sent to the neighbours at the last build.
  std::size_t sent() const { return send_[lower].size() + send_[upper].size(); }

private:
  void pack_motion(const ParticleStore& p);

  std::array<std::vector<std::size_t>, 2> send_;
  std::array<double, 2> shift_{};
  std::array<std::size_t, 2> recv_begin_{}, recv_count_{};
  SideBuffers out_, in_;
};

} // namespace beltsim::dem::mpi

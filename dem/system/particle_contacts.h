#pragma once

#include "dem/neighbour/verlet_list.h"
#include "dem/system/contact_law.h"
#include "dem/system/force_buffers.h"

#include <cstddef>
#include <vector>

namespace beltsim::dem {

// Scratch space of the particle-contact loop, kept between steps so that no step allocates.
struct ParticleContactWorkspace
{
  ForceBuffers buffers;
};

// Particle-particle contact forces over the half Verlet list: sets p.force and p.torque to them
// (ghost slots included; fold them afterwards).  Updates the pair histories and returns the
// number of touching pairs.
std::size_t compute_particle_contacts(const ContactLaw& law, ParticleStore& p, VerletList& list,
                                      double dt, ParticleContactWorkspace& work);

// Elastic energy stored in the touching pairs.
double particle_contact_energy(const ContactLaw& law, const ParticleStore& p,
                               const VerletList& list);

} // namespace beltsim::dem

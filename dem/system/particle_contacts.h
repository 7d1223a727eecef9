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
  // When set, the force on particle i of each touching pair, by Verlet list entry (zero for the
  // others): what a coarse-grained stress needs, on the steps that sample it.
  bool keep_pair_forces = false;
  std::vector<Vec3> pair_force;
};

struct PairContactTotals
{
  std::size_t touching = 0;
  // Sum over touching pairs of F . v_rel + M_r . omega_rel [W]: the power the contacts give the
  // particles; its negative is what the contacts store or dissipate.
  double power = 0.0;
};

// Particle-particle contact forces over the half Verlet list: sets p.force and p.torque to them
// (ghost slots included; fold them afterwards), and updates the pair histories.
PairContactTotals compute_particle_contacts(const ContactLaw& law, ParticleStore& p,
                                            VerletList& list, double dt,
                                            ParticleContactWorkspace& work);

// Elastic energy stored in the touching pairs.
double particle_contact_energy(const ContactLaw& law, const ParticleStore& p,
                               const VerletList& list);

} // namespace beltsim::dem

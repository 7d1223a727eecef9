#pragma once

#include "dem/core/adaptive_partition.h"
#include "dem/system/contact_law.h"
#include "dem/walls/wall_contact_list.h"
#include "dem/walls/wall_set.h"

#include <vector>

namespace beltsim::dem {

// Particle-wall contact forces of the owned particles, added to p.force and p.torque.  Each
// particle's contact history lives in its slots (ParticleStore::wall_contacts); the step's
// contacts are written to `contacts`.  A new contact inherits
// the history of a contact of the last step with the same triangle, or else with the same wall
// and a nearly parallel normal, so a particle sliding across triangle edges keeps its spring.
// A particle has ParticleStore::max_wall_contacts slots; contacts beyond them are left out and
// counted, because a scene that needs more (a sphere in a tight corner of many walls) is then
// wrong and must say so.  `partition` shares the particles near walls among the threads.
struct WallContactCount
{
  std::size_t contacts = 0;
  std::size_t particles_over_limit = 0; // particles that touched more walls than they have slots
};
WallContactCount apply_wall_contacts(const ContactLaw& law, const WallSet& walls, ParticleStore& p,
                                     double dt, WallContactList& contacts,
                                     AdaptivePartition& partition);

} // namespace beltsim::dem

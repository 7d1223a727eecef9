#pragma once

#include "dem/system/particle_contacts.h"
#include "dem/walls/wall_set.h"

#include <vector>

namespace beltsim::dem {

// One particle-wall contact of the current step, for wall loads and sensors.
struct WallContactRecord
{
  int wall = -1;
  int triangle = -1;          // -1 for a plane
  Vec3 bary = Vec3::Zero();   // barycentric weights in the triangle
  Vec3 point = Vec3::Zero();  // contact point
  Vec3 normal = Vec3::Zero(); // unit, from the wall towards the particle
  Vec3 force = Vec3::Zero();  // force on the particle (the wall feels the opposite)
  double overlap = 0.0;
};

// Particle-wall contact forces of the owned particles, added to p.force and p.torque.  Each
// particle's contacts and their history live in its slots (ParticleStore::wall_contacts); the
// records of the step are written to records[i * max_wall_contacts + s].  A new contact inherits
// the history of a contact of the last step with the same triangle, or else with the same wall
// and a nearly parallel normal, so a particle sliding across triangle edges keeps its spring.
// A particle has ParticleStore::max_wall_contacts slots; contacts beyond them are left out and
// counted, because a scene that needs more (a sphere in a tight corner of many walls) is then
// wrong and must say so.
struct WallContactCount
{
  std::size_t contacts = 0;
  std::size_t particles_over_limit = 0; // particles that touched more walls than they have slots
};
WallContactCount apply_wall_contacts(const ContactLaw& law, const WallSet& walls, ParticleStore& p,
                                     double dt, std::vector<WallContactRecord>& records);

} // namespace beltsim::dem

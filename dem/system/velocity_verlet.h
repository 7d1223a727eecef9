#pragma once

#include "dem/particles/particle_store.h"

namespace beltsim::dem {

// Velocity Verlet for translation and rotation of the owned particles (spheres: isotropic
// inertia, so no gyroscopic term):
//   first half:  v += dt/2 F/m,  omega += dt/2 T/I,  x += dt v
//   second half: F += m g, then v += dt/2 F/m,  omega += dt/2 T/I   (with the new forces)
// The second half adds the body force itself: one pass over memory and one barrier less.
void velocity_verlet_first_half(ParticleStore& p, double dt, bool rotate);
void velocity_verlet_second_half(ParticleStore& p, double dt, bool rotate, const Vec3& gravity);

} // namespace beltsim::dem

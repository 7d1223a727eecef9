#pragma once

#include "dem/core/vec3.h"

namespace beltsim::dem {

// An infinite, fixed, one-sided plane.  Particles live on the side the normal points to.
struct PlaneWall
{
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ(); // unit, into the domain
  int material = 0;
  // Velocity of the surface itself (a running belt), LIGGGHTS surface_vel; its normal part is
  // ignored.
  Vec3 surface_velocity = Vec3::Zero();

  double distance(const Vec3& x) const { return (x - point).dot(normal); }
  Vec3 tangential_surface_velocity() const
  {
    return surface_velocity - surface_velocity.dot(normal) * normal;
  }
};

} // namespace beltsim::dem

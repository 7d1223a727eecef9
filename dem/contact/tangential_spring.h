#pragma once

#include "dem/core/vec3.h"

namespace beltsim::dem {

// Rotates a history vector into the tangent plane of the current normal n and rescales it to its
// old length, so that a rotating contact keeps its stored spring (LIGGGHTS, Luding 2008).
inline void rotate_into_tangent_plane(Vec3& h, const Vec3& n)
{
  const double before = h.squaredNorm();
  if (before == 0.0)
    return;
  h -= h.dot(n) * n;
  const double after = h.squaredNorm();
  h *= after > 0.0 ? std::sqrt(before / after) : 0.0;
}

// Incremental tangential spring with a Coulomb limit.  xi is the accumulated tangential
// displacement; F_t = -kt xi - gamma_t v_t, and |F_t| <= mu |F_n|.  When the limit is reached the
// spring is reset to the length that gives the limiting force (Cundall & Strack 1979).
inline Vec3 tangential_force(Vec3& xi, const Vec3& n, const Vec3& v_t, double kt, double gamma_t,
                             double mu, double normal_force, double dt)
{
  rotate_into_tangent_plane(xi, n);
  xi += v_t * dt;
  Vec3 ft = -kt * xi - gamma_t * v_t;
  const double limit = mu * std::abs(normal_force);
  const double ft2 = ft.squaredNorm();
  if (ft2 > limit * limit) {
    ft *= limit / std::sqrt(ft2);
    xi = kt > 0.0 ? Vec3(-(ft + gamma_t * v_t) / kt) : Vec3::Zero();
  }
  return ft;
}

} // namespace beltsim::dem

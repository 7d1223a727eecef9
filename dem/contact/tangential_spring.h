#pragma once

#include "dem/core/vec3.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace beltsim::dem {

// The contact laws are templates over the vector type V (deduced from the history argument):
// Eigen's Vec3 in scalar loops, PlainVec3 in the loops that are vectorised across contacts.  They
// are written without branches (selects and 0/1 blends instead), and every quotient is guarded so
// that the unselected side stays finite.
constexpr double tiny_positive = 1e-300;

// Rotates a history vector into the tangent plane of the current normal n and rescales it to its
// old length, so that a rotating contact keeps its stored spring (LIGGGHTS, Luding 2008).  A zero
// history stays zero.
template <class V>
inline void rotate_into_tangent_plane(V& h, const std::type_identity_t<V>& n)
{
  const double before = h.squaredNorm();
  h -= h.dot(n) * n;
  const double after = h.squaredNorm();
  h *= after > 0.0 ? std::sqrt(before / std::max(after, tiny_positive)) : 0.0;
}

// The Coulomb cap of a spring: the factor that brings a vector of squared length v2 down to
// length `limit` (1 if it is shorter), and whether it was capped.
struct Cap
{
  double scale;
  bool capped;
};
inline Cap coulomb_cap(double v2, double limit)
{
  const bool capped = v2 > limit * limit;
  return {capped ? limit / std::sqrt(std::max(v2, tiny_positive)) : 1.0, capped};
}

// a where `take_a`, else b, as an exact blend (one of the products is by 0, the other by 1).
template <class V>
inline V blend(bool take_a, const V& a, const V& b)
{
  const double w = take_a ? 1.0 : 0.0;
  return w * a + (1.0 - w) * b;
}

// Incremental tangential spring with a Coulomb limit.  xi is the accumulated tangential
// displacement; F_t = -kt xi - gamma_t v_t, and |F_t| <= mu |F_n|.  When the limit is reached the
// spring is reset to the length that gives the limiting force (Cundall & Strack 1979).
template <class V>
inline V tangential_force(V& xi, const std::type_identity_t<V>& n,
                          const std::type_identity_t<V>& v_t, double kt, double gamma_t, double mu,
                          double normal_force, double dt)
{
  rotate_into_tangent_plane(xi, n);
  xi += v_t * dt;
  const V ft_trial = -kt * xi - gamma_t * v_t;
  const Cap cap = coulomb_cap(ft_trial.squaredNorm(), mu * std::abs(normal_force));
  const V ft = cap.scale * ft_trial;
  // Sliding: the spring that gives the limiting force (none without a spring).
  const bool has_spring = kt > 0.0;
  const V xi_slip = (has_spring ? 1.0 : 0.0) * V(-(ft + gamma_t * v_t) / (has_spring ? kt : 1.0));
  xi = blend(cap.capped, xi_slip, xi);
  return ft;
}

} // namespace beltsim::dem

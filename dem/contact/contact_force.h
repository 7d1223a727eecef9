#pragma once

#include "dem/contact/contact_model.h"
#include "dem/contact/rolling_resistance.h"
#include "dem/contact/tangential_spring.h"

#include <numbers>
#include <type_traits>

namespace beltsim::dem {

// Geometry and relative motion of one contact, seen from particle i.  The partner is another
// particle or a wall (infinite radius and mass).  V: see tangential_spring.h.
template <class V>
struct BasicContactKinematics
{
  V n;                          // unit normal from the partner towards particle i
  double overlap;               // > 0 in contact
  double r_eff;                 // R* = R_i R_j / (R_i + R_j), or R_i for a wall
  double m_eff;                 // m* likewise
  V v_rel;                      // velocity of i's surface at the contact point minus the partner's
  V omega_rel;                  // omega_i - omega_j
  double inertia_eff = 0.0;     // effective rolling inertia (EPSD damper); set if rolling is on
  double contact_radius2 = 0.0; // a^2 of the contact circle; set if the pair is cohesive
};
using ContactKinematics = BasicContactKinematics<Vec3>;

template <class V>
struct ContactResult
{
  V force;          // total force on i
  V tangential;     // its tangential part, which also makes the friction torque
  V rolling_torque; // rolling resistance torque on i
};

// One contact: normal spring-dashpot, SJKR cohesion, tangential spring with Coulomb limit and
// rolling resistance.  Shared by particle-particle and particle-wall contacts.
// Always inlined: the vectorised force loop needs the whole law in its body.
template <class Model, class Rolling, class V>
[[gnu::always_inline]] inline ContactResult<V>
contact_force(const Model& model, const Rolling& rolling, const PairCoefficients& c,
              const BasicContactKinematics<V>& k, V& tangential_history, V& rolling_history,
              double dt)
{
  const ContactStiffness s = model.stiffness(c, k.overlap, k.r_eff, k.m_eff);
  const double vn = k.v_rel.dot(k.n);
  const V vt = k.v_rel - vn * k.n;
  const double fn = s.kn * k.overlap - s.gamma_n * vn;
  // SJKR (LIGGGHTS cohesion sjkr): attraction k_c * contact area, pi a^2.
  const double f_cohesion = c.cohesion * std::numbers::pi * k.contact_radius2;
  ContactResult<V> r;
  r.tangential = tangential_force(tangential_history, k.n, vt, s.kt, s.gamma_t, c.friction, fn, dt);
  r.force = (fn - f_cohesion) * k.n + r.tangential;
  if constexpr (std::is_same_v<Rolling, NoRollingResistance>)
    r.rolling_torque.setZero();
  else
    r.rolling_torque = rolling.compute_torque(
        c, BasicRollingInput<V>{k.n, k.omega_rel, fn, s.kn, k.r_eff, k.inertia_eff, dt, s.kt},
        rolling_history);
  return r;
}

} // namespace beltsim::dem

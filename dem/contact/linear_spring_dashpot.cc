#include "dem/contact/linear_spring_dashpot.h"

#include "dem/contact/restitution.h"

#include <numbers>

namespace beltsim::dem {

PairCoefficients LinearSpringDashpot::coefficients(const Material&, const Material&,
                                                   const PairProperties& p) const
{
  PairCoefficients c;
  c.kn = p.normal_stiffness;
  c.kt = p.stiffness_ratio * p.normal_stiffness;
  c.beta = damping_ratio_from_restitution(p.restitution);
  c.friction = p.friction;
  c.rolling_friction = p.rolling_friction;
  c.rolling_damping = p.rolling_damping;
  c.cohesion = p.cohesion_energy_density;
  return c;
}

double LinearSpringDashpot::critical_time(const Material&, const PairCoefficients& c, double,
                                          double m) const
{
  // Undamped contact duration t_c = pi sqrt(m*/kn) with m* = m/2 for two equal particles.
  return std::numbers::pi * std::sqrt(0.5 * m / c.kn);
}

} // namespace beltsim::dem

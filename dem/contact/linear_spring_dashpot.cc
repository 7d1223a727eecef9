#include "dem/contact/linear_spring_dashpot.h"

#include <numbers>

namespace beltsim::dem {

PairCoefficients LinearSpringDashpot::coefficients(const Material&, const Material&,
                                                   const PairProperties& p) const
{
  PairCoefficients c = interaction_coefficients(p);
  c.kn = p.normal_stiffness;
  c.kt = p.stiffness_ratio * p.normal_stiffness;
  return c;
}

double LinearSpringDashpot::critical_time(const Material&, const PairCoefficients& c, double,
                                          double m) const
{
  // Undamped contact duration t_c = pi sqrt(m*/kn) with m* = m/2 for two equal particles.
  return std::numbers::pi * std::sqrt(0.5 * m / c.kn);
}

} // namespace beltsim::dem

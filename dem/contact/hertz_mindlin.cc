#include "dem/contact/hertz_mindlin.h"

#include <numbers>

namespace beltsim::dem {

PairCoefficients HertzMindlin::coefficients(const Material& a, const Material& b,
                                            const PairProperties& p) const
{
  PairCoefficients c = interaction_coefficients(p);
  const double na = a.poisson_ratio, nb = b.poisson_ratio;
  c.youngs_eff = 1.0 / ((1.0 - na * na) / a.youngs_modulus + (1.0 - nb * nb) / b.youngs_modulus);
  c.shear_eff = 1.0 / (2.0 * (2.0 - na) * (1.0 + na) / a.youngs_modulus +
                       2.0 * (2.0 - nb) * (1.0 + nb) / b.youngs_modulus);
  const double two_sqrt_5_6 = 2.0 * std::sqrt(5.0 / 6.0);
  c.damping_n = -two_sqrt_5_6 * c.beta * std::sqrt(2.0 * c.youngs_eff);
  c.damping_t = -two_sqrt_5_6 * c.beta * std::sqrt(8.0 * c.shear_eff);
  return c;
}

double HertzMindlin::critical_time(const Material& a, const PairCoefficients&, double r,
                                   double) const
{
  // Rayleigh time T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766) (e.g. Li et al. 2005).
  const double g = a.youngs_modulus / (2.0 * (1.0 + a.poisson_ratio));
  return std::numbers::pi * r * std::sqrt(a.density / g) / (0.1631 * a.poisson_ratio + 0.8766);
}

} // namespace beltsim::dem

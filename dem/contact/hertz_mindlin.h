#pragma once

#include "dem/contact/contact_model.h"

#include <cmath>

namespace beltsim::dem {

// Hertz normal force with Mindlin tangential stiffness and Tsuji-type damping, in the form used by
// LIGGGHTS (Di Renzo & Di Maio 2004; Tsuji et al. 1992):
//   kn = 4/3 E* sqrt(R* d),  Sn = 2 E* sqrt(R* d),  St = 8 G* sqrt(R* d),
//   gamma_n = -2 sqrt(5/6) beta sqrt(Sn m*),  gamma_t = -2 sqrt(5/6) beta sqrt(St m*).
// beta from the restitution (restitution.h).
class HertzMindlin final : public ContactModel
{
public:
  ContactModelKind kind() const override { return ContactModelKind::hertz_mindlin; }
  PairCoefficients coefficients(const Material& a, const Material& b,
                                const PairProperties& p) const override;
  ContactStiffness stiffness(const PairCoefficients& c, double overlap, double r_eff,
                             double m_eff) const override
  {
    const double sqrt_rd = std::sqrt(r_eff * overlap);
    // gamma = -2 sqrt(5/6) beta sqrt(S m*) with S = 2E* sqrt(R* d) or 8G* sqrt(R* d): one
    // shared root sqrt(sqrt(R* d) m*), the material roots precomputed.
    const double root = std::sqrt(sqrt_rd * m_eff);
    return {4.0 / 3.0 * c.youngs_eff * sqrt_rd, c.damping_n * root, 8.0 * c.shear_eff * sqrt_rd,
            c.damping_t * root};
  }
  // U = 8/15 E* sqrt(R*) d^(5/2), the integral of 4/3 E* sqrt(R*) d^(3/2).
  double elastic_energy(const PairCoefficients& c, double overlap, double r_eff) const override
  {
    return 8.0 / 15.0 * c.youngs_eff * std::sqrt(r_eff) * std::pow(overlap, 2.5);
  }
  double critical_time(const Material& a, const PairCoefficients& c, double r,
                       double m) const override;
};

} // namespace beltsim::dem

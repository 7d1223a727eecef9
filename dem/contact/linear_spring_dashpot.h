#pragma once

#include "dem/contact/contact_model.h"

#include <cmath>

namespace beltsim::dem {

// Linear spring-dashpot in the PFC3D style: constant kn and ks = (ks/kn) kn per material pair,
// gamma = -2 beta sqrt(k m*) with beta from the restitution, which is then exact.
class LinearSpringDashpot final : public ContactModel
{
public:
  ContactModelKind kind() const override { return ContactModelKind::linear_spring_dashpot; }
  PairCoefficients coefficients(const Material& a, const Material& b,
                                const PairProperties& p) const override;
  ContactStiffness stiffness(const PairCoefficients& c, double, double, double m_eff) const override
  {
    return {c.kn, -2.0 * c.beta * std::sqrt(c.kn * m_eff), c.kt,
            -2.0 * c.beta * std::sqrt(c.kt * m_eff)};
  }
  double elastic_energy(const PairCoefficients& c, double overlap, double) const override
  {
    return 0.5 * c.kn * overlap * overlap;
  }
  double critical_time(const Material& a, const PairCoefficients& c, double r,
                       double m) const override;
};

} // namespace beltsim::dem

#include "dem/contact/contact_model.h"

#include "dem/contact/hertz_mindlin.h"
#include "dem/contact/linear_spring_dashpot.h"
#include "dem/contact/restitution.h"

#include <stdexcept>

namespace beltsim::dem {

std::unique_ptr<ContactModel> make_contact_model(ContactModelKind kind)
{
  switch (kind) {
  case ContactModelKind::hertz_mindlin:
    return std::make_unique<HertzMindlin>();
  case ContactModelKind::linear_spring_dashpot:
    return std::make_unique<LinearSpringDashpot>();
  default:
    throw std::invalid_argument("unknown contact model");
  }
}

PairCoefficients interaction_coefficients(const PairProperties& p)
{
  PairCoefficients c;
  c.beta = damping_ratio_from_restitution(p.restitution);
  c.friction = p.friction;
  c.rolling_friction = p.rolling_friction;
  c.rolling_damping = p.rolling_damping;
  c.cohesion = p.cohesion_energy_density;
  return c;
}

} // namespace beltsim::dem

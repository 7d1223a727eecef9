#include "dem/contact/rolling_resistance.h"

#include <stdexcept>

namespace beltsim::dem {

std::unique_ptr<RollingResistance> make_rolling_resistance(RollingModelKind kind)
{
  switch (kind) {
  case RollingModelKind::none:
    return nullptr;
  case RollingModelKind::epsd:
    return std::make_unique<Epsd>();
  case RollingModelKind::epsd2:
    return std::make_unique<Epsd2>();
  case RollingModelKind::constant_torque:
    return std::make_unique<ConstantTorque>();
  default:
    throw std::invalid_argument("unknown rolling resistance model");
  }
}

} // namespace beltsim::dem

#include "dem/contact/restitution.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace beltsim::dem {

double damping_ratio_from_restitution(double e)
{
  if (!(e > 0.0 && e <= 1.0))
    throw std::invalid_argument("restitution must lie in (0, 1]");
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

} // namespace beltsim::dem

#include "diagnosis/mechanism.h"

#include <stdexcept>

namespace beltsim::diagnosis {

std::string_view mechanism_name(MechanismKind kind)
{
  return mechanism_names.at(static_cast<std::size_t>(kind));
}

MechanismKind mechanism_kind(std::string_view name)
{
  std::string valid;
  for (std::size_t k = 0; k < mechanism_names.size(); ++k) {
    if (mechanism_names[k] == name)
      return static_cast<MechanismKind>(k);
    valid += (k ? ", " : "") + std::string(mechanism_names[k]);
  }
  throw std::invalid_argument("unknown mechanism '" + std::string(name) + "' (valid: " + valid +
                              ")");
}

std::unique_ptr<Mechanism> Mechanism::without_run(std::size_t /*seed*/) const
{
  throw std::logic_error(name() + ": its signature has no runs to leave out");
}

bool needs_simulation(MechanismKind kind)
{
  switch (kind) {
  case MechanismKind::rolling_resistance:
  case MechanismKind::cohesion:
  case MechanismKind::end_wall_friction:
  case MechanismKind::belt_friction:
  case MechanismKind::size_spread:
    return true;
  case MechanismKind::rig_compliance:
  case MechanismKind::sensor_gain:
  case MechanismKind::sensor_nonlinearity:
  case MechanismKind::sensor_hysteresis:
  case MechanismKind::sensor_creep:
  case MechanismKind::sensor_saturation:
  case MechanismKind::sensor_noise:
    return false;
  }
  throw std::invalid_argument("needs_simulation: unknown mechanism kind");
}

} // namespace beltsim::diagnosis

#include "diagnosis/dem_mechanism.h"

#include <algorithm>
#include <stdexcept>

namespace beltsim::diagnosis {

DemPerturbation dem_perturbation(MechanismKind kind)
{
  // Steps: a change a calibration would call clearly wrong, small enough to stay linear.
  switch (kind) {
  case MechanismKind::rolling_resistance:
    return {kind, "material/rolling friction", "-", 0.1};
  case MechanismKind::cohesion:
    return {kind, "material/cohesion energy density", "J/m^3", 2e4};
  case MechanismKind::end_wall_friction:
    return {kind, "material/end wall friction", "-", 0.1};
  case MechanismKind::belt_friction:
    return {kind, "material/wall friction angle", "deg", 3.0};
  case MechanismKind::size_spread:
    return {kind, "material/size spread", "-", 0.2};
  default:
    throw std::invalid_argument(std::string(mechanism_name(kind)) +
                                " is an operator on the traces, not a DEM perturbation");
  }
}

DemMechanism::DemMechanism(DemPerturbation perturbation, double reference,
                           std::vector<PadTraces> base, std::vector<PadTraces> perturbed)
    : p_(std::move(perturbation)), reference_(reference), base_(std::move(base)),
      perturbed_(std::move(perturbed))
{
  if (p_.step == 0.0)
    throw std::invalid_argument(name() + ": a perturbation of zero has no signature");
  if (base_.size() != perturbed_.size())
    throw std::invalid_argument(name() + ": " + std::to_string(perturbed_.size()) +
                                " perturbed runs for " + std::to_string(base_.size()) + " seeds");
}

double DemMechanism::lower() const
{
  // Friction, cohesion, spread and stroke cannot go below zero.
  return std::max(-reference_, -3.0 * std::abs(p_.step));
}

PadTraces DemMechanism::apply(const PadTraces& pads, std::size_t seed, double u) const
{
  PadTraces out = pads;
  const double w = u / p_.step;
  for (std::size_t p = 0; p < out.size(); ++p) {
    const auto& b = base_.at(seed).at(p).value;
    const auto& q = perturbed_.at(seed).at(p).value;
    const std::size_t n = std::min({out[p].value.size(), b.size(), q.size()});
    out[p].time.resize(n);
    out[p].value.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      out[p].value[i] += w * (q[i] - b[i]);
  }
  return out;
}

} // namespace beltsim::diagnosis

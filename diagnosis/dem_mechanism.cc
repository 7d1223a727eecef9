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
    : p_(std::move(perturbation)), reference_(reference)
{
  if (p_.step == 0.0)
    throw std::invalid_argument(name() + ": a perturbation of zero has no signature");
  if (perturbed.empty() || perturbed.size() > base.size())
    throw std::invalid_argument(name() + ": " + std::to_string(perturbed.size()) +
                                " perturbed runs for " + std::to_string(base.size()) + " seeds");
  for (std::size_t s = 0; s < perturbed.size(); ++s) {
    PadTraces d = perturbed[s];
    for (std::size_t p = 0; p < d.size(); ++p) {
      const auto& b = base[s].at(p).value;
      const std::size_t n = std::min(d[p].value.size(), b.size());
      d[p].time.resize(n);
      d[p].value.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        d[p].value[i] -= b[i];
    }
    difference_.push_back(std::move(d));
  }
  base_seeds_ = base.size();
  kept_.assign(difference_.size(), true);
  average();
}

std::vector<std::size_t> DemMechanism::signature_seeds() const
{
  std::vector<std::size_t> out;
  for (std::size_t s = 0; s < kept_.size(); ++s)
    if (kept_[s])
      out.push_back(s);
  return out;
}

std::unique_ptr<Mechanism> DemMechanism::without_run(std::size_t seed) const
{
  if (seed >= kept_.size() || !kept_[seed] || signature_seeds().size() < 2)
    throw std::out_of_range(name() + ": the run of seed " + std::to_string(seed) +
                            " cannot be left out of " + std::to_string(signature_seeds().size()));
  auto out = std::make_unique<DemMechanism>(*this);
  out->kept_[seed] = false;
  out->average();
  return out;
}

void DemMechanism::average()
{
  mean_difference_ = difference_.front();
  for (std::size_t p = 0; p < mean_difference_.size(); ++p) {
    std::vector<double>& m = mean_difference_[p].value;
    for (const PadTraces& d : difference_)
      m.resize(std::min(m.size(), d[p].value.size()));
    mean_difference_[p].time.resize(m.size());
    for (std::size_t i = 0; i < m.size(); ++i) {
      double sum = 0.0;
      for (std::size_t s = 0; s < difference_.size(); ++s)
        sum += kept_[s] ? difference_[s][p].value[i] : 0.0;
      m[i] = sum / static_cast<double>(std::count(kept_.begin(), kept_.end(), true));
    }
  }
}

double DemMechanism::lower() const
{
  // Friction, cohesion, spread and stroke cannot go below zero.
  return std::max(-reference_, -3.0 * std::abs(p_.step));
}

PadTraces DemMechanism::apply(const PadTraces& pads, std::size_t seed, double u) const
{
  if (seed >= base_seeds_)
    throw std::out_of_range(name() + ": seed " + std::to_string(seed) + " of " +
                            std::to_string(base_seeds_));
  const PadTraces& d =
      seed < difference_.size() && kept_[seed] ? difference_[seed] : mean_difference_;
  PadTraces out = pads;
  const double w = u / p_.step;
  for (std::size_t p = 0; p < out.size(); ++p) {
    const auto& q = d.at(p).value;
    const std::size_t n = std::min(out[p].value.size(), q.size());
    out[p].time.resize(n);
    out[p].value.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      out[p].value[i] += w * q[i];
  }
  return out;
}

} // namespace beltsim::diagnosis

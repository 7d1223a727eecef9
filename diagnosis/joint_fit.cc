#include "diagnosis/joint_fit.h"

#include <algorithm>
#include <cmath>

namespace beltsim::diagnosis {
namespace {

// A conditional interval, widened about its estimate to the joint one.
void widen(MechanismFit& fit, const Mechanism& m, double factor)
{
  fit.low = std::max(m.lower(), fit.u - factor * (fit.u - fit.low));
  fit.high = std::min(m.upper(), fit.u + factor * (fit.high - fit.u));
}

void in_rig_order(std::vector<Effect>& effects)
{
  std::stable_sort(effects.begin(), effects.end(), [](const Effect& a, const Effect& b) {
    return a.mechanism->kind() < b.mechanism->kind();
  });
}

} // namespace

SimulationModel jointly_applied(std::vector<Effect> effects, const SimulationModel& model)
{
  in_rig_order(effects);
  SimulationModel out = model;
  for (const Effect& e : effects)
    out = out.with(*e.mechanism, e.u);
  return out;
}

SimulationModel given_all_but(const std::vector<Effect>& effects, std::size_t fitted,
                              const SimulationModel& model)
{
  std::vector<Effect> fixed = effects;
  fixed.erase(fixed.begin() + static_cast<std::ptrdiff_t>(fitted));
  in_rig_order(fixed);
  const MechanismKind kind = effects[fitted].mechanism->kind();
  SimulationModel out = model;
  for (const Effect& e : fixed)
    out = e.mechanism->kind() < kind ? out.with(*e.mechanism, e.u)
                                     : out.followed_by(*e.mechanism, e.u);
  return out;
}

JointFit fit_jointly(const std::vector<const Mechanism*>& mechanisms,
                     const std::vector<double>& start, const SimulationModel& model,
                     const ConditionalFit& fit, const ProjectedSignature& signature)
{
  const std::size_t n = mechanisms.size();
  std::vector<Effect> at;
  for (std::size_t i = 0; i < n; ++i)
    at.push_back({mechanisms[i], start[i]});
  const auto given = [&](std::size_t i) { return given_all_but(at, i, model); };
  JointFit out;
  for (out.sweeps = 1; out.sweeps <= 50; ++out.sweeps) {
    bool still = true;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = n - 1 - k; // the newest first, the first last
      const double next = fit(*mechanisms[i], given(i), false).u;
      still = still && std::abs(next - at[i].u) < 1e-3 * std::abs(mechanisms[i]->step());
      at[i].u = next;
    }
    if (still)
      break;
  }
  out.sweeps = std::min(out.sweeps, 50);
  std::vector<SimulationModel> givens;
  for (std::size_t i = 0; i < n; ++i)
    givens.push_back(given(i));
  Eigen::MatrixXd D(signature(*mechanisms[0], givens[0]).size(), n);
  for (std::size_t i = 0; i < n; ++i)
    D.col(i) = signature(*mechanisms[i], givens[i]);
  for (std::size_t i = 0; i < n; ++i) {
    // R^2 of the signature's regression on the others' (the variance inflation 1 / (1 - R^2)).
    Eigen::MatrixXd others(D.rows(), static_cast<Eigen::Index>(n) - 1);
    for (std::size_t j = 0, c = 0; j < n; ++j)
      if (j != i)
        others.col(c++) = D.col(j);
    const double norm2 = D.col(i).squaredNorm();
    double r2 = 0.0;
    if (n > 1 && norm2 > 0.0) {
      const Eigen::VectorXd left =
          D.col(i) - others * others.colPivHouseholderQr().solve(Eigen::VectorXd(D.col(i)));
      r2 = std::clamp(1.0 - left.squaredNorm() / norm2, 0.0, 1.0 - 1e-6);
    }
    out.collinearity.push_back(std::sqrt(r2));
    MechanismFit f = fit(*mechanisms[i], givens[i], true);
    widen(f, *mechanisms[i], 1.0 / std::sqrt(1.0 - r2));
    widen_for_signature_noise(f, *mechanisms[i],
                              [&](const Mechanism& m) { return fit(m, givens[i], false).u; });
    out.fits.push_back(f);
  }
  return out;
}

} // namespace beltsim::diagnosis

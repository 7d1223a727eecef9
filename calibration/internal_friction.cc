#include "calibration/internal_friction.h"

#include <cmath>
#include <stdexcept>

namespace beltsim::calibration {

InternalFrictionResult measure_internal_friction(
    const PeriodicShearSettings& test, const std::vector<double>& normal_stresses,
    const dem::DemSettings& settings, const dem::MaterialTable& materials,
    const PeriodicShearMaterials& ids, const dem::SizeDistributionSettings& sizes,
    const std::function<void(const PeriodicShearResult&)>& on_test, std::ostream* progress)
{
  if (normal_stresses.empty())
    throw std::invalid_argument("internal friction: need at least one normal stress");
  InternalFrictionResult result{};
  // Least squares of tau = f sigma over the tests: f = sum(tau sigma) / sum(sigma^2).
  double s_tau_sigma = 0.0, s_sigma2 = 0.0;
  for (const double stress : normal_stresses) {
    PeriodicShearSettings one = test;
    one.normal_stress = stress;
    const PeriodicShearResult r =
        run_periodic_shear(one, settings, materials, ids, sizes, progress);
    const double tau = r.friction_coefficient * r.normal_stress;
    s_tau_sigma += tau * r.normal_stress;
    s_sigma2 += r.normal_stress * r.normal_stress;
    if (on_test)
      on_test(r);
    result.tests.push_back(r);
  }
  result.friction_coefficient = s_tau_sigma / s_sigma2;
  result.angle = std::atan(result.friction_coefficient);
  return result;
}

} // namespace beltsim::calibration

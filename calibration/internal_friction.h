#pragma once
// The internal friction angle of a DEM material: one periodic shear test per normal stress
// (periodic_shear_test.h) and the cohesionless Mohr-Coulomb line tau = tan(phi) sigma through
// the origin, fitted by least squares over the tests.

#include "calibration/periodic_shear_test.h"

#include <functional>
#include <vector>

namespace beltsim::calibration {

struct InternalFrictionResult
{
  double friction_coefficient;            ///< tan(phi) of the fitted line
  double angle;                           ///< phi [rad]
  std::vector<PeriodicShearResult> tests; ///< one per normal stress, in the given order
};

/// Runs `test` once at each of `normal_stresses` [Pa] (its own normal_stress is ignored) and
/// fits the line.  `on_test`, if given, is called after each test, e.g. to report progress.
InternalFrictionResult measure_internal_friction(
    const PeriodicShearSettings& test, const std::vector<double>& normal_stresses,
    const dem::DemSettings& settings, const dem::MaterialTable& materials,
    const PeriodicShearMaterials& ids, const dem::SizeDistributionSettings& sizes,
    const std::function<void(const PeriodicShearResult&)>& on_test = {},
    std::ostream* progress = nullptr);

} // namespace beltsim::calibration

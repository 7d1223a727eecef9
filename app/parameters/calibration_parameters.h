#pragma once
// Subsection `calibration`: the lifted-cylinder angle-of-repose test, and either the search over
// one material parameter for the angle of repose or the search over particle and rolling
// friction for the angle of repose and the internal friction angle together.

#include "calibration/lifted_cylinder_test.h"
#include "calibration/two_target_calibration.h"

#include <deal.II/base/parameter_handler.h>
#include <string>

namespace beltsim::app {

struct CalibrationParameters
{
  /// Whether the internal friction angle is a target besides the angle of repose.
  bool internal_friction_target;
  std::string parameter; ///< "rolling friction" or "particle friction" (material entries)
  double lower_bound;    ///< search interval of the parameter [-]
  double upper_bound;
  /// The two-target search: its box in (particle friction, rolling friction) [-] and the half
  /// width of the internal friction band [rad].
  calibration::FrictionBox friction_box;
  double internal_friction_tolerance;
  int max_trials;
  calibration::LiftedCylinderSettings test;
  std::string output_material_file; ///< empty: material_calibrated.prm in the run folder

  static void declare(dealii::ParameterHandler& prm);
  void parse(dealii::ParameterHandler& prm);
};

} // namespace beltsim::app

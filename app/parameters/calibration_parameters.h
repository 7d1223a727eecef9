#pragma once
// Subsection `calibration`: the lifted-cylinder angle-of-repose test and the
// search over one material parameter.

#include "calibration/lifted_cylinder_test.h"

#include <deal.II/base/parameter_handler.h>
#include <string>

namespace beltsim::app {

struct CalibrationParameters
{
  std::string parameter; ///< "rolling friction" or "particle friction" (material entries)
  double lower_bound;    ///< search interval of the parameter [-]
  double upper_bound;
  int max_trials;
  calibration::LiftedCylinderSettings test;
  std::string output_material_file; ///< empty: material_calibrated.prm in the run folder

  static void declare(dealii::ParameterHandler& prm);
  void parse(dealii::ParameterHandler& prm);
};

} // namespace beltsim::app

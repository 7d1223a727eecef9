#pragma once
// Subsection `shear`: the periodic shear cell that measures a DEM material's internal friction
// angle (calibration/periodic_shear_test.h).

#include "calibration/periodic_shear_test.h"

#include <deal.II/base/parameter_handler.h>
#include <vector>

namespace beltsim::app {

struct ShearParameters
{
  calibration::PeriodicShearSettings test; ///< all but normal_stress and seed
  std::vector<double> normal_stresses;     ///< one test each [Pa]

  static void declare(dealii::ParameterHandler& prm);
  void parse(dealii::ParameterHandler& prm);
  /// Throws InputError unless each dimension of the cell spans at least 5 particle diameters.
  void check_cell_size(double max_diameter) const;
};

} // namespace beltsim::app

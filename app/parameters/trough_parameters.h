#pragma once
// Subsection `trough`: the cross-section of one wing for the wedge theory.

#include <deal.II/base/parameter_handler.h>

namespace beltsim::app {

struct TroughParameters
{
  double wing_angle;         ///< [rad] (input in degrees)
  double loaded_wing_length; ///< [m]
  double half_width;         ///< [m]

  static void declare(dealii::ParameterHandler& prm);
  void parse(dealii::ParameterHandler& prm);
};

} // namespace beltsim::app

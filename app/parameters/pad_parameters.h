#pragma once
// Subsection `pads`: the pressure pads of the rig (TekScan 5051, 55 × 55 mm).

#include <deal.II/base/parameter_handler.h>

namespace beltsim::app {

struct PadParameters
{
  double length; ///< [m] edge length of a square pad

  static void declare(dealii::ParameterHandler& prm);
  void parse(dealii::ParameterHandler& prm);
};

} // namespace beltsim::app

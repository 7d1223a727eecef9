#pragma once
// Subsection `fill`: how a trough is filled (pour or lattice, then settle, shape, settle again),
// shared by the rig and the coupled span.

#include "trough/trough_fill.h"

#include <deal.II/base/parameter_handler.h>

namespace beltsim::app {

struct FillParameters
{
  static void declare(dealii::ParameterHandler& prm);
  /// The fill settings; the seed is the DEM's (`dem/seed`), set by the caller.
  static trough::FillSettings parse(dealii::ParameterHandler& prm);
};

} // namespace beltsim::app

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
  /// The smallest diameter the fill will hold, for the time-step check: the given particles'
  /// with method = dump, else the size distribution's `distribution_min`.
  static double smallest_diameter(const trough::FillSettings& fill, double distribution_min);
};

} // namespace beltsim::app

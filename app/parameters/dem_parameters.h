#pragma once
// Subsection `dem` (numerics of a DEM scene) and the top-level `threads` entry.

#include "dem/system/dem_settings.h"

#include <cstdint>
#include <deal.II/base/parameter_handler.h>

namespace beltsim::app {

struct DemParameters
{
  dem::DemSettings settings;
  std::uint64_t seed; ///< random packing
  int threads;        ///< OpenMP threads; 0 = all cores

  static void declare(dealii::ParameterHandler& prm);
  /// The top-level `threads` entry alone, for commands without a DEM scene.
  static void declare_threads(dealii::ParameterHandler& prm);
  void parse(dealii::ParameterHandler& prm);
  /// Sets the OpenMP thread count; returns the count in force.
  int apply_threads() const;
};

} // namespace beltsim::app

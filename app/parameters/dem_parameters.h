#pragma once
// Subsection `dem` (numerics of a DEM scene) and the top-level `threads` entry.

#include "dem/materials/material_table.h"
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
  /// Throws InputError naming `dem/time step` when the step exceeds the allowed fraction of the
  /// critical time of the scene's smallest particle (material 0 of `materials`, as
  /// dem::particles_and_walls numbers it) against every material: the check the DEM makes
  /// before its first step, made here so that `--check` catches it.
  void check_time_step(const dem::MaterialTable& materials, double min_diameter) const;
  /// Sets the OpenMP thread count; returns the count in force.
  int apply_threads() const;
};

} // namespace beltsim::app

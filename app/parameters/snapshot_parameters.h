#pragma once
// Subsection `output`: ParaView snapshots and DEM time series of a run.

#include <deal.II/base/parameter_handler.h>

namespace beltsim::app {

struct SnapshotParameters
{
  double snapshot_interval = 0.0; ///< [s] simulated time between VTU snapshots; 0 = none
  double series_interval = 0.0;   ///< [s] between samples of energies and contact counts

  static void declare(dealii::ParameterHandler& prm);
  void parse(dealii::ParameterHandler& prm);
};

} // namespace beltsim::app

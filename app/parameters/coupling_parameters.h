#pragma once
// Subsection `coupling` and the entry `span/spans` of `beltsim span`: how the FE belt and the DEM
// are coupled over the idler spans, and what is measured along them.

#include "coupling/span_simulation.h"

#include <deal.II/base/parameter_handler.h>
#include <string>

namespace beltsim::app {

struct CouplingParameters
{
  coupling::CouplingSettings coupling;
  int spans = 1;
  double idler_rotating_mass = 7.0; ///< [kg] per idler set, for DIN 22101's q_RO
  double speed_ramp_time = 0.2;
  coupling::WingBins bins;
  double stress_width = 0.005;
  double probe_height = 0.5;
  long stress_sample_steps = 20;
  std::string restart_file; ///< `restart/file`: continue from it; empty: a fresh run

  static void declare(dealii::ParameterHandler& prm);
  /// Throws InputError naming the entry on bad input.
  void parse(dealii::ParameterHandler& prm);
};

} // namespace beltsim::app

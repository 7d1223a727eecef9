#include "app/parameters/snapshot_parameters.h"

#include "app/case_parameters.h"

namespace beltsim::app {

void SnapshotParameters::declare(dealii::ParameterHandler& prm)
{
  using dealii::Patterns::Double;
  prm.enter_subsection("output");
  declare_quantity(prm, "snapshot interval", "0", Double(0, 1e6), "s",
                   "Simulated time between ParaView snapshots of the particles and mesh walls "
                   "(particles.pvd, walls.pvd, snapshots/); 0 writes none.");
  declare_quantity(prm, "time series interval", "0.001", Double(1e-9, 1e6), "s",
                   "Simulated time between samples of the DEM time series in the HDF5 file "
                   "(kinetic and rotational energy, contact counts, coordination number).");
  prm.leave_subsection();
}

void SnapshotParameters::parse(dealii::ParameterHandler& prm)
{
  prm.enter_subsection("output");
  snapshot_interval = prm.get_double("snapshot interval");
  series_interval = prm.get_double("time series interval");
  prm.leave_subsection();
}

} // namespace beltsim::app

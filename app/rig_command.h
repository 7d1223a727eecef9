#pragma once
// `beltsim rig`: the paper's oscillating test rig (Sections 3-5) in the DEM: fill, oscillate,
// and report pad traces and load profiles against Krause-Hettler's active and passive wedges.

#include "app/command.h"
#include "app/parameters/dem_parameters.h"
#include "app/parameters/material_parameters.h"
#include "app/parameters/pad_parameters.h"
#include "app/parameters/rig_parameters.h"
#include "app/parameters/snapshot_parameters.h"
#include "app/parameters/trough_parameters.h"
#include "dem/sensors/contact_monitor.h"
#include "rig/rig_results.h"

#include <utility>

namespace beltsim::app {

class RigCommand : public Command
{
public:
  std::string name() const override { return "rig"; }
  std::string summary() const override
  {
    return "DEM of the oscillating test rig: pad traces and load profiles against Krause-Hettler";
  }
  void declare_parameters(dealii::ParameterHandler& prm) const override;
  void parse_parameters(dealii::ParameterHandler& prm) override;
  nlohmann::json run(const RunContext& context) override;

private:
  void write_outputs(const RunContext& context, const rig::RigSimulation& sim,
                     const dem::ContactMonitor& monitor, const rig::RigResults& results,
                     const nlohmann::json& summary) const;

  TroughParameters trough_{};
  MaterialParameters material_{};
  PadParameters pads_{};
  RigParameters rig_{};
  DemParameters dem_{};
  SnapshotParameters snapshots_{};
  // Krause-Hettler active and passive pad pressures [Pa] of the material at a bulk density.
  std::pair<double, double> kh_pressures(double bulk_density) const;

  double kh_active_pressure_ = 0.0, kh_passive_pressure_ = 0.0; // [Pa] at material/bulk density
};

} // namespace beltsim::app

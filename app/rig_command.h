#pragma once
// `beltsim rig`: the paper's oscillating test rig (Sections 3-5) in the DEM: fill, oscillate,
// and report pad traces and load profiles against Krause-Hettler's active and passive wedges.

#include "app/command.h"
#include "app/parameters/snapshot_parameters.h"
#include "app/rig_case.h"
#include "dem/sensors/contact_monitor.h"
#include "rig/rig_findings.h"
#include "rig/rig_results.h"
#include "rig/rig_simulation.h"
#include "theory/wedge_pad_pressures.h"

#include <memory>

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
  bool runs_on_ranks() const override { return true; }

private:
  // What summarise() makes of the run: the reduced measurements, the Krause-Hettler pressures at
  // the bulk density the fill reached, the paper's findings and the JSON summary.
  struct Summary
  {
    rig::RigResults results;
    theory::WedgePadPressures kh_dem;
    std::vector<rig::Finding> findings;
    nlohmann::json json;
  };

  // The steps of run(), in order; each uses what the one before left.
  // fill or restart, oscillate, checkpoints; `log` is std::cerr on rank 0, silent elsewhere
  void simulate(const RunContext& context, std::ostream& log);
  Summary summarise(const RunContext& context) const; // analysis, results and the JSON summary
  void report(const Summary& summary) const;          // the table on stdout
  void write(const RunContext& context, const Summary& summary) const; // CSV, HDF5, JSON, plots

  // Krause-Hettler active and passive pad pressures [Pa] of the material at a bulk density.
  theory::WedgePadPressures kh_pressures(double bulk_density) const;

  RigCase case_{};
  SnapshotParameters snapshots_{};
  theory::WedgePadPressures kh_{}; // at material/bulk density

  // Set by simulate().
  int threads_ = 0;
  std::unique_ptr<dem::SizeDistribution> sizes_; // the simulation refers to it
  std::unique_ptr<rig::RigSimulation> sim_;
  const dem::ContactMonitor* monitor_ = nullptr;
  bool finished_ = false;      // all cycles ran, not interrupted
  double cycles_before_ = 0.0; // cycles run before the restart this run continues
};

} // namespace beltsim::app

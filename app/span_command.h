#pragma once
// `beltsim span`: idler spans of the running belt carrying a bulk solid, the FE belt and the DEM
// two-way coupled; active and passive states, the flexure resistance and the roll loads emerge.

#include "app/command.h"
#include "app/parameters/belt_parameters.h"
#include "app/parameters/coupling_parameters.h"
#include "app/parameters/dem_parameters.h"
#include "app/parameters/material_parameters.h"
#include "app/parameters/pad_parameters.h"
#include "app/parameters/trough_parameters.h"
#include "coupling/span_simulation.h"
#include "trough/trough_fill.h"

#include <memory>

namespace beltsim::app {

class SpanCommand : public Command
{
public:
  std::string name() const override { return "span"; }
  std::string summary() const override
  {
    return "Coupled idler span: FE belt + DEM bulk solid, active/passive states and flexure "
           "resistance";
  }
  void declare_parameters(dealii::ParameterHandler& prm) const override;
  void parse_parameters(dealii::ParameterHandler& prm) override;
  nlohmann::json run(const RunContext& context) override;
  bool runs_on_ranks() const override { return true; }

private:
  dem::MaterialTable materials() const;
  nlohmann::json summarise(const coupling::SpanSimulation& sim, bool finished) const;
  // The outputs: the DEM's particles on every rank (a piece each), the rest on rank 0.
  void write(const RunContext& context, coupling::SpanSimulation& sim,
             const nlohmann::json& summary) const;

  TroughParameters trough_{};
  MaterialParameters material_{};
  PadParameters pads_{};
  BeltParameters belt_{};
  CouplingParameters coupling_{};
  DemParameters dem_{};
  trough::FillSettings fill_{};
  int threads_ = 0, ranks_ = 1;
};

} // namespace beltsim::app

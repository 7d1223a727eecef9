#pragma once
// `beltsim theory`: Krause & Hettler's active and passive wedges on one wing,
// with the pad normal forces and pressures defined under the paper's Table 3.

#include "app/command.h"
#include "app/parameters/material_parameters.h"
#include "app/parameters/pad_parameters.h"
#include "app/parameters/trough_parameters.h"
#include "theory/krause_hettler_wedge.h"

#include <optional>

namespace beltsim::app {

class TheoryCommand : public Command
{
public:
  std::string name() const override { return "theory"; }
  std::string summary() const override
  {
    return "Krause-Hettler Coulomb wedge: active/passive slip angles, forces and pad pressures";
  }
  void declare_parameters(dealii::ParameterHandler& prm) const override;
  void parse_parameters(dealii::ParameterHandler& prm) override;
  nlohmann::json run(const RunContext& context) override;

private:
  void write_trial_wedges(const RunContext& context) const;

  TroughParameters trough_{};
  MaterialParameters material_{};
  PadParameters pads_{};
  std::optional<theory::KrauseHettlerWedge> wedge_;
  theory::WedgeSolution active_{}, passive_{};
};

} // namespace beltsim::app

#pragma once
// `beltsim belt`: one idler span of the FE belt under its self-weight plus a
// prescribed material load; writes VTU/PVD, HDF5 profiles, a PNG and a summary.

#include "app/command.h"
#include "app/parameters/belt_parameters.h"
#include "app/parameters/trough_parameters.h"

namespace beltsim::app {

class BeltCommand : public Command
{
public:
  std::string name() const override { return "belt"; }
  std::string summary() const override
  {
    return "FE belt span between idlers: sag and trough opening under a prescribed load";
  }
  void declare_parameters(dealii::ParameterHandler& prm) const override;
  void parse_parameters(dealii::ParameterHandler& prm) override;
  nlohmann::json run(const RunContext& context) override;

private:
  TroughParameters trough_{};
  BeltParameters belt_{};
};

} // namespace beltsim::app

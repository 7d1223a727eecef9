#pragma once
// `beltsim shear`: the internal friction angle of a DEM material, from a periodic shear cell at
// several normal stresses, against the angle the material file gives the wedge theory.  See
// docs/calibration.md.

#include "app/command.h"
#include "app/parameters/dem_parameters.h"
#include "app/parameters/material_parameters.h"
#include "app/parameters/shear_parameters.h"

namespace beltsim::app {

class ShearCommand : public Command
{
public:
  std::string name() const override { return "shear"; }
  std::string summary() const override
  {
    return "Internal friction angle of a DEM material (periodic shear cell)";
  }
  void declare_parameters(dealii::ParameterHandler& prm) const override;
  void parse_parameters(dealii::ParameterHandler& prm) override;
  nlohmann::json run(const RunContext& context) override;

private:
  /// The cell's material table (periodic_shear_materials).
  dem::MaterialTable materials() const;

  MaterialParameters material_{};
  DemParameters dem_{};
  ShearParameters shear_{};
};

} // namespace beltsim::app

#pragma once
// `beltsim calibrate`: adjusts rolling (or particle) friction until the
// lifted-cylinder angle of repose falls inside the material's target range,
// and writes the calibrated material file.  See docs/calibration.md.

#include "app/command.h"
#include "app/parameters/calibration_parameters.h"
#include "app/parameters/dem_parameters.h"
#include "app/parameters/material_parameters.h"

namespace beltsim::app {

class CalibrateCommand : public Command
{
public:
  std::string name() const override { return "calibrate"; }
  std::string summary() const override
  {
    return "Angle-of-repose calibration (lifted cylinder) of a DEM material";
  }
  void declare_parameters(dealii::ParameterHandler& prm) const override;
  void parse_parameters(dealii::ParameterHandler& prm) override;
  nlohmann::json run(const RunContext& context) override;

private:
  /// The test's material table with the calibrated parameter set to `value`.
  dem::MaterialTable materials(double value) const;
  /// One lifted-cylinder test with the calibrated parameter set to `value`.
  calibration::LiftedCylinderResult measure(double value) const;
  /// The `material` subsection as used, with the calibrated value in place.
  std::string calibrated_material_section(double value) const;

  MaterialParameters material_{};
  DemParameters dem_{};
  CalibrationParameters calibration_{};
  dealii::ParameterHandler* prm_ = nullptr; // owned by the CLI for the whole run
};

} // namespace beltsim::app

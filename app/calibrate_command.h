#pragma once
// `beltsim calibrate`: adjusts rolling (or particle) friction until the lifted-cylinder angle of
// repose falls inside the material's target range or, with `calibration/targets = repose and
// internal friction`, particle and rolling friction together until the shear cell's internal
// friction angle also meets the material's; and writes the calibrated material file.  See
// docs/calibration.md.

#include "app/command.h"
#include "app/parameters/calibration_parameters.h"
#include "app/parameters/dem_parameters.h"
#include "app/parameters/material_parameters.h"
#include "app/parameters/shear_parameters.h"
#include "calibration/internal_friction.h"

#include <utility>
#include <vector>

namespace beltsim::app {

class CalibrateCommand : public Command
{
public:
  std::string name() const override { return "calibrate"; }
  std::string summary() const override
  {
    return "Calibration of a DEM material: angle of repose (lifted cylinder), optionally with "
           "internal friction (shear cell)";
  }
  void declare_parameters(dealii::ParameterHandler& prm) const override;
  void parse_parameters(dealii::ParameterHandler& prm) override;
  nlohmann::json run(const RunContext& context) override;

private:
  /// Material entries ("rolling friction", "particle friction") and the values they take.
  using MaterialValues = std::vector<std::pair<std::string, double>>;

  /// The search over `calibration/parameter` for the angle of repose alone.
  nlohmann::json run_repose_search(const RunContext& context);
  /// The search over particle and rolling friction for both angles.
  nlohmann::json run_two_target_search(const RunContext& context);

  /// The material with `values` in place.
  MaterialParameters trial_material(const MaterialValues& values) const;
  /// The lifted cylinder's material table for `material`.
  dem::MaterialTable cylinder_materials(const MaterialParameters& material) const;
  /// One lifted-cylinder test of `material`.
  calibration::LiftedCylinderResult measure_repose(const MaterialParameters& material) const;
  /// The shear cell's internal friction angle of `material`, one test per normal stress.
  calibration::InternalFrictionResult
  measure_internal_friction(const MaterialParameters& material) const;
  /// The `material` subsection as used, with `values` in place.
  std::string calibrated_material_section(const MaterialValues& values) const;
  /// Writes the material file (`header` and the section with `values`); returns where.
  std::filesystem::path write_material_file(const RunContext& context, const std::string& header,
                                            const MaterialValues& values) const;

  MaterialParameters material_{};
  DemParameters dem_{};
  CalibrationParameters calibration_{};
  ShearParameters shear_{};
  dealii::ParameterHandler* prm_ = nullptr; // owned by the CLI for the whole run
};

} // namespace beltsim::app

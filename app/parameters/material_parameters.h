#pragma once
// Subsection `material`: one bulk solid, as the wedge theory and the DEM see
// it.  Every command that reads a material file declares the whole section,
// so one file under cases/materials/ serves every command.

#include <deal.II/base/parameter_handler.h>
#include <string>

namespace beltsim::app {

struct MaterialParameters
{
  std::string name;
  double internal_friction_angle; ///< φ_i [rad]
  double wall_friction_angle;     ///< φ_w, bulk solid on belt [rad]
  double surcharge_angle;         ///< λ [rad]
  double bulk_density;            ///< [kg/m³]
  double solids_density;          ///< particle density [kg/m³]

  static void declare(dealii::ParameterHandler& prm);
  void parse(dealii::ParameterHandler& prm);
};

} // namespace beltsim::app

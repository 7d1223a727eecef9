#pragma once
// Subsection `material`: one bulk solid, as the wedge theory and the DEM see
// it (its surcharge angle describes the fill's cross-section: `trough`).  Every command that reads
// a material file declares the whole section, so one file under cases/materials/ serves every
// command.

#include "dem/materials/material_table.h"
#include "dem/particles/size_distribution.h"

#include <deal.II/base/parameter_handler.h>
#include <string>

namespace beltsim::app {

struct MaterialParameters
{
  std::string name;
  // Bulk behaviour (wedge theory).
  double internal_friction_angle; ///< φ_i [rad]
  double wall_friction_angle;     ///< φ_w, bulk solid on belt [rad]
  /// φ_i of the DEM material as `beltsim shear` measures it [rad]; 0: not measured.
  double dem_internal_friction_angle;
  double bulk_density; ///< [kg/m³]
  // Particles (DEM).
  double solids_density; ///< particle density [kg/m³]
  dem::SizeDistributionSettings size_distribution;
  double youngs_modulus;          ///< [Pa]
  double poisson_ratio;           ///< [-]
  double restitution;             ///< [-], every contact of the material
  double particle_friction;       ///< μ particle–particle [-]
  double rolling_friction;        ///< μ_r, every contact of the material [-]
  double rolling_damping;         ///< η_r, EPSD viscous part [-]
  double cohesion_energy_density; ///< SJKR [J/m³], particle–particle and particle–belt
  double end_wall_friction;       ///< μ particle–end wall [-]
  double repose_angle_min;        ///< calibration target range [rad]
  double repose_angle_max;

  static void declare(dealii::ParameterHandler& prm);
  void parse(dealii::ParameterHandler& prm);

  /// The particles' solid; belt and end walls take their own elastic constants.
  dem::Material particle_material() const;
  dem::PairProperties particle_pair() const; ///< particle–particle
  dem::PairProperties belt_pair() const;     ///< particle–belt: μ = tan φ_w (Table 1)
  dem::PairProperties end_wall_pair() const; ///< particle–end wall: no cohesion
};

} // namespace beltsim::app

#pragma once
// A periodic shear cell for the internal friction angle of a DEM material: a layer of particles
// between two ridged plates, periodic along the shear direction x and bounded by frictionless
// side walls in y, without gravity.  The top plate slides along x at a steady speed while a servo
// on its height holds the normal stress.  At steady flow (the critical state) the ratio of shear
// to normal stress is the material's internal friction coefficient tan(phi).

#include "dem/materials/material_table.h"
#include "dem/particles/size_distribution.h"
#include "dem/system/dem_settings.h"

#include <cstdint>
#include <iosfwd>
#include <vector>

namespace beltsim::calibration {

struct PeriodicShearSettings
{
  double length = 0.1;             ///< periodic length along x [m]
  double width = 0.06;             ///< between the side walls along y [m]
  double height = 0.12;            ///< of the loose fill; consolidated, it is about half [m]
  double normal_stress = 2000;     ///< held on the top plate [Pa]
  double shear_speed = 0.01;       ///< of the top plate along x [m/s]
  double shear_distance = 0.04;    ///< travel of the top plate [m]; the second half is averaged
  double consolidation_time = 0.3; ///< under the normal stress before shearing [s]
  std::uint64_t seed = 1;
};

/// Material ids in `materials`: the particles, the ridged plates and the side walls.
struct PeriodicShearMaterials
{
  int particle = 0;
  int plate = 1;
  int side_wall = 2;
};

/// The cell's materials: the particles' solid, plates as rough as the particles (`pair`) and
/// smooth side walls (no friction, rolling resistance or cohesion), so that they carry no shear.
dem::MaterialTable periodic_shear_materials(const dem::Material& solid,
                                            const dem::PairProperties& pair);

struct ShearTracePoint
{
  double displacement;  ///< of the top plate [m]
  double shear_stress;  ///< on the top plate, along x [Pa]
  double normal_stress; ///< on the top plate [Pa]
  double sample_height; ///< between the plates' ridge bases [m]
};

struct PeriodicShearResult
{
  double friction_coefficient; ///< mean shear / mean normal stress over the second half
  double friction_spread;      ///< standard deviation of tan(phi) over the second half's samples
  double normal_stress;        ///< mean over the second half [Pa]
  double inertial_number;      ///< shear rate x mean diameter x sqrt(solids density / stress)
  std::size_t particles;
  double wall_seconds; ///< elapsed run time [s]
  std::vector<ShearTracePoint> trace;
};

PeriodicShearResult
run_periodic_shear(const PeriodicShearSettings& test, const dem::DemSettings& settings,
                   const dem::MaterialTable& materials, const PeriodicShearMaterials& ids,
                   const dem::SizeDistributionSettings& sizes, std::ostream* progress = nullptr);

} // namespace beltsim::calibration

#pragma once
// The lifted-cylinder angle-of-repose test: a tube standing on a rough floor
// is filled with particles, which settle; the tube is then lifted at a steady
// speed, the material slumps into a cone, and once the cone is at rest its
// slope is fitted (heap_slope.h).

#include "calibration/heap_slope.h"
#include "dem/materials/material_table.h"
#include "dem/particles/size_distribution.h"
#include "dem/system/dem_settings.h"

#include <cstdint>
#include <iosfwd>
#include <vector>

namespace beltsim::calibration {

struct LiftedCylinderSettings
{
  double cylinder_diameter = 0.1; ///< inner diameter [m]
  double fill_height = 0.12;      ///< height of the loose fill before settling [m]
  double lift_speed = 0.1;        ///< [m/s]
  double settle_time = 0.3;       ///< settling before the lift [s]
  double max_rest_time = 1.0;     ///< at most this long after the lift for the heap to stop [s]
  double rest_velocity = 0.005;   ///< the heap is at rest when the rms velocity falls below [m/s]
  std::uint64_t seed = 1;
};

/// Material ids in `materials`: the particles, the floor and the tube.
struct LiftedCylinderMaterials
{
  int particle = 0;
  int floor = 1;
  int cylinder = 2;
};

struct LiftedCylinderResult
{
  HeapSlope slope;
  std::size_t particles;      ///< in the heap at the end
  std::size_t removed;        ///< rolled out of the domain (spheres without rolling resistance do)
  double simulated_time;      ///< [s]
  double wall_seconds;        ///< elapsed run time [s]
  std::vector<dem::Vec3> x;   ///< final particle centres [m], the heap's axis at the origin
  std::vector<double> radius; ///< [m]
};

LiftedCylinderResult
run_lifted_cylinder(const LiftedCylinderSettings& test, const dem::DemSettings& settings,
                    const dem::MaterialTable& materials, const LiftedCylinderMaterials& ids,
                    const dem::SizeDistributionSettings& sizes, std::ostream* progress = nullptr);

} // namespace beltsim::calibration

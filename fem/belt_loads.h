// Loads the DEM hands back to the belt: one force per BeltSurface vertex.
#pragma once

#include "fem/belt_surface.h"

#include <Eigen/Core>
#include <vector>

namespace beltsim::fem {

struct BeltLoads
{
  std::vector<Eigen::Vector3d> forces; // N, on BeltSurface vertex i
};

// Lumped vertex areas: a third of each adjacent triangle.
std::vector<double> vertex_areas(const BeltSurface& surface);

// Forces equivalent to a uniform traction (N/m^2) on the surface.
BeltLoads uniform_traction_loads(const BeltSurface& surface, const Eigen::Vector3d& traction);

// Forces of a pressure field (Pa, one value per vertex) pushing on the surface,
// f_i = -p_i A_i n_i with n_i the area-weighted vertex normal (into the trough).
BeltLoads pressure_loads(const BeltSurface& surface, const std::vector<double>& pressure);

} // namespace beltsim::fem

#include "fem/belt_loads.h"

#include <Eigen/Geometry>
#include <stdexcept>

namespace beltsim::fem {

namespace {
// Area-weighted normals (not normalised): sum of triangle area vectors / 3.
std::vector<Eigen::Vector3d> vertex_area_vectors(const BeltSurface& surface)
{
  std::vector<Eigen::Vector3d> area(surface.n_vertices(), Eigen::Vector3d::Zero());
  for (const auto& t : surface.triangles) {
    const Eigen::Vector3d& a = surface.positions[t[0]];
    const Eigen::Vector3d n =
        0.5 * (surface.positions[t[1]] - a).cross(surface.positions[t[2]] - a);
    for (std::size_t v : t)
      area[v] += n / 3;
  }
  return area;
}
} // namespace

std::vector<double> vertex_areas(const BeltSurface& surface)
{
  std::vector<double> area(surface.n_vertices(), 0.0);
  for (const auto& t : surface.triangles) {
    const Eigen::Vector3d& a = surface.positions[t[0]];
    const double at = 0.5 * (surface.positions[t[1]] - a).cross(surface.positions[t[2]] - a).norm();
    for (std::size_t v : t)
      area[v] += at / 3;
  }
  return area;
}

BeltLoads uniform_traction_loads(const BeltSurface& surface, const Eigen::Vector3d& traction)
{
  BeltLoads loads;
  for (double a : vertex_areas(surface))
    loads.forces.push_back(a * traction);
  return loads;
}

BeltLoads pressure_loads(const BeltSurface& surface, const std::vector<double>& pressure)
{
  if (pressure.size() != surface.n_vertices())
    throw std::invalid_argument("pressure_loads: one pressure per surface vertex");
  const std::vector<Eigen::Vector3d> area = vertex_area_vectors(surface);
  BeltLoads loads;
  for (std::size_t i = 0; i < area.size(); ++i)
    loads.forces.push_back(-pressure[i] * area[i]);
  return loads;
}

} // namespace beltsim::fem

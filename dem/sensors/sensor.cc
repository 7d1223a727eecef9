#include "dem/sensors/sensor.h"

namespace beltsim::dem {

SurfaceLoad surface_load(const WallSet& walls, const WallContactRecord& r)
{
  if (!walls.is_mesh(r.wall))
    return {r.point, r.force.dot(r.normal)};
  const TriangleMesh& mesh = walls.mesh(r.wall);
  Vec3 n = mesh.normal(r.triangle);
  if (n.dot(r.normal) < 0.0)
    n = -n;
  return {mesh.reference_point(r.triangle, r.bary), r.force.dot(n)};
}

} // namespace beltsim::dem

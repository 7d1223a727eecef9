#include "../dem_test_scene.h"
#include "dem/walls/wall_loads.h"
#include "mesh_builders.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::dem {

TEST(WallLoads, BarycentricVertexLoadsAndWindowAverage)
{
  const TriangleMesh m({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, 0);
  WallLoads loads(1, 3);
  loads.set_window(2e-3);
  for (int step = 0; step < 2; ++step) {
    loads.begin_step();
    loads.add(m, 0, Vec3(0.5, 0.3, 0.2), Vec3(0, 0, -step - 1.0));
    loads.end_step((step + 1) * 1e-3, 1e-3);
  }
  // Step loads: the last step only; average: mean of -1 and -2.
  EXPECT_NEAR(loads.vertex_forces()[1].z(), -0.6, 1e-15);
  EXPECT_NEAR(loads.averaged_triangle_forces()[0].z(), -1.5, 1e-12);
  EXPECT_NEAR(loads.averaged_vertex_forces()[0].z(), -0.75, 1e-12);
  EXPECT_NEAR(loads.averaged_window_end(), 2e-3, 1e-15);
}

TEST(WallLoads, RestingParticlesLoadTheMeshWithTheirWeight)
{
  DemSettings s = test::quiet_settings(5e-6);
  s.gravity = Vec3(0, 0, -9.81);
  DemSystem dem(s, test::single_material(test::pair_properties(0.3, 0.5)));
  const int wall = dem.walls().add_mesh(test::flat_grid(-0.02, 0.02, -0.02, 0.02, 0.0, 4, 4));
  WallLoads& loads = dem.wall_loads(wall);
  const double r = 2.5e-3;
  // One on a face, one on an edge, one on a vertex.
  for (const Vec3& x : {Vec3(0.0012, 0.0031, r), Vec3(0.0075, 0.0075, r), Vec3(-0.01, 0.01, r)})
    dem.add_particle(x, r, 0);
  dem.run(40000);
  const double weight = 9.81 * 3 * dem.particles().mass[0];
  Vec3 tri = Vec3::Zero(), vert = Vec3::Zero();
  for (const Vec3& f : loads.triangle_forces())
    tri += f;
  for (const Vec3& f : loads.vertex_forces())
    vert += f;
  EXPECT_NEAR(tri.z(), -weight, 1e-4 * weight);
  EXPECT_NEAR(vert.z(), -weight, 1e-4 * weight);
}

} // namespace beltsim::dem

#include "../dem_test_scene.h"
#include "dem/walls/mesh_contact.h"
#include "mesh_builders.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::dem {

namespace {

const double r = 2.5e-3;

// The same sphere launched at the floor z = 0 as an analytic plane or as a triangulated mesh
// with 5 mm squares; x0, y0 choose where it lands (a face, an edge or a vertex).
DemSystem floor_scene(bool mesh, Vec3 start, Vec3 velocity, double g = 0.0)
{
  DemSettings s = test::quiet_settings(1e-6);
  s.gravity = Vec3(0, 0, -g);
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.3)));
  if (mesh)
    dem.walls().add_mesh(test::flat_grid(-0.1, 0.1, -0.1, 0.1, 0.0, 40, 40));
  else
    dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
  dem.add_particle(start, r, 0);
  dem.particles().v[0] = velocity;
  return dem;
}

} // namespace

TEST(MeshContact, CoplanarTrianglesGiveOneContact)
{
  const TriangleMesh mesh = test::flat_grid(-0.01, 0.01, -0.01, 0.01, 0.0, 4, 4);
  std::vector<int> all(mesh.n_triangles());
  for (std::size_t t = 0; t < all.size(); ++t)
    all[t] = static_cast<int>(t);
  MeshContact out[4];
  // Centre above a face, above an edge (diagonal and axis-parallel), above a vertex with six
  // triangles, and just beside an edge: always one contact, normal +z, overlap 0.1 mm.
  for (const Vec3& c :
       {Vec3(0.001, 0.004, 0.0024), Vec3(0.0025, 0.0025, 0.0024), Vec3(0.001, 0.0, 0.0024),
        Vec3(0.0, 0.0, 0.0024), Vec3(0.005 + 1e-13, 0.002, 0.0024)}) {
    const int n = find_mesh_contacts(mesh, all.data(), all.size(), c, r, out, 4);
    ASSERT_EQ(n, 1) << c.transpose();
    EXPECT_NEAR(out[0].normal.z(), 1.0, 1e-12);
    EXPECT_NEAR(out[0].overlap, 1e-4, 1e-12);
  }
}

TEST(MeshContact, ConvexEdgeAndConcaveCornerContacts)
{
  // Two triangles folded along the x axis into a roof (convex) and a trough (concave).
  for (double fold : {-0.5, 0.5}) {
    std::vector<Vec3> v{
        {-0.01, 0, 0}, {0.01, 0, 0}, {0, 0.01, fold * 0.01}, {0, -0.01, fold * 0.01}};
    const TriangleMesh mesh(v, {{0, 1, 2}, {1, 0, 3}}, 0);
    const int all[2] = {0, 1};
    MeshContact out[4];
    const Vec3 c(0.0, 0.0, fold < 0 ? 0.002 : 0.0025);
    const int n = find_mesh_contacts(mesh, all, 2, c, r, out, 4);
    if (fold < 0) { // roof: the sphere touches the ridge, one edge contact pointing up
      ASSERT_EQ(n, 1);
      EXPECT_NEAR(out[0].normal.z(), 1.0, 1e-12);
      EXPECT_NEAR(out[0].overlap, r - 0.002, 1e-12);
    } else { // trough: one face contact on each side
      EXPECT_EQ(n, 2);
    }
  }
}

TEST(MeshContact, TriangulatedFloorReboundsLikeThePlane)
{
  // Landing on a face, on an edge and on a vertex.
  for (const Vec3& where :
       {Vec3(0.0012, 0.0031, 0.0), Vec3(0.0025, 0.0025, 0.0), Vec3(0.0, 0.0, 0.0)}) {
    const Vec3 start = where + Vec3(0, 0, r + 1e-6);
    DemSystem plane = floor_scene(false, start, Vec3(0, 0, -0.5));
    DemSystem mesh = floor_scene(true, start, Vec3(0, 0, -0.5));
    plane.run(3000);
    mesh.run(3000);
    EXPECT_NEAR(plane.particles().v[0].z(), 0.25, 0.0025); // e = 0.5
    EXPECT_LT((mesh.particles().v[0] - plane.particles().v[0]).norm(), 1e-9) << where.transpose();
  }
}

TEST(MeshContact, TriangulatedFloorSlidesLikeThePlane)
{
  // Sliding diagonally across many triangle edges and vertices until it rolls.
  const Vec3 start(0.0, 0.0, r - 1.2e-6);
  DemSystem plane = floor_scene(false, start, Vec3(0.3, 0.2, 0), 9.81);
  DemSystem mesh = floor_scene(true, start, Vec3(0.3, 0.2, 0), 9.81);
  plane.run(60000);
  mesh.run(60000);
  const ParticleStore& a = plane.particles();
  const ParticleStore& b = mesh.particles();
  EXPECT_GT(a.x[0].head<2>().norm(), 0.01); // crossed several 5 mm squares
  EXPECT_LT((a.x[0] - b.x[0]).norm(), 1e-4 * a.x[0].norm());
  EXPECT_LT((a.v[0] - b.v[0]).norm(), 1e-4 * a.v[0].norm());
}

} // namespace beltsim::dem

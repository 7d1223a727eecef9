#include "../dem_test_scene.h"
#include "../walls/mesh_builders.h"
#include "dem/system/wall_contacts.h"

#include <gtest/gtest.h>
#include <omp.h>

namespace beltsim::dem {

namespace {

// A non-rotating sphere dropped onto a running belt (surface velocity 0.5 m/s along x).
Vec3 velocity_on_belt(bool mesh)
{
  DemSettings s = test::quiet_settings(1e-5);
  s.gravity = Vec3(0, 0, -9.81);
  s.integrate_rotation = false;
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.6)));
  const Vec3 belt_speed(0.5, 0, 0.3); // the normal part must be ignored
  if (mesh) {
    TriangleMesh m = test::flat_grid(-0.2, 0.2, -0.05, 0.05, 0.0, 16, 4);
    m.set_surface_velocity(belt_speed);
    dem.walls().add_mesh(std::move(m));
  } else {
    dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, belt_speed});
  }
  dem.add_particle(Vec3(0, 0, 0.0026), 2.5e-3, 0);
  dem.run(20000); // friction mu g = 5.9 m/s^2 reaches 0.5 m/s in 0.09 s
  EXPECT_LT(dem.particles().x[0].x(), 0.2);
  return dem.particles().v[0];
}

} // namespace

TEST(WallContacts, RunningBeltCarriesAParticleAtItsSurfaceVelocity)
{
  for (bool mesh : {false, true}) {
    const Vec3 v = velocity_on_belt(mesh);
    EXPECT_NEAR(v.x(), 0.5, 0.005) << (mesh ? "mesh" : "plane");
    EXPECT_NEAR(v.z(), 0.0, 1e-3);
  }
}

namespace {

// A sphere squeezed symmetrically by `planes` planes (floor first, then side walls), each
// overlapping it by the same amount; returns the particle-steps over the slot limit.
std::size_t over_limit_after_one_step(int planes)
{
  DemSystem dem(test::quiet_settings(), test::single_material(test::pair_properties(0.5, 0.5)));
  const double r = 2.5e-3, gap = 0.99 * r;
  const Vec3 normals[] = {Vec3::UnitZ(), Vec3::UnitX(),  -Vec3::UnitX(),
                          Vec3::UnitY(), -Vec3::UnitY(), -Vec3::UnitZ()};
  for (int k = 0; k < planes; ++k)
    dem.walls().add_plane({-gap * normals[k], normals[k], 0, Vec3::Zero()});
  dem.add_particle(Vec3::Zero(), r, 0);
  dem.step();
  EXPECT_EQ(dem.wall_contact_count(), static_cast<std::size_t>(std::min(planes, 4)));
  return dem.wall_contacts_dropped();
}

} // namespace

TEST(WallContacts, ContactsBeyondTheSlotsAreCountedNotSilentlyLost)
{
  // The first step evaluates the contacts twice: once for the initial forces, once after the move.
  EXPECT_EQ(over_limit_after_one_step(4), 0u);
  EXPECT_EQ(over_limit_after_one_step(5), 2u);
  EXPECT_EQ(over_limit_after_one_step(6), 2u);
}

TEST(WallContacts, WallsAddedDuringARunAndParticlesThatReachAWallAreSeen)
{
  // Only particles near a wall at the last neighbour rebuild are checked against walls: a wall
  // added later, and a particle that was far from every wall, must still be caught.
  DemSettings s = test::quiet_settings(1e-5);
  s.gravity = Vec3(0, 0, -9.81);
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.6)));
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
  const double r = 2.5e-3;
  dem.add_particle(Vec3(0, 0, 0.05), r, 0); // falls 0.05 m onto the floor in about 0.1 s
  dem.run(10);
  EXPECT_EQ(dem.wall_contact_count(), 0u);
  const double top = dem.particles().x[0].z() + r;
  dem.walls().add_plane({Vec3(0, 0, top - 1e-6), -Vec3::UnitZ(), 0, Vec3::Zero()});
  dem.step();
  EXPECT_EQ(dem.wall_contact_count(), 1u) << "the ceiling added during the run";
  EXPECT_LT(dem.particles().force[0].z(), 0.0);
  dem.walls().plane(1).point.z() = 1.0; // lifted clear again
  dem.request_rebuild();
  dem.run(50000); // bounces die out (e = 0.6) well within 0.5 s
  EXPECT_EQ(dem.wall_contact_count(), 1u) << "the floor, reached from far away";
  EXPECT_NEAR(dem.particles().x[0].z(), r, 1e-4);
}

namespace {

// 2,500 spheres on a floor, apart from each other (no pair contacts), under a lid sliding over the
// back half: every sphere is near a wall, so the wall loop runs on all threads.  Positions after
// `steps` steps on `threads` threads, by particle id.
std::vector<Vec3> wall_only_run(int threads, long steps)
{
  omp_set_num_threads(threads);
  DemSettings s = test::quiet_settings(2e-6);
  s.gravity = Vec3(0, 0, -9.81);
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.5, 0.2)));
  const double r = 2e-3, pitch = 5e-3;
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
  TriangleMesh lid = test::flat_grid(-0.01, 0.26, 0.12, 0.26, 2.0 * r - 2e-5, 27, 14);
  lid.set_surface_velocity(Vec3(0.2, 0.1, 0));
  dem.walls().add_mesh(std::move(lid));
  for (int a = 0; a < 50; ++a)
    for (int b = 0; b < 50; ++b) {
      dem.add_particle(Vec3(pitch * a, pitch * b, r - 1e-5 * ((a * 7 + b * 3) % 5)), r, 0);
      dem.particles().v.back() = Vec3(0.05 * ((a + b) % 3 - 1), 0.02 * (a % 4), 0.0);
    }
  dem.run(steps);
  EXPECT_EQ(dem.pair_contacts(), 0u);
  EXPECT_GT(dem.wall_contact_count(), 2500u);
  return test::positions_by_id(dem);
}

} // namespace

TEST(WallContacts, ResultsDoNotDependOnTheThreadsOrOnHowTheParticlesAreShared)
{
  // The wall loop shares the particles by measured thread times, which differ from run to run;
  // each particle's wall forces must not depend on it.
  const int before = omp_get_max_threads();
  const std::vector<Vec3> serial = wall_only_run(1, 400), threaded = wall_only_run(2, 400);
  omp_set_num_threads(before);
  ASSERT_EQ(serial.size(), threaded.size());
  for (std::size_t i = 0; i < serial.size(); ++i)
    ASSERT_EQ(serial[i], threaded[i]) << "particle " << i;
}

} // namespace beltsim::dem

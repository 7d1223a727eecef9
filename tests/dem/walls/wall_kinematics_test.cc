#include "../dem_test_scene.h"
#include "dem/walls/mesh_motion.h"
#include "mesh_builders.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::dem {

TEST(WallKinematics, OscillationAngleAndRate)
{
  // A hinge along x through (0, 0.1, 0): angle = A sin(2 pi f t + phi).
  WallMotionSettings s;
  s.kind = WallMotionKind::oscillation;
  s.axis = Vec3::UnitX();
  s.centre = Vec3(0, 0.1, 0);
  s.amplitude = 0.05;
  s.frequency = 2.5;
  s.phase = 0.3;
  TriangleMesh m({{0, 0.1, 0}, {1, 0.1, 0}, {0, 0.3, 0}}, {{0, 1, 2}}, 0);
  RigidMeshMotion motion(s);
  const double t = 0.137, w = 2 * M_PI * s.frequency;
  const WallContactList no_contacts;
  motion.place({t, 1e-5, 0, no_contacts}, m);
  const double angle = s.amplitude * std::sin(w * t + s.phase);
  const double rate = s.amplitude * w * std::cos(w * t + s.phase);
  // Vertex 2 sits 0.2 m from the axis.
  EXPECT_TRUE(m.vertex(2).isApprox(Vec3(0, 0.1 + 0.2 * std::cos(angle), 0.2 * std::sin(angle))));
  EXPECT_TRUE(
      m.vertex_velocity(2).isApprox(rate * 0.2 * Vec3(0, -std::sin(angle), std::cos(angle))));
  EXPECT_TRUE(m.vertex_velocity(0).isZero());
}

TEST(WallKinematics, TranslationMovesRigidly)
{
  WallMotionSettings s;
  s.kind = WallMotionKind::translation;
  s.velocity = Vec3(0.1, 0, -0.2);
  const auto k = make_wall_kinematics(s);
  const RigidMotion m = k->at(2.0);
  EXPECT_TRUE(m.position(Vec3(1, 1, 1)).isApprox(Vec3(1.2, 1, 0.6)));
  EXPECT_TRUE(m.velocity_at(Vec3(5, 5, 5)).isApprox(s.velocity));
}

TEST(WallKinematics, RotatingMeshWallCarriesARestingParticle)
{
  // A non-rotating particle on a turntable (Omega = 2 rad/s about z) is dragged by friction
  // until it moves with the surface: v = Omega z x x.  Centripetal demand Omega^2 r = 0.2 m/s^2
  // is far below mu g, so it sticks.
  DemSettings s = test::quiet_settings(1e-5);
  s.gravity = Vec3(0, 0, -9.81);
  s.integrate_rotation = false;
  s.skin = 1e-3;
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.5)));
  TriangleMesh table = test::flat_grid(-0.1, 0.1, -0.1, 0.1, 0.0, 8, 8);
  WallMotionSettings spin;
  spin.kind = WallMotionKind::rotation;
  spin.axis = Vec3::UnitZ();
  spin.rate = 2.0;
  const int wall = dem.walls().add_mesh(std::move(table));
  dem.walls().set_motion(wall, std::make_unique<RigidMeshMotion>(spin));
  const double r = 2.5e-3;
  dem.add_particle(Vec3(0.05, 0, r), r, 0);
  dem.run(30000);
  const Vec3 x = dem.particles().x[0];
  const Vec3 surface = Vec3(0, 0, 2.0).cross(x);
  EXPECT_NEAR(x.head<2>().norm(), 0.05, 0.002); // stayed at its radius
  EXPECT_LT((dem.particles().v[0] - surface).norm(), 0.01 * surface.norm());
}

TEST(MeshMotion, RigidMotionRunsBetweenItsStartAndStopTimes)
{
  WallMotionSettings s;
  s.kind = WallMotionKind::translation;
  s.velocity = Vec3(0, 0, 0.1);
  s.start_time = 1.0;
  s.stop_time = 3.0;
  RigidMeshMotion motion(s);
  TriangleMesh m({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, 0);
  const WallContactList no_contacts;
  motion.place({0.5, 1e-3, 0, no_contacts}, m);
  EXPECT_EQ(m.vertex(1), Vec3(1, 0, 0));
  EXPECT_TRUE(m.vertex_velocity(1).isZero());
  motion.place({2.0, 1e-3, 0, no_contacts}, m);
  EXPECT_TRUE(m.vertex(1).isApprox(Vec3(1, 0, 0.1)));
  EXPECT_EQ(m.vertex_velocity(1), s.velocity);
  motion.place({5.0, 1e-3, 0, no_contacts}, m);
  EXPECT_TRUE(m.vertex(1).isApprox(Vec3(1, 0, 0.2))); // where it stopped
  EXPECT_TRUE(m.vertex_velocity(1).isZero());
}

TEST(MeshMotion, TheDemPlacesAMovingMeshAtTheNewTimeLevelOfEachStep)
{
  // Velocity Verlet needs the walls at t + dt when it computes the forces of the step.
  DemSettings s = test::quiet_settings(1e-5);
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.5)));
  const int wall = dem.walls().add_mesh(test::flat_grid(-0.1, 0.1, -0.1, 0.1, 0.0, 2, 2));
  WallMotionSettings lift;
  lift.kind = WallMotionKind::translation;
  lift.velocity = Vec3(0, 0, 0.2);
  dem.walls().set_motion(wall, std::make_unique<RigidMeshMotion>(lift));
  dem.add_particle(Vec3(0, 0, 0.05), 0.005, 0);
  for (int k = 1; k <= 3; ++k) {
    dem.step();
    const TriangleMesh& m = dem.walls().mesh(wall);
    EXPECT_NEAR(m.vertex(0).z() - m.reference_vertex(0).z(), 0.2 * dem.time(), 1e-15) << k;
  }
}

} // namespace beltsim::dem

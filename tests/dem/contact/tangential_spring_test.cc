#include "../dem_test_scene.h"
#include "dem/contact/tangential_spring.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::dem {

namespace {

const double g = 9.81, r = 2.5e-3;

// A sphere resting on the plane z = 0 (settled under gravity), then launched along x.
DemSystem launched_sphere(double mu, double v0, bool rotate, double dt)
{
  DemSettings s = test::quiet_settings(dt);
  s.gravity = Vec3(0, 0, -g);
  s.integrate_rotation = rotate;
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, mu)));
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
  dem.add_particle(Vec3(0, 0, r), r, 0);
  dem.run(20000); // settle the normal contact
  dem.particles().v[0] = Vec3(v0, 0, 0);
  return dem;
}

} // namespace

TEST(TangentialSpring, RotatedHistoryKeepsItsLengthInTheTangentPlane)
{
  Vec3 h(1.0, 0.0, 0.5);
  const Vec3 n = Vec3(0.0, 0.3, 1.0).normalized();
  const double before = h.norm();
  rotate_into_tangent_plane(h, n);
  EXPECT_NEAR(h.dot(n), 0.0, 1e-15);
  EXPECT_NEAR(h.norm(), before, 1e-15);
}

TEST(TangentialSpring, CoulombLimitResetsTheSpring)
{
  Vec3 xi(1e-3, 0, 0);
  const Vec3 f = tangential_force(xi, Vec3::UnitZ(), Vec3::Zero(), 1e4, 0.0, 0.5, 2.0, 1e-5);
  EXPECT_NEAR(f.norm(), 1.0, 1e-12);        // mu |Fn|
  EXPECT_NEAR(-1e4 * xi.x(), f.x(), 1e-12); // spring consistent with the limited force
}

TEST(TangentialSpring, NonRotatingSphereStopsAtCoulombDistance)
{
  // Kinetic friction mu m g decelerates the sphere: it stops after v0^2 / (2 mu g).
  const double mu = 0.3, v0 = 0.5;
  DemSystem dem = launched_sphere(mu, v0, false, 5e-6);
  const double x0 = dem.particles().x[0].x();
  ASSERT_TRUE(test::run_until(dem, 200000, [&] { return dem.particles().v[0].x() <= 0.0; }));
  const double expected = v0 * v0 / (2.0 * mu * g);
  EXPECT_NEAR(dem.particles().x[0].x() - x0, expected, 0.01 * expected);
}

TEST(TangentialSpring, SlidingSphereStartsRollingAtFiveSeventhsOfItsSpeed)
{
  // Friction slows the centre and spins the sphere up until v = omega r: after
  // t* = 2 v0 / (7 mu g) and 12 v0^2 / (49 mu g) of slip it rolls at 5/7 v0.
  const double mu = 0.3, v0 = 0.5;
  DemSystem dem = launched_sphere(mu, v0, true, 5e-6);
  const double x0 = dem.particles().x[0].x();
  auto slip = [&] {
    const ParticleStore& p = dem.particles();
    return p.v[0].x() - r * p.omega[0].y();
  };
  ASSERT_TRUE(test::run_until(dem, 200000, [&] { return slip() < 1e-3 * v0; }));
  const double slip_distance = 12.0 * v0 * v0 / (49.0 * mu * g);
  EXPECT_NEAR(dem.particles().x[0].x() - x0, slip_distance, 0.02 * slip_distance);
  dem.run(20000);
  EXPECT_NEAR(dem.particles().v[0].x(), 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
}

} // namespace beltsim::dem

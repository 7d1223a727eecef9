// The contact power DemSystem books (F . v_rel + M_r . omega_rel per contact) against the energy
// that the analytic solutions of two simple contacts dissipate.
#include "../dem_test_scene.h"
#include "../walls/mesh_builders.h"

#include <gtest/gtest.h>

namespace beltsim::dem {

// Head-on impact of two equal spheres at relative speed u with restitution e: the contact takes
// (1 - e^2) of the relative kinetic energy, (1/2) m* u^2, and gives none of it back.
TEST(ContactPower, ImpactDissipatesTheRestitutionsShareOfTheRelativeEnergy)
{
  const double e = 0.5, u = 0.4, r = 2.5e-3;
  DemSystem dem(test::quiet_settings(1e-7), test::single_material(test::pair_properties(e, 0.0)));
  dem.add_particle(Vec3(-1.1 * r, 0, 0), r, 0);
  dem.add_particle(Vec3(1.1 * r, 0, 0), r, 0);
  dem.particles().v[0] = Vec3(0.5 * u, 0, 0);
  dem.particles().v[1] = Vec3(-0.5 * u, 0, 0);
  const double m_eff = 0.5 * dem.particles().mass[0];
  double absorbed = 0.0;
  for (int k = 0; k < 20000; ++k) {
    dem.step();
    absorbed -= dem.contact_power() * dem.settings().time_step;
  }
  ASSERT_EQ(dem.pair_contacts(), 0u); // separated again
  const double expected = (1 - e * e) * 0.5 * m_eff * u * u;
  // The power uses the half-step velocities of velocity Verlet: O(dt) per contact period.
  EXPECT_NEAR(absorbed / expected, 1.0, 0.01);
}

// A sphere at rest dropped onto a belt running at u: friction accelerates it to u, the belt does
// m u^2 of work and sliding dissipates half of it (the classic result, for any friction).
TEST(ContactPower, SlidingOnARunningBeltDissipatesHalfTheBeltsWork)
{
  DemSettings s = test::quiet_settings(1e-5);
  s.gravity = Vec3(0, 0, -9.81);
  s.integrate_rotation = false;
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.6)));
  const double u = 0.5;
  TriangleMesh belt = test::flat_grid(-0.2, 0.2, -0.05, 0.05, 0.0, 16, 4);
  belt.set_surface_velocity(Vec3(u, 0, 0));
  dem.walls().add_mesh(std::move(belt));
  const double r = 2.5e-3;
  dem.add_particle(Vec3(0, 0, r * 0.999), r, 0);
  dem.run(2000); // settle on the belt: the normal contact comes to rest
  // Restart the sliding from rest relative to the ground.
  dem.particles().v[0] = Vec3(0, 0, dem.particles().v[0].z());
  const double m = dem.particles().mass[0];
  double belt_work = 0.0, absorbed = 0.0;
  for (int k = 0; k < 20000; ++k) { // mu g = 5.9 m/s^2 reaches 0.5 m/s in 0.09 s
    dem.step();
    dem.wall_contacts().for_each([&](const WallContactRecord& c) {
      belt_work += c.force.dot(c.wall_velocity) * s.time_step;
    });
    absorbed -= dem.contact_power() * s.time_step;
  }
  ASSERT_NEAR(dem.particles().v[0].x(), u, 1e-3);
  EXPECT_NEAR(belt_work / (m * u * u), 1.0, 0.01);
  EXPECT_NEAR(absorbed / (0.5 * m * u * u), 1.0, 0.02);
}

} // namespace beltsim::dem

#include "../dem_test_scene.h"
#include "dem/sensors/contact_monitor.h"

#include <gtest/gtest.h>

namespace beltsim::dem {

TEST(ContactMonitor, EnergyContactsAndCoordinationNumber)
{
  // Two spheres resting on each other on a floor, and a third flying: one pair contact, one
  // wall contact (the flyer is far up), coordination 2 * 1 / 3.
  DemSettings s = test::quiet_settings(1e-5);
  s.gravity = Vec3(0, 0, -9.81);
  DemSystem dem(s, test::single_material(test::pair_properties(0.3, 0.5)));
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
  const double r = 2.5e-3;
  dem.add_particle(Vec3(0, 0, r), r, 0);
  dem.add_particle(Vec3(0, 0, 3 * r), r, 0);
  dem.add_particle(Vec3(0.1, 0, 1.0), r, 0);
  auto& monitor = dem.add_sensor(std::make_unique<ContactMonitor>(1e-3));
  dem.run(20000);
  const TimeSeries& z = monitor.coordination_number();
  ASSERT_NEAR(z.time.back(), 0.2, 1e-3);
  EXPECT_GE(z.time.size(), 199u);
  EXPECT_NEAR(z.value.back(), 2.0 / 3.0, 1e-12);
  // Only the flyer moves: KE = 1/2 m (g t)^2 at the last sample.
  const double m = dem.particles().mass[0], v = 9.81 * monitor.kinetic_energy().time.back();
  EXPECT_NEAR(monitor.kinetic_energy().value.back(), 0.5 * m * v * v, 1e-3 * 0.5 * m * v * v);
  EXPECT_LT(monitor.rotational_energy().value.back(), 1e-12);
  EXPECT_EQ(monitor.series().size(), 5u);
}

} // namespace beltsim::dem

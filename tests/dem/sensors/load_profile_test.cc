#include "../dem_test_scene.h"
#include "../walls/mesh_builders.h"
#include "dem/sensors/load_profile.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::dem {

TEST(LoadProfile, PhaseWindowsSelectABandOfTheCycle)
{
  ProfileWindow w{"closed", 0.0, 10.0, 2.5, 0.25, 0.05};
  EXPECT_TRUE(w.active(0.1));   // f t = 0.25
  EXPECT_TRUE(w.active(0.5));   // 1.25
  EXPECT_TRUE(w.active(0.115)); // 0.2875, inside the band
  EXPECT_FALSE(w.active(0.0));
  EXPECT_FALSE(w.active(0.3));  // 0.75
  EXPECT_FALSE(w.active(11.0)); // after the window
  ProfileWindow wrap{"open", 0.0, 10.0, 1.0, 0.98, 0.05};
  EXPECT_TRUE(wrap.active(2.01)); // circular: 0.01 is 0.03 cycles from 0.98
}

TEST(LoadProfile, BinsTheWeightOfRestingSpheres)
{
  // Spheres resting on a triangulated floor at x = 5, 15 and 16 mm: bins of 10 mm along x carry
  // one and two weights, divided by the bin area; a late window sees the same, an early window
  // sees nothing.
  DemSettings s = test::quiet_settings(5e-6);
  s.gravity = Vec3(0, 0, -9.81);
  DemSystem dem(s, test::single_material(test::pair_properties(0.3, 0.5)));
  const int floor = dem.walls().add_mesh(test::flat_grid(0.0, 0.04, -0.01, 0.01, 0.0, 7, 3));
  const double r = 2.5e-3;
  for (double x : {0.005, 0.0135, 0.0185})
    dem.add_particle(Vec3(x, 0.001, r), r, 0);
  LoadProfileSettings ps;
  ps.wall = floor;
  ps.direction = Vec3::UnitX();
  ps.bin_width = 0.01;
  ps.n_bins = 4;
  ps.lateral_width = 0.02;
  ps.windows = {{"late", 0.15, 1.0}, {"never", 5.0, 6.0}};
  auto& profile = dem.add_sensor(std::make_unique<LoadProfile>(ps));
  dem.run(40000); // 0.2 s
  const double w = dem.particles().mass[0] * 9.81 / (0.01 * 0.02);
  const std::vector<double> p = profile.pressure(0);
  EXPECT_NEAR(p[0], w, 1e-4 * w);
  EXPECT_NEAR(p[1], 2 * w, 1e-4 * w);
  EXPECT_EQ(p[2], 0.0);
  EXPECT_EQ(p[3], 0.0);
  EXPECT_NEAR(profile.accumulated_time(0), 0.05, 1e-4);
  EXPECT_EQ(profile.accumulated_time(1), 0.0);
  EXPECT_NEAR(profile.bin_centres()[1], 0.015, 1e-15);
}

} // namespace beltsim::dem

// The lifted-cylinder test on 10 mm spheres: a heap forms, every particle is
// accounted for, and rolling resistance steepens it.
#include "calibration/lifted_cylinder_test.h"

#include <gtest/gtest.h>
#include <numbers>

using namespace beltsim;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

calibration::LiftedCylinderResult heap(double rolling_friction)
{
  dem::PairProperties grains;
  grains.restitution = 0.5;
  grains.friction = 0.5;
  grains.rolling_friction = rolling_friction;
  dem::PairProperties tube = grains;
  tube.friction = 0.3;
  dem::MaterialTable materials;
  const int particle = materials.add({"sand", 5e7, 0.3, 2590}, grains);
  const int floor = materials.add({"floor", 5e7, 0.3, 2590}, grains);
  const int cylinder = materials.add({"tube", 5e7, 0.3, 2590}, grains);
  materials.set_pair(particle, cylinder, tube);
  dem::DemSettings settings;
  settings.time_step = 3e-5;
  settings.skin = 1e-3;
  settings.rolling_model = dem::RollingModelKind::epsd;
  dem::SizeDistributionSettings sizes;
  sizes.diameter = 0.01;
  calibration::LiftedCylinderSettings test;
  test.cylinder_diameter = 0.1;
  test.fill_height = 0.12;
  return calibration::run_lifted_cylinder(test, settings, materials, {particle, floor, cylinder},
                                          sizes);
}

} // namespace

TEST(LiftedCylinder, RollingResistanceSteepensTheHeap)
{
  const auto smooth = heap(0.1);
  const auto rough = heap(0.4);
  RecordProperty("angle_mu_r_0.1_deg", std::to_string(smooth.slope.angle / deg));
  RecordProperty("angle_mu_r_0.4_deg", std::to_string(rough.slope.angle / deg));
  // Same fill (same seed): every particle is in the heap or counted as removed.
  EXPECT_EQ(smooth.particles + smooth.removed, rough.particles + rough.removed);
  EXPECT_GT(rough.particles, 300u);
  EXPECT_GT(smooth.slope.angle, 5 * deg);
  EXPECT_GT(rough.slope.angle, smooth.slope.angle + 3 * deg)
      << smooth.slope.angle / deg << " vs " << rough.slope.angle / deg;
  EXPECT_LT(rough.slope.angle, 45 * deg);
}

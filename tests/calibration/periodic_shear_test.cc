#include "calibration/periodic_shear_test.h"

#include <gtest/gtest.h>
#include <iostream>

namespace beltsim::calibration {

namespace {

// 10 mm spheres (E = 50 MPa, 2650 kg/m^3) sheared under 5 kPa at an inertial number below 1e-3,
// the quasi-static regime.  The plates are as rough as the particles; the side walls are smooth.
PeriodicShearResult shear(double friction, double rolling_friction = 0.0)
{
  dem::PairProperties pair;
  pair.restitution = 0.5;
  pair.friction = friction;
  pair.rolling_friction = rolling_friction;
  const dem::MaterialTable materials =
      periodic_shear_materials({"particles", 5e7, 0.3, 2650.0}, pair);
  dem::DemSettings s;
  s.time_step = 3e-5; // 15 % of the Rayleigh time
  s.skin = 1e-3;
  if (rolling_friction > 0.0)
    s.rolling_model = dem::RollingModelKind::epsd;
  dem::SizeDistributionSettings sizes;
  sizes.kind = dem::SizeDistributionKind::uniform_diameter;
  sizes.d_min = 0.009;
  sizes.d_max = 0.011;
  PeriodicShearSettings test;
  test.length = 0.1;
  test.width = 0.06;
  test.height = 0.12;
  test.normal_stress = 5000.0;
  test.shear_speed = 0.005;
  test.shear_distance = 0.03;
  const PeriodicShearResult r = run_periodic_shear(test, s, materials, {0, 1, 2}, sizes);
  std::cout << "mu " << friction << " mu_r " << rolling_friction << ": tan phi "
            << r.friction_coefficient << " +- " << r.friction_spread << ", sigma "
            << r.normal_stress << " Pa, I " << r.inertial_number << ", " << r.particles
            << " particles, " << r.wall_seconds << " s" << std::endl;
  return r;
}

} // namespace

TEST(PeriodicShear, FrictionlessSpheresHaveTheInternalFrictionOfPeyneauAndRoux)
{
  // Peyneau & Roux (2008, Phys. Rev. E 78, 011307): frictionless beads sheared quasi-statically
  // have tan(phi) = 0.10 (phi = 5.8 deg).  Tolerance 0.03: twice the scatter of the mean over the
  // second half of the travel in this 400-sphere cell.
  const PeriodicShearResult r = shear(0.0, 0.0);
  EXPECT_LT(r.inertial_number, 1e-3);
  EXPECT_NEAR(r.friction_coefficient, 0.10, 0.03);
  EXPECT_NEAR(r.normal_stress, 5000.0, 0.05 * 5000.0) << "the servo holds the normal stress";
}

TEST(PeriodicShear, ParticleFrictionRaisesTheInternalFriction)
{
  // Sliding friction 0.5 between the spheres adds a quarter or more to tan(phi) (0.355 measured).
  // Rolling resistance is not asserted: in a cell this small its effect is within the scatter.
  EXPECT_GT(shear(0.5, 0.0).friction_coefficient, shear(0.0, 0.0).friction_coefficient + 0.15);
}

} // namespace beltsim::calibration

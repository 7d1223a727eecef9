#include "../dem_test_scene.h"
#include "dem/contact/rolling_resistance.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::dem {

namespace {

const double g = 9.81, r = 2.5e-3;

// A sphere settled on the plane z = 0, then gravity tilted by theta: an incline along x.
DemSystem sphere_on_incline(RollingModelKind kind, double mu_r, double theta, double eta_r = 0.3)
{
  DemSettings s = test::quiet_settings(5e-6);
  s.gravity = Vec3(0, 0, -g);
  s.rolling_model = kind;
  PairProperties pair = test::pair_properties(0.5, 0.8, mu_r);
  pair.rolling_damping = eta_r;
  DemSystem dem(s, test::single_material(pair));
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
  dem.add_particle(Vec3(0, 0, r), r, 0);
  dem.run(20000);
  dem.set_gravity(Vec3(g * std::sin(theta), 0, -g * std::cos(theta)));
  return dem;
}

// Mean acceleration along the incline over `steps` from rest: a = 2 dx / t^2.
double mean_acceleration(DemSystem& dem, long steps)
{
  const double x0 = dem.particles().x[0].x();
  dem.run(steps);
  const double t = steps * dem.settings().time_step;
  return 2.0 * (dem.particles().x[0].x() - x0) / (t * t);
}

} // namespace

TEST(RollingResistance, FreeSphereRollsAtFiveSeventhsGSinTheta)
{
  const double theta = 20.0 * M_PI / 180.0;
  DemSystem dem = sphere_on_incline(RollingModelKind::none, 0.0, theta);
  const double expected = 5.0 / 7.0 * g * std::sin(theta);
  EXPECT_NEAR(mean_acceleration(dem, 40000), expected, 0.01 * expected);
}

TEST(RollingResistance, EpsdHoldsBelowAndRollsAboveTanThetaEqualsMuR)
{
  // The rolling torque limit mu_r Fn R balances m g sin(theta) R at tan(theta) = mu_r.
  const double mu_r = 0.1;
  DemSystem held = sphere_on_incline(RollingModelKind::epsd, mu_r, std::atan(0.8 * mu_r));
  const double x0 = held.particles().x[0].x();
  held.run(60000);
  EXPECT_LT(std::abs(held.particles().x[0].x() - x0), 2e-5); // elastic creep of the spring only
  EXPECT_LT(held.particles().v[0].norm(), 1e-4);

  // Above it the sphere rolls against the full torque: a = 5/7 g (sin(theta) - mu_r cos(theta)).
  const double theta = std::atan(1.5 * mu_r);
  DemSystem rolls = sphere_on_incline(RollingModelKind::epsd, mu_r, theta);
  const double expected = 5.0 / 7.0 * g * (std::sin(theta) - mu_r * std::cos(theta));
  EXPECT_NEAR(mean_acceleration(rolls, 40000), expected, 0.03 * expected);
}

TEST(RollingResistance, ConstantTorqueOpposesRolling)
{
  const double mu_r = 0.1, theta = std::atan(1.5 * mu_r);
  DemSystem dem = sphere_on_incline(RollingModelKind::constant_torque, mu_r, theta);
  const double expected = 5.0 / 7.0 * g * (std::sin(theta) - mu_r * std::cos(theta));
  EXPECT_NEAR(mean_acceleration(dem, 40000), expected, 0.03 * expected);
}

TEST(RollingResistance, ZeroMuRReproducesPureSpheresExactly)
{
  const double theta = 10.0 * M_PI / 180.0;
  DemSystem plain = sphere_on_incline(RollingModelKind::none, 0.0, theta);
  DemSystem epsd = sphere_on_incline(RollingModelKind::epsd, 0.0, theta);
  plain.run(5000);
  epsd.run(5000);
  EXPECT_EQ(plain.particles().x[0], epsd.particles().x[0]);
  EXPECT_EQ(plain.particles().omega[0], epsd.particles().omega[0]);
}

TEST(RollingResistance, Epsd2SpringIsKtRSquaredAndCappedAtMuRFnR)
{
  // LIGGGHTS epsd2: one step of rolling rate w builds k_t R*^2 w dt; the torque never exceeds
  // mu_r |F_n| R*.
  const auto law = make_rolling_resistance(RollingModelKind::epsd2);
  PairCoefficients c;
  c.rolling_friction = 0.3;
  RollingInput in{Vec3::UnitZ(), Vec3(2.0, 0.0, 5.0), 10.0, 1e4, 5e-3, 1e-9, 1e-5, 3e4};
  Vec3 history = Vec3::Zero();
  const Vec3 m = law->torque(c, in, history);
  const double expected = -3e4 * 5e-3 * 5e-3 * 1e-5 * 2.0; // twisting (z) is not resisted
  EXPECT_NEAR(m.x(), expected, 1e-12 * std::abs(expected));
  EXPECT_EQ(m.z(), 0.0);
  EXPECT_EQ(history, m);
  for (int k = 0; k < 100000; ++k)
    law->torque(c, in, history);
  EXPECT_NEAR(history.norm(), 0.3 * 10.0 * 5e-3, 1e-12);
}

TEST(RollingResistance, Epsd2HoldsBelowAndRollsAboveTanThetaEqualsMuR)
{
  const double mu_r = 0.1;
  DemSystem held = sphere_on_incline(RollingModelKind::epsd2, mu_r, std::atan(0.8 * mu_r));
  const double x0 = held.particles().x[0].x();
  held.run(60000);
  EXPECT_LT(std::abs(held.particles().x[0].x() - x0), 2e-5);
  const double theta = std::atan(1.5 * mu_r);
  DemSystem rolls = sphere_on_incline(RollingModelKind::epsd2, mu_r, theta);
  const double expected = 5.0 / 7.0 * g * (std::sin(theta) - mu_r * std::cos(theta));
  EXPECT_NEAR(mean_acceleration(rolls, 40000), expected, 0.03 * expected);
}

} // namespace beltsim::dem

#include "../dem_test_scene.h"
#include "dem/contact/linear_spring_dashpot.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::dem {

TEST(LinearSpringDashpot, RestitutionAndDampedContactDuration)
{
  // Two equal spheres collide head on; with F = kn d + gamma d' the contact lasts
  // pi / sqrt(kn/m* - (gamma/2m*)^2) and restitutes e exactly.
  const double r = 2.5e-3, kn = 2e4;
  for (double e : {0.3, 0.8})
    for (double v : {0.1, 1.0}) {
      PairProperties pair = test::pair_properties(e, 0.3);
      pair.normal_stiffness = kn;
      DemSettings s = test::quiet_settings(1e-7);
      s.contact_model = ContactModelKind::linear_spring_dashpot;
      DemSystem dem(s, test::single_material(pair));
      dem.add_particle(Vec3(-r - 1e-7, 0, 0), r, 0);
      dem.add_particle(Vec3(r + 1e-7, 0, 0), r, 0);
      dem.particles().v[0] = Vec3(0.5 * v, 0, 0);
      dem.particles().v[1] = Vec3(-0.5 * v, 0, 0);
      long steps = 0;
      ASSERT_TRUE(test::run_until(dem, 10000000, [&] {
        steps += dem.pair_contacts() > 0;
        return steps > 0 && dem.pair_contacts() == 0;
      }));
      const double m_eff = 0.5 * dem.particles().mass[0];
      const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + M_PI * M_PI);
      const double gamma = -2.0 * beta * std::sqrt(kn * m_eff);
      const double duration = M_PI / std::sqrt(kn / m_eff - std::pow(gamma / (2.0 * m_eff), 2));
      const double v_after = dem.particles().v[1].x() - dem.particles().v[0].x();
      EXPECT_NEAR(v_after / v, e, 0.01 * e) << "e = " << e << " v = " << v;
      EXPECT_NEAR(static_cast<double>(steps) * s.time_step, duration, 0.02 * duration);
    }
}

TEST(LinearSpringDashpot, ContactPeriodIsTheCriticalTime)
{
  const LinearSpringDashpot model;
  PairCoefficients c;
  c.kn = 1e4;
  EXPECT_DOUBLE_EQ(model.critical_time({}, c, 1e-3, 2e-4), M_PI * std::sqrt(1e-4 / 1e4));
}

} // namespace beltsim::dem

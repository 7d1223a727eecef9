#include "../dem_test_scene.h"
#include "dem/contact/hertz_mindlin.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::dem {

namespace {

struct Impact
{
  double restitution;
  double duration;
};

// A sphere (R = 2.5 mm) hits the plane z = 0 at speed v without gravity.
Impact plane_impact(const PairProperties& pair, double v, ContactModelKind kind, double dt)
{
  DemSettings s = test::quiet_settings(dt);
  s.contact_model = kind;
  DemSystem dem(s, test::single_material(pair));
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
  const double r = 2.5e-3;
  dem.add_particle(Vec3(0, 0, r + 2 * v * dt), r, 0);
  dem.particles().v[0] = Vec3(0, 0, -v);
  long contact_steps = 0;
  const bool left = test::run_until(dem, 1000000, [&] {
    contact_steps += dem.wall_contact_count() > 0;
    return contact_steps > 0 && dem.wall_contact_count() == 0;
  });
  EXPECT_TRUE(left);
  return {dem.particles().v[0].z() / v, static_cast<double>(contact_steps) * dt};
}

} // namespace

TEST(HertzMindlin, RestitutionWithinOnePercentAtSeveralSpeeds)
{
  for (double e : {0.5, 0.9})
    for (double v : {0.05, 0.5, 2.0}) {
      const Impact i =
          plane_impact(test::pair_properties(e, 0.5), v, ContactModelKind::hertz_mindlin, 2e-7);
      EXPECT_NEAR(i.restitution, e, 0.01 * e) << "e = " << e << ", v = " << v;
    }
}

TEST(HertzMindlin, ElasticContactDurationMatchesHertz)
{
  // t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5) (Hertz; Johnson 1985).  Wall of the same material:
  // E* = E / (2 (1 - nu^2)), m* = m, R* = R.
  const double r = 2.5e-3, rho = 2590.0, E = 5e7, nu = 0.3;
  const double m = 4.0 / 3.0 * M_PI * r * r * r * rho;
  const double e_star = E / (2.0 * (1.0 - nu * nu));
  for (double v : {0.1, 1.0, 3.0}) {
    const Impact i =
        plane_impact(test::pair_properties(1.0, 0.5), v, ContactModelKind::hertz_mindlin, 2e-7);
    const double expected = 2.87 * std::pow(m * m / (r * e_star * e_star * v), 0.2);
    EXPECT_NEAR(i.duration, expected, 0.02 * expected) << "v = " << v;
    EXPECT_NEAR(i.restitution, 1.0, 1e-3);
  }
}

TEST(HertzMindlin, StiffnessFollowsHertz)
{
  const HertzMindlin model;
  Material a{"a", 5e7, 0.3, 2590};
  const PairCoefficients c = model.coefficients(a, a, test::pair_properties(1.0, 0.5));
  EXPECT_DOUBLE_EQ(c.youngs_eff, 5e7 / (2 * (1 - 0.09)));
  const ContactStiffness k = model.stiffness(c, 1e-5, 1.25e-3, 1e-4);
  // F = 4/3 E* sqrt(R*) d^(3/2)
  EXPECT_NEAR(k.kn * 1e-5, 4.0 / 3.0 * c.youngs_eff * std::sqrt(1.25e-3) * std::pow(1e-5, 1.5),
              1e-12);
  EXPECT_EQ(k.gamma_n, 0.0); // e = 1: no damping
}

} // namespace beltsim::dem

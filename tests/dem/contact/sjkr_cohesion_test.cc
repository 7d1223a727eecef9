#include "../dem_test_scene.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::dem {

namespace {

// A sphere without gravity settles on a plane where the Hertz force balances the SJKR
// attraction k_c pi a^2, with a^2 = 2 r d - d^2 the contact circle of a sphere at overlap d:
//   4/3 E* sqrt(r) d^(3/2) = k_c pi (2 r d - d^2).
double analytic_overlap(double youngs_eff, double r, double k_c)
{
  const auto imbalance = [&](double d) {
    return 4.0 / 3.0 * youngs_eff * std::sqrt(r) * std::pow(d, 1.5) -
           k_c * std::numbers::pi * (2.0 * r * d - d * d);
  };
  double lo = 1e-12 * r, hi = 0.5 * r; // attraction wins at lo, the spring at hi
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (imbalance(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double settled_overlap(double k_c, double r)
{
  PairProperties pair = test::pair_properties(0.2, 0.5);
  pair.cohesion_energy_density = k_c;
  DemSystem dem(test::quiet_settings(1e-6), test::single_material(pair));
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
  dem.add_particle(Vec3(0, 0, r * (1.0 - 1e-6)), r, 0); // just touching
  dem.run(200000);
  EXPECT_LT(dem.particles().v[0].norm(), 1e-6); // at rest
  return r - dem.particles().x[0].z();
}

} // namespace

TEST(SjkrCohesion, SphereSettlesWhereHertzBalancesTheCohesiveForce)
{
  const double r = 2.5e-3, youngs = 5e7, poisson = 0.3;
  // Sphere and wall of one material: E* = E / (2 (1 - nu^2)).
  const double youngs_eff = youngs / (2.0 * (1.0 - poisson * poisson));
  for (double k_c : {2e5, 6e5, 2e6}) {
    // A static balance: only the residual motion of the settled sphere separates the two.
    const double expected = analytic_overlap(youngs_eff, r, k_c);
    EXPECT_NEAR(settled_overlap(k_c, r), expected, 1e-6 * expected) << "k_c = " << k_c;
  }
}

TEST(SjkrCohesion, OffByDefault)
{
  // A sphere pressed slightly into a plane, without gravity: with the default pair properties
  // the Hertz force pushes it off and it leaves; with cohesion it stays, since at small
  // overlaps the attraction k_c pi 2 r d outgrows the Hertz force ~ d^(3/2).
  const double r = 2.5e-3;
  const auto leaves = [&](const PairProperties& pair) {
    DemSystem dem(test::quiet_settings(1e-6), test::single_material(pair));
    dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
    dem.add_particle(Vec3(0, 0, r * (1.0 - 1e-4)), r, 0);
    dem.run(20000);
    return dem.particles().x[0].z() > r && dem.particles().v[0].z() > 0.0;
  };
  EXPECT_TRUE(leaves(PairProperties{}));
  PairProperties cohesive;
  cohesive.cohesion_energy_density = 2e5;
  EXPECT_FALSE(leaves(cohesive)); // the same start with the weakest cohesion of the test above
}

} // namespace beltsim::dem

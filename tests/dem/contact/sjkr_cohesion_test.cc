#include "../dem_test_scene.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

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
  // A sphere pressed d0 into a plane, without gravity or damping (e = 1), with the default
  // cohesion: it leaves with the Hertz energy stored at the start, W = 8/15 E* sqrt(r) d0^(5/2).
  // Cohesion would keep k_c pi (r d0^2 - d0^3 / 3) of it, a fraction 2.1e-5 per J/m^3 of k_c.
  const double r = 2.5e-3, d0 = 1e-4 * r, youngs = 5e7, poisson = 0.3, density = 2590.0;
  const double youngs_eff = youngs / (2.0 * (1.0 - poisson * poisson));
  const double mass = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const auto exit_speed = [&](const PairProperties& pair) {
    DemSystem dem(test::quiet_settings(1e-6),
                  test::single_material(pair, youngs, poisson, density));
    dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
    dem.add_particle(Vec3(0, 0, r - d0), r, 0);
    dem.run(20000);
    return dem.particles().x[0].z() > r ? dem.particles().v[0].z() : 0.0;
  };
  PairProperties elastic;
  elastic.restitution = 1.0;
  const double stored = 8.0 / 15.0 * youngs_eff * std::sqrt(r) * std::pow(d0, 2.5);
  const double v = exit_speed(elastic);
  // Velocity Verlet's energy error over the release, measured: 5.6e-7 of W.  Four times that
  // would still reveal k_c = 0.1 J/m^3; real SJKR values are 1e3-1e6.
  EXPECT_NEAR(0.5 * mass * v * v, stored, 2e-6 * stored);
  PairProperties cohesive = elastic;
  cohesive.cohesion_energy_density = 2e5; // the weakest cohesion of the test above
  EXPECT_EQ(exit_speed(cohesive), 0.0);   // held: it never leaves the plane
}

} // namespace beltsim::dem

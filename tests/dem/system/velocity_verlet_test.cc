#include "../dem_test_scene.h"
#include "dem/system/velocity_verlet.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace beltsim::dem {

TEST(VelocityVerlet, FreeFlightIsExact)
{
  ParticleStore p;
  p.add(0, Vec3::Zero(), 1e-3, 1000.0, 0);
  p.v[0] = Vec3(1, 2, 3);
  p.force[0] = Vec3(0, 0, -p.mass[0] * 10.0);
  for (int k = 0; k < 100; ++k) {
    velocity_verlet_first_half(p, 1e-3, true);
    velocity_verlet_second_half(p, 1e-3, true, Vec3::Zero());
  }
  // x = v0 t + g t^2 / 2 is reproduced exactly by velocity Verlet under constant force.
  EXPECT_NEAR(p.x[0].z(), 3 * 0.1 - 5.0 * 0.01, 1e-12);
  EXPECT_NEAR(p.v[0].z(), 3 - 10.0 * 0.1, 1e-12);
}

TEST(VelocityVerlet, DensePackingConservesEnergyWithoutDampingOrFriction)
{
  // 4 x 4 x 4 spheres compressed by 1% in a box of frictionless elastic planes, random
  // velocities, no gravity: total (kinetic + elastic) energy drifts by < 1e-4 over 1e5 steps.
  DemSettings s = test::quiet_settings(2e-6);
  DemSystem dem(s, test::single_material(test::pair_properties(1.0, 0.0)));
  const double r = 2.5e-3, a = 0.99 * 2 * r;
  const int n = 4;
  const double box = n * a;
  test::add_box_planes(dem, Vec3::Zero(), Vec3::Constant(box));
  std::mt19937_64 rng(7);
  std::normal_distribution<double> speed(0.0, 0.05);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        dem.add_particle(Vec3(i + 0.5, j + 0.5, k + 0.5) * a, r, 0);
        dem.particles().v.back() = Vec3(speed(rng), speed(rng), speed(rng));
      }
  dem.step();
  const double e0 = dem.kinetic_energy() + dem.elastic_energy();
  double worst = 0.0;
  for (int block = 0; block < 100; ++block) {
    dem.run(1000);
    const double e = dem.kinetic_energy() + dem.elastic_energy();
    worst = std::max(worst, std::abs(e - e0) / e0);
  }
  EXPECT_GT(dem.pair_contacts(), 50u); // it really is a dense packing
  EXPECT_LT(worst, 1e-4);
}

} // namespace beltsim::dem

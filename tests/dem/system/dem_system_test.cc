#include "../dem_test_scene.h"
#include "dem/system/dem_system.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::dem {

namespace {

const double r = 2.5e-3;

// A cohesive doublet spinning about its centre while drifting along x.
DemSystem doublet(bool periodic)
{
  return test::cohesive_doublet(periodic ? 0.03 : 0.0, Vec3(0.025, 0, 0), Vec3::UnitY(),
                                Vec3(0.5, 0, 0), Vec3(0, 0, 0.01));
}

} // namespace

TEST(DemSystem, PeriodicCrossingKeepsContacts)
{
  // The same doublet with and without the periodic boundary at x = 0.03: it crosses the
  // boundary twice and must move exactly as in open space, never losing its contact.
  DemSystem open = doublet(false), periodic = doublet(true);
  for (int k = 0; k < 26000; ++k) {
    open.step();
    periodic.step();
    ASSERT_EQ(periodic.pair_contacts(), 1u) << "step " << k;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const std::size_t j = periodic.particles().id[i] == open.particles().id[i] ? i : 1 - i;
    Vec3 d = periodic.particles().x[i] - open.particles().x[j];
    d.x() -= 0.03 * std::round(d.x() / 0.03);
    EXPECT_LT(d.norm(), 1e-9);
    EXPECT_LT((periodic.particles().v[i] - open.particles().v[j]).norm(), 1e-7);
  }
  EXPECT_GT(0.025 + 0.5 * periodic.time(), 2 * 0.03 + 0.02); // crossed twice, well past the second
}

TEST(DemSystem, RemovingParticlesKeepsTheOthersContacts)
{
  // A spinning doublet with a bystander that is removed mid-run moves exactly like the doublet
  // alone: the pair history survives the edit.
  DemSystem alone = doublet(false), edited = doublet(false);
  edited.add_particle(Vec3(0.0, 0.05, 0.0), r, 0);
  alone.run(3000);
  edited.run(3000);
  edited.remove_particles({1, 1, 0});
  alone.run(3000);
  edited.run(3000);
  ASSERT_EQ(edited.particles().n_owned(), 2u);
  EXPECT_EQ(edited.removed_particles(), 0u);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::size_t j = edited.particles().id[i] == alone.particles().id[i] ? i : 1 - i;
    EXPECT_EQ(edited.particles().x[i], alone.particles().x[j]);
  }
}

TEST(DemSystem, ParticlesLeavingTheDomainAreRemovedAndCounted)
{
  DemSettings s = test::quiet_settings(1e-5);
  s.gravity = Vec3(0, 0, -9.81);
  s.domain_lower = Vec3(-1, -1, -0.01);
  s.domain_upper = Vec3(1, 1, 1);
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.5)));
  dem.add_particle(Vec3(0, 0, 0), r, 0);
  dem.add_particle(Vec3(0.1, 0, 0.5), r, 0);
  dem.run(10000); // 0.1 s: the first falls 5 cm and leaves, the second stays above z = 0.4
  EXPECT_EQ(dem.removed_particles(), 1u);
  EXPECT_EQ(dem.particles().n_owned(), 1u);
  EXPECT_EQ(dem.particles().id[0], 1);
}

TEST(DemSystem, RefusesATimeStepAboveTheRayleighFraction)
{
  // Rayleigh time of a 2.5 mm sphere with E = 5e7, nu = 0.3, rho = 2590: ~9.85e-5 s.
  DemSettings s = test::quiet_settings(3e-5);
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.5)));
  dem.add_particle(Vec3::Zero(), r, 0);
  try {
    dem.step();
    FAIL() << "a step of 30% of the Rayleigh time was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("must not exceed 1.9696"), std::string::npos) << e.what();
  }
  DemSettings ok = test::quiet_settings(1e-5);
  DemSystem fine(ok, test::single_material(test::pair_properties(0.5, 0.5)));
  fine.add_particle(Vec3::Zero(), r, 0);
  EXPECT_NEAR(fine.check_time_step().fraction, 1e-5 / 9.85e-5, 0.01);
}

} // namespace beltsim::dem

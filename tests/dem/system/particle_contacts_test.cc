#include "../dem_test_scene.h"
#include "dem/system/particle_contacts.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::dem {

namespace {

struct Momenta
{
  Vec3 linear, angular;
};

Momenta momenta(const ParticleStore& p)
{
  Momenta m{Vec3::Zero(), Vec3::Zero()};
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    m.linear += p.mass[i] * p.v[i];
    m.angular += p.mass[i] * p.x[i].cross(p.v[i]) + p.inertia[i] * p.omega[i];
  }
  return m;
}

} // namespace

TEST(ParticleContacts, ObliqueFrictionalCollisionConservesMomentum)
{
  // Unequal spheres, spinning, with friction and rolling resistance: the pair forces and the
  // torques about the common contact point cancel, so both momenta are conserved.
  for (RollingModelKind kind : {RollingModelKind::none, RollingModelKind::epsd}) {
    DemSettings s = test::quiet_settings(1e-6);
    s.rolling_model = kind;
    PairProperties pair = test::pair_properties(0.5, 0.4, 0.2);
    pair.rolling_damping = 0.5;
    DemSystem dem(s, test::single_material(pair));
    dem.add_particle(Vec3(0, 0, 0), 3e-3, 0);
    dem.add_particle(Vec3(5.5e-3, 1.5e-3, 0.5e-3), 2e-3, 0);
    ParticleStore& p = dem.particles();
    p.v[0] = Vec3(0.3, 0.0, 0.1);
    p.v[1] = Vec3(-0.4, 0.1, 0.0);
    p.omega[0] = Vec3(10, -20, 5);
    p.omega[1] = Vec3(-30, 0, 40);
    const Momenta before = momenta(p);
    long touching = 0;
    for (int k = 0; k < 4000; ++k) {
      dem.step();
      touching += dem.pair_contacts();
    }
    ASSERT_GT(touching, 100);
    const Momenta after = momenta(p);
    EXPECT_LT((after.linear - before.linear).norm(), 1e-12 * before.linear.norm());
    EXPECT_LT((after.angular - before.angular).norm(), 1e-10 * before.angular.norm());
  }
}

} // namespace beltsim::dem

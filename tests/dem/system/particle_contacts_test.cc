#include "../dem_test_scene.h"
#include "dem/contact/contact_force.h"
#include "dem/contact/visit_contact_model.h"
#include "dem/system/particle_contacts.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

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

namespace beltsim::dem {

namespace {

// Reference for one listed pair: the contact law on Eigen vectors, one pair at a time.
template <class Model, class Rolling>
void reference_pair(const Model& model, const Rolling& rolling, const CoefficientTable& table,
                    const ParticleStore& p, std::size_t i, std::size_t j, Vec3& ht, Vec3& hr,
                    double dt, std::vector<Vec3>& force, std::vector<Vec3>& torque)
{
  const Vec3 d = p.x[i] - p.x[j];
  const double dist = d.norm(), ri = p.radius[i], rj = p.radius[j], rsum = ri + rj;
  if (dist >= rsum) {
    ht.setZero();
    hr.setZero();
    return;
  }
  const Vec3 n = d / dist;
  const double overlap = rsum - dist, li = ri - 0.5 * overlap, lj = rj - 0.5 * overlap;
  ContactKinematics k;
  k.n = n;
  k.overlap = overlap;
  k.r_eff = ri * rj / rsum;
  k.m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
  k.v_rel = p.v[i] - p.v[j] - (li * p.omega[i] + lj * p.omega[j]).cross(n);
  k.omega_rel = p.omega[i] - p.omega[j];
  const double ii = p.inertia[i] + p.mass[i] * ri * ri, ij = p.inertia[j] + p.mass[j] * rj * rj;
  k.inertia_eff = ii * ij / (ii + ij);
  const double q = dist * dist - rj * rj + ri * ri;
  k.contact_radius2 = std::max(0.0, ri * ri - q * q / (4.0 * dist * dist));
  const ContactResult<Vec3> r =
      contact_force(model, rolling, table(p.material[i], p.material[j]), k, ht, hr, dt);
  force[i] += r.force;
  force[j] -= r.force;
  torque[i] += r.rolling_torque - li * n.cross(r.tangential);
  torque[j] += -r.rolling_torque - lj * n.cross(r.tangential);
}

double max_relative_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
  double scale = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, b[i].norm());
    diff = std::max(diff, (a[i] - b[i]).norm());
  }
  return diff / scale;
}

} // namespace

// The force loop gathers touching pairs into blocks and computes one per SIMD lane.  Against the
// same law applied pair by pair on Eigen vectors, for every model and rolling law, two materials
// (one cohesive pair) or one, blocks that end part-full, and pairs that separate, it must agree to
// rounding: 1e-12 of the largest force, torque or spring (FMA contraction may differ between the
// two codes).
TEST(ParticleContacts, VectorisedLoopMatchesTheLawPairByPair)
{
  MaterialTable materials;
  PairProperties sand = test::pair_properties(0.5, 0.4, 0.3);
  sand.rolling_damping = 0.3;
  const int a = materials.add({"sand", 5e7, 0.3, 2590.0}, sand);
  const int b = materials.add({"ore", 2e8, 0.25, 3665.0}, sand);
  PairProperties mixed = test::pair_properties(0.3, 0.6, 0.5);
  mixed.cohesion_energy_density = 3e5;
  materials.set_pair(a, b, mixed);

  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto random_vec = [&](double s) -> Vec3 {
    return Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * s;
  };
  // A jittered 4 x 4 x 4 lattice of spacing 2.9 mm with radii 1.4-1.55 mm: neighbours overlap
  // by up to 7 % of a radius, some not at all.
  ParticleStore p;
  for (int i = 0; i < 64; ++i) {
    const Vec3 site(i % 4, (i / 4) % 4, i / 16);
    p.add(i, 2.9e-3 * site + random_vec(2e-4), 1.4e-3 + 1.5e-4 * u(rng), i % 3 ? 2590.0 : 3665.0,
          i % 3 ? a : b);
  }
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    p.v[i] = random_vec(0.4);
    p.omega[i] = random_vec(200.0);
  }
  const double dt = 1e-6;
  // The same lattice of one material.
  ParticleStore one_material = p;
  std::fill(one_material.material.begin(), one_material.material.end(), a);

  for (const ParticleStore* scene : {&p, &one_material})
    for (ContactModelKind model_kind :
         {ContactModelKind::hertz_mindlin, ContactModelKind::linear_spring_dashpot})
      for (RollingModelKind rolling_kind :
           {RollingModelKind::none, RollingModelKind::epsd, RollingModelKind::epsd2,
            RollingModelKind::constant_torque}) {
        const auto model = make_contact_model(model_kind);
        const auto rolling = make_rolling_resistance(rolling_kind);
        const CoefficientTable table(*model, materials);
        VerletList list;
        list.build(p, 2e-3);
        ParticleContactWorkspace work;
        std::vector<Vec3> ht(list.n_pairs(), Vec3::Zero()), hr(list.n_pairs(), Vec3::Zero());
        // Three steps with moving particles, so that histories build up and some pairs separate.
        ParticleStore moving = *scene;
        std::size_t touching = 0, separated = 0;
        for (int step = 0; step < 3; ++step) {
          touching =
              compute_particle_contacts({*model, rolling.get(), table}, moving, list, dt, work)
                  .touching;
          std::vector<Vec3> force(moving.size(), Vec3::Zero()), torque = force;
          std::size_t expected = 0;
          std::vector<Vec3> kernel_ht(ht.size()), kernel_hr(hr.size());
          for (std::size_t i = 0; i < list.n_rows(); ++i)
            for (std::size_t k = list.row_begin(i); k < list.row_end(i); ++k) {
              const bool had = ht[k].squaredNorm() > 0.0;
              visit_contact_model(*model, [&](const auto& m) {
                visit_rolling_resistance(rolling.get(), [&](const auto& r) {
                  reference_pair(m, r, table, moving, i, list.partner(k), ht[k], hr[k], dt, force,
                                 torque);
                });
              });
              expected += list.touching(k) ? 1 : 0;
              separated += had && ht[k].squaredNorm() == 0.0 ? 1 : 0;
              kernel_ht[k] = list.tangential(k);
              kernel_hr[k] = list.rolling(k);
            }
          EXPECT_EQ(touching, expected);
          EXPECT_LT(max_relative_difference(moving.force, force), 1e-12);
          EXPECT_LT(max_relative_difference(moving.torque, torque), 1e-12);
          EXPECT_LT(max_relative_difference(kernel_ht, ht), 1e-12);
          if (rolling_kind == RollingModelKind::epsd || rolling_kind == RollingModelKind::epsd2) {
            EXPECT_LT(max_relative_difference(kernel_hr, hr), 1e-12);
          }
          for (std::size_t i = 0; i < moving.n_owned(); ++i)
            moving.x[i] += 1e-4 * Vec3::UnitX() * static_cast<double>(i % 3);
        }
        EXPECT_GT(touching, 2u * 16u) << "several blocks of lanes";
        EXPECT_NE(touching % 16, 0u) << "a part-full last block";
        EXPECT_GT(separated, 0u);
      }
}

} // namespace beltsim::dem

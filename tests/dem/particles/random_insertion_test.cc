#include "dem/particles/random_insertion.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace beltsim::dem {
namespace {

const Vec3 lower(0.0, 0.0, 0.0), upper(0.1, 0.1, 0.1);

// Spheres wholly inside the box: the accepted centres of radius r fill (0.1 - 2r)³.
bool in_box(const Vec3& x, double r)
{
  for (int d = 0; d < 3; ++d)
    if (x[d] - r < lower[d] || x[d] + r > upper[d])
      return false;
  return true;
}

std::vector<InsertedParticle> insert(const SizeDistributionSettings& s, double fraction,
                                     std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  return random_insertion(lower, upper, *make_size_distribution(s), fraction, rng, in_box);
}

// Solid volume over the volume of accepted centres for the largest radius, as the insertion
// defines its target.
double solid_fraction(const std::vector<InsertedParticle>& p, double d_max)
{
  double v = 0.0;
  for (const auto& q : p)
    v += 4.0 / 3.0 * std::numbers::pi * std::pow(q.radius, 3);
  return v / std::pow(0.1 - d_max, 3);
}

void expect_no_overlaps_and_accepted(const std::vector<InsertedParticle>& p)
{
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_TRUE(in_box(p[i].x, p[i].radius)) << i;
    for (std::size_t j = i + 1; j < p.size(); ++j)
      ASSERT_GE((p[i].x - p[j].x).norm(), p[i].radius + p[j].radius) << i << " " << j;
  }
}

TEST(RandomInsertion, ReachesARequestedFractionBelowJammingWithoutOverlaps)
{
  // Monodisperse 5 mm at 0.15: the particle volume is exact and the accepted volume is sampled
  // from 10⁵ points (0.13 % standard error), and at this fraction almost every particle finds a
  // free place within its 50 attempts, so the fraction reached is 0.15 within 1 %.
  SizeDistributionSettings mono;
  mono.diameter = 0.005;
  const auto p = insert(mono, 0.15, 7);
  EXPECT_NEAR(solid_fraction(p, 0.005), 0.15, 0.0015);
  expect_no_overlaps_and_accepted(p);
}

TEST(RandomInsertion, PolydisperseSpheresDoNotOverlap)
{
  SizeDistributionSettings sand;
  sand.kind = SizeDistributionKind::uniform_diameter;
  sand.d_min = 0.002;
  sand.d_max = 0.005;
  const auto p = insert(sand, 0.2, 3);
  EXPECT_GT(p.size(), 5000u);
  expect_no_overlaps_and_accepted(p);
}

TEST(RandomInsertion, JamsBelowTheRandomSequentialAdditionLimit)
{
  // Random sequential addition of equal spheres cannot exceed a solid fraction of 0.384.
  SizeDistributionSettings mono;
  mono.diameter = 0.005;
  const double reached = solid_fraction(insert(mono, 0.6, 7), 0.005);
  EXPECT_LT(reached, 0.384);
  EXPECT_GT(reached, 0.25);
}

TEST(RandomInsertion, IsDeterministicForASeed)
{
  SizeDistributionSettings mono;
  mono.diameter = 0.005;
  const auto a = insert(mono, 0.1, 11), b = insert(mono, 0.1, 11), c = insert(mono, 0.1, 12);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].radius, b[i].radius);
  }
  EXPECT_NE(a.front().x, c.front().x);
}

} // namespace
} // namespace beltsim::dem

#include "dem/particles/size_distribution.h"
#include "trough/trough_fill.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace beltsim::trough {
namespace {

TEST(TroughFill, AGivenPackingStartsAsItIsAndLosesOnlyWhatLiesAboveTheSurface)
{
  // The rig's section at λ = 15°; no gravity and no walls, so that nothing but the fill acts.
  TroughSection t;
  t.surcharge_angle = 15.0 * std::numbers::pi / 180.0;
  dem::DemSettings s;
  s.time_step = 1e-6;
  s.gravity = dem::Vec3::Zero();
  s.domain_lower = {-0.05, -0.4, -0.05};
  s.domain_upper = {0.12, 0.4, 0.6};
  dem::MaterialTable m;
  m.add({"sand", 5e7, 0.3, 2590.0}, dem::PairProperties{});
  dem::DemSystem dem(s, m);
  FillSettings f;
  f.method = FillMethod::given;
  f.settle_time = f.resettle_time = 0.0;
  const double r = 5e-3, centre_surface = t.fill_surface_height(0.0);
  f.given = {{1, 1, {0.02, -0.05, r}, r, {0.1, 0.0, -0.2}},
             {2, 1, {0.04, 0.05, 0.03}, r, {0.0, 0.3, 0.0}},
             {3, 1, {0.03, 0.0, centre_surface + 0.01}, r, {}}}; // above the surface
  dem::SizeDistributionSettings d;
  d.diameter = 2 * r;
  const FillReport rep = fill_trough(dem, t, *dem::make_size_distribution(d), 0, f, [&](long n) {
    dem.run(n);
    return true;
  });
  EXPECT_EQ(rep.generated, 3u);
  EXPECT_EQ(rep.removed_by_shaping, 1u);
  EXPECT_EQ(rep.lost, 0u);
  ASSERT_EQ(rep.particles, 2u);
  // One step of 1 us at constant velocity: positions to 1e-12 m, velocities exact.
  const auto& p = dem.particles();
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& q = f.given[static_cast<std::size_t>(p.id[i])]; // ids count from 0
    EXPECT_EQ(p.v[i], q.v);
    EXPECT_NEAR((p.x[i] - q.x - 1e-6 * q.v).norm(), 0.0, 1e-12);
    EXPECT_EQ(p.radius[i], r);
  }
}

} // namespace
} // namespace beltsim::trough

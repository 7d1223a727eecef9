#include "../dem_test_scene.h"
#include "dem/particles/lattice_insertion.h"
#include "dem/system/force_buffers.h"

#include <gtest/gtest.h>
#include <omp.h>

namespace beltsim::dem {

namespace {

// 2,500 colliding spheres (above the serial threshold) in a box: a run on `threads` threads.
std::vector<Vec3> positions_after_run(int threads)
{
  omp_set_num_threads(threads);
  DemSettings s;
  s.time_step = 1e-5;
  s.sort_interval = 50;
  DemSystem dem(s, test::single_material(test::pair_properties(0.5, 0.5, 0.1)));
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), 0, Vec3::Zero()});
  SizeDistributionSettings sizes;
  sizes.kind = SizeDistributionKind::uniform_diameter;
  sizes.d_min = 0.004;
  sizes.d_max = 0.005;
  std::mt19937_64 rng(5);
  for (const auto& p : lattice_insertion(Vec3::Zero(), Vec3(0.07, 0.07, 0.08),
                                         *make_size_distribution(sizes), 2500, rng)) {
    dem.add_particle(p.x, p.radius, 0);
    dem.particles().v.back() = Vec3(0.3 * (p.x.y() - 0.035), 0.2, -1.0) * 3.0;
  }
  dem.run(150);
  EXPECT_GT(dem.pair_contacts(), 500u);
  return test::positions_by_id(dem);
}

} // namespace

TEST(ForceBuffers, ThreadedRunsAreBitReproducible)
{
  const int before = omp_get_max_threads();
  const std::vector<Vec3> a = positions_after_run(2), b = positions_after_run(2);
  const std::vector<Vec3> serial = positions_after_run(1);
  omp_set_num_threads(before);
  ASSERT_EQ(a.size(), 2500u);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i], b[i]) << "particle " << i; // same thread count: identical
    worst = std::max(worst, (a[i] - serial[i]).norm());
  }
  // Across thread counts only the summation order differs: equal to round-off growth.
  EXPECT_LT(worst, 1e-9);
}

} // namespace beltsim::dem

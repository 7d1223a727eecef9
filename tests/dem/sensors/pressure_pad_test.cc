#include "../dem_test_scene.h"
#include "dem/particles/lattice_insertion.h"
#include "dem/sensors/pressure_pad.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numeric>

namespace beltsim::dem {

namespace {

const double length_x = 0.08, width_y = 0.03;

struct Column
{
  DemSystem dem;
  PressurePad* centre;
  PressurePad* floor;
};

// 2-3 mm spheres settled in a box that is periodic along x and has frictionless side walls, so
// the floor carries the whole weight.
Column settled_column(std::uint64_t seed)
{
  DemSettings s;
  s.time_step = 1.5e-5;
  s.skin = 3e-4;
  s.periodic_x = true;
  s.domain_lower = Vec3(0, -0.01, -0.01);
  s.domain_upper = Vec3(length_x, width_y + 0.01, 0.2);
  MaterialTable m;
  const PairProperties grains = test::pair_properties(0.2, 0.5);
  PairProperties smooth = grains;
  smooth.friction = 0.0;
  const int sand = m.add({"sand", 5e6, 0.3, 2600}, grains);
  const int side = m.add({"side", 5e6, 0.3, 2600}, grains);
  const int floor = m.add({"floor", 5e6, 0.3, 2600}, grains);
  m.set_pair(sand, side, smooth);
  Column c{DemSystem(s, m), nullptr, nullptr};
  DemSystem& dem = c.dem;
  const int floor_wall = dem.walls().add_plane({Vec3::Zero(), Vec3::UnitZ(), floor, Vec3::Zero()});
  dem.walls().add_plane({Vec3::Zero(), Vec3::UnitY(), side, Vec3::Zero()});
  dem.walls().add_plane({Vec3(0, width_y, 0), -Vec3::UnitY(), side, Vec3::Zero()});
  SizeDistributionSettings sizes;
  sizes.kind = SizeDistributionKind::uniform_diameter;
  sizes.d_min = 0.002;
  sizes.d_max = 0.003;
  std::mt19937_64 rng(seed);
  for (const auto& p : lattice_insertion(Vec3::Zero(), Vec3(length_x, width_y, 0.02),
                                         *make_size_distribution(sizes), 100000, rng))
    dem.add_particle(p.x, p.radius, sand);
  // A pad over the middle three quarters of the period (a quarter of the floor contacts lies
  // outside it), and one over the whole floor.
  PressurePadSettings pad;
  pad.wall = floor_wall;
  pad.centre = Vec3(0.5 * length_x, 0.5 * width_y, 0);
  pad.length_u = 0.75 * length_x;
  pad.length_v = width_y;
  pad.interval = 0.01;
  c.centre = &dem.add_sensor(std::make_unique<PressurePad>(pad));
  pad.length_u = length_x;
  c.floor = &dem.add_sensor(std::make_unique<PressurePad>(pad));
  return c;
}

double late_mean(const TimeSeries& s, std::size_t samples)
{
  return std::accumulate(s.value.end() - static_cast<std::ptrdiff_t>(samples), s.value.end(), 0.0) /
         static_cast<double>(samples);
}

} // namespace

TEST(PressurePad, ReadsTheColumnWeightOverItsArea)
{
  Column c = settled_column(3);
  c.dem.run(24000); // 0.36 s: settle, then 6 samples of 10 ms
  double weight = 0.0;
  for (std::size_t i = 0; i < c.dem.particles().n_owned(); ++i)
    weight += 9.81 * c.dem.particles().mass[i];
  const double expected = weight / (length_x * width_y);
  ASSERT_GT(c.dem.particles().n_owned(), 500u);
  EXPECT_EQ(c.dem.removed_particles(), 0u);
  EXPECT_NEAR(late_mean(c.floor->pressure(), 6), expected, 0.005 * expected);
  EXPECT_NEAR(late_mean(c.centre->pressure(), 6), expected, 0.03 * expected);
}

} // namespace beltsim::dem

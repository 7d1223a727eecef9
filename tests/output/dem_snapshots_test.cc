#include "../dem/dem_test_scene.h"
#include "output/dem_snapshots.h"
#include "vtu_reader.h"

#include <gtest/gtest.h>
#include <numeric>

namespace beltsim::output {

namespace {

// Five spheres come to rest on a square mesh wall of two triangles.
struct RestingSpheres
{
  RestingSpheres()
      : dem(
            [] {
              dem::DemSettings s;
              s.time_step = 1e-5;
              return s;
            }(),
            dem::test::single_material(dem::test::pair_properties(0.1, 0.5)))
  {
    const double h = 0.05;
    dem.walls().add_mesh(dem::TriangleMesh({{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}},
                                           {{{0, 1, 2}}, {{0, 2, 3}}}, 0));
    for (int k = 0; k < 5; ++k)
      dem.add_particle(dem::Vec3(-0.03 + 0.015 * k, 0.01 * (k % 2), 0.0052), 0.005, 0);
  }
  double weight() const
  {
    const auto& m = dem.particles().mass;
    return 9.81 * std::accumulate(m.begin(), m.end(), 0.0);
  }
  dem::DemSystem dem;
};

std::filesystem::path fresh(const std::string& name)
{
  const auto dir = std::filesystem::temp_directory_path() / ("beltsim_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

} // namespace

TEST(DemSnapshots, WallLoadsOfASettledSceneCarryItsWeight)
{
  RestingSpheres scene;
  const auto dir = fresh("snapshots");
  auto& snapshots = scene.dem.add_sensor(std::make_unique<DemSnapshots>(dir, 0.05));
  scene.dem.run(20000); // 0.2 s: snapshots at the first step, 0.05, 0.10, 0.15 and 0.20 s
  EXPECT_EQ(snapshots.count(), 5u);
  EXPECT_TRUE(std::filesystem::exists(dir / "particles.pvd"));
  EXPECT_TRUE(std::filesystem::exists(dir / "walls.pvd"));

  const std::string walls = test::read_text(dir / "snapshots/walls_000004.vtu");
  const auto force = test::data_array<double>(walls, "force [N]");
  const auto pressure = test::data_array<double>(walls, "pressure [Pa]");
  ASSERT_EQ(force.size(), 6u);
  ASSERT_EQ(pressure.size(), 2u);
  const double w = scene.weight();
  // At rest the walls carry the weight; the tolerance covers the residual bouncing.
  EXPECT_NEAR(force[2] + force[5], -w, 1e-3 * w);
  const double area = 0.1 * 0.1 / 2.0;
  EXPECT_NEAR((pressure[0] + pressure[1]) * area, w, 1e-3 * w);

  const std::string particles = test::read_text(dir / "snapshots/particles_000004.vtu");
  EXPECT_EQ(test::data_array<double>(particles, "radius [m]"), std::vector<double>(5, 0.005));
  const auto x = test::data_array<double>(particles, "position [m]");
  ASSERT_EQ(x.size(), 15u);
  for (int k = 0; k < 5; ++k)
    EXPECT_NEAR(x[3 * k + 2], 0.005, 1e-4); // resting on z = 0 with a small overlap
}

} // namespace beltsim::output

#include "fem/belt_loads.h"

#include <gtest/gtest.h>

namespace beltsim::fem {
namespace {

// A 2 x 1 m plane grid of 3 x 2 vertices tilted about x by 30 degrees.
BeltSurface tilted_grid()
{
  BeltSurface s;
  s.n_along = 3;
  s.n_across = 2;
  const double c = std::cos(M_PI / 6), si = std::sin(M_PI / 6);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j)
      s.positions.emplace_back(i * 1.0, j * c, j * si);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::size_t v00 = i * 2, v10 = v00 + 2;
    s.triangles.push_back({{v00, v10, v10 + 1}});
    s.triangles.push_back({{v00, v10 + 1, v00 + 1}});
  }
  return s;
}

TEST(BeltLoads, UniformTractionSumsToTractionTimesArea)
{
  const BeltSurface s = tilted_grid();
  const std::vector<double> area = vertex_areas(s);
  double total = 0;
  for (double a : area)
    total += a;
  EXPECT_NEAR(total, 2.0, 1e-12);

  const BeltLoads loads = uniform_traction_loads(s, {0, 0, -100});
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& f : loads.forces)
    sum += f;
  EXPECT_NEAR(sum.z(), -200, 1e-10);
}

TEST(BeltLoads, PressurePushesAgainstTheSurfaceNormal)
{
  const BeltSurface s = tilted_grid();
  const BeltLoads loads = pressure_loads(s, std::vector<double>(6, 50.0));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& f : loads.forces)
    sum += f;
  // Normal of the counter-clockwise triangles: (0, -sin 30, cos 30).
  const Eigen::Vector3d n(0, -std::sin(M_PI / 6), std::cos(M_PI / 6));
  EXPECT_NEAR((sum + 100.0 * n).norm(), 0, 1e-10);
  EXPECT_THROW(pressure_loads(s, {1.0}), std::invalid_argument);
}

} // namespace
} // namespace beltsim::fem

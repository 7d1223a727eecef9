// The coupling interface: BeltSurface extraction and BeltLoads mapping
// (issue 4, test 6).
#include "fem/belt_span.h"

#include <cmath>
#include <gtest/gtest.h>

namespace beltsim::fem {
namespace {

BeltSpanParameters coarse_belt()
{
  BeltSpanParameters p;
  p.mesh = {10, 4, 3};
  p.surface.spacing = 0.02;
  return p;
}

TEST(BeltSurface, IsTheTopFaceOfTheTroughWithTangentialBeltSpeed)
{
  BeltSpanParameters p = coarse_belt();
  p.load.self_weight = false; // undeformed
  const BeltSpan span(p);
  const BeltSurface& s = span.surface();
  // 0.02 m spacing: 61 lines along, 11 + 10 + 10 + 1 across.
  EXPECT_EQ(s.n_along, 61u);
  EXPECT_EQ(s.n_across, 32u);
  EXPECT_EQ(s.triangles.size(), 2 * 60u * 31u);

  const TroughCrossSection section(p.trough, p.material.thickness);
  const double h = p.material.thickness / 2;
  const Eigen::Vector3d centre = s.positions[30 * s.n_across + 15];
  EXPECT_NEAR(centre.z(), h, 1e-12);
  const Eigen::Vector3d right_edge = s.positions[30 * s.n_across + s.n_across - 1];
  const Eigen::Vector2d expected = section.point(section.edge_s(), h);
  EXPECT_NEAR(right_edge.y(), expected.x(), 1e-12);
  EXPECT_NEAR(right_edge.z(), expected.y(), 1e-12);
  for (const Eigen::Vector3d& v : s.velocities)
    EXPECT_NEAR((v - p.operation.speed * Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);
}

TEST(BeltSurface, MatchesTheFeSolutionAtItsVertices)
{
  BeltSpanParameters p = coarse_belt();
  p.load.line_load = 300;
  const BeltSpan span(p);
  const TroughCrossSection section(p.trough, p.material.thickness);
  // Mid-surface samples against deal.II point location, in all three panels.
  for (const double x : {0.13, 0.6, 1.01})
    for (const double s : {-0.25, -0.11, 0.0, 0.04, 0.2}) {
      const Eigen::Vector2d yz = section.point(s, 0);
      const Eigen::Vector3d fe = span.displacement_at({x, yz.x(), yz.y()});
      EXPECT_NEAR((span.midsurface_displacement(x, s) - fe).norm(), 0, 1e-9 * (1e-3 + fe.norm()))
          << "x = " << x << ", s = " << s;
    }
  // Velocities follow the deformed surface: along x-lines of the surface grid.
  const BeltSurface& surface = span.surface();
  const std::size_t i = 20, j = 25, n = surface.n_across;
  const Eigen::Vector3d chord =
      surface.positions[(i + 1) * n + j] - surface.positions[(i - 1) * n + j];
  const Eigen::Vector3d v = surface.velocities[i * n + j];
  EXPECT_NEAR(v.norm(), p.operation.speed, 1e-12);
  EXPECT_NEAR(v.normalized().dot(chord.normalized()), 1.0, 1e-6);
  EXPECT_GT(std::abs(v.z()), 1e-6);
}

// Test 6: point forces through BeltLoads equal the distributed traction.
TEST(BeltLoads, PointForcesGiveTheSolutionOfTheEquivalentTraction)
{
  BeltSpanParameters p = coarse_belt();
  p.load.line_load = 300;
  const BeltSpan traction(p);

  p.load.line_load = 0;
  BeltSpan points(p);
  const TroughCrossSection section(p.trough, p.material.thickness);
  const double pressure = 300 / section.top_width();
  points.solve(uniform_traction_loads(points.surface(), {0, 0, -pressure}));

  const BeltProfiles a = traction.profiles(13), b = points.profiles(13);
  const double sag = a.centre_sag[6], rotation = a.wing_rotation[6];
  EXPECT_NEAR(b.centre_sag[6], sag, 0.01 * sag);
  EXPECT_NEAR(b.wing_rotation[6], rotation, 0.01 * std::abs(rotation));
  double max_u = 0, max_difference = 0;
  for (std::size_t i = 0; i < traction.surface().n_vertices(); ++i) {
    const Eigen::Vector3d pa = traction.surface().positions[i], pb = points.surface().positions[i];
    max_difference = std::max(max_difference, (pa - pb).norm());
    max_u = std::max(max_u, std::abs(a.centre_sag[6]));
  }
  EXPECT_LT(max_difference, 0.01 * max_u);
  EXPECT_NEAR(points.total_applied_load().z(), traction.total_applied_load().z(),
              1e-3 * std::abs(traction.total_applied_load().z()));
}

} // namespace
} // namespace beltsim::fem
